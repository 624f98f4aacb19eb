//! Declarations of libfcg's C API (include/fcg/*.h), by hand: #[repr(C)]
//! structs field for field (checked against tests/abi/struct_layout.txt by the
//! test), opaque handles, and the functions with their exact C types.
#![allow(dead_code)]
use std::os::raw::{c_char, c_int, c_void};

pub type Status = c_int;
pub const FCG_OK: Status = 0;

#[repr(C)]
pub struct Object {
    _private: [u8; 0],
}
#[repr(C)]
pub struct PlanResult {
    _private: [u8; 0],
}

#[repr(C)]
#[derive(Default)]
pub struct LoadOptions {
    pub struct_size: u32,
    pub bodies: u32,
    pub weld_tolerance: f64,
    pub coplanar_angle_rad: f64,
    pub coplanar_distance: f64,
    pub flags: u32,
}

#[repr(C)]
#[derive(Default)]
pub struct MeshReport {
    pub struct_size: u32,
    pub bodies_found: u32,
    pub input_vertices: u64,
    pub input_triangles: u64,
    pub vertices: u64,
    pub triangles: u64,
    pub degenerate_triangles: u64,
    pub reoriented_triangles: u64,
    pub dropped_triangles: u64,
    pub inside_out: u32,
    pub bodies_dropped: u32,
    pub faces: u64,
    pub convex_pieces: u64,
}

#[repr(C)]
#[derive(Default)]
pub struct ScoreOptions {
    pub struct_size: u32,
    pub cone_edges: u32,
    pub mu: f64,
    pub center_of_mass: [f64; 3],
    pub torque_scale: f64,
    pub has_center_of_mass: u32,
}

#[repr(C)]
#[derive(Default)]
pub struct ContactScore {
    pub struct_size: u32,
    pub force_closure: u32,
    pub epsilon: f64,
    pub torque_scale: f64,
    pub center_of_mass: [f64; 3],
}

/// int (*fcg_progress_cb)(uint64_t examined, uint64_t total, uint64_t valid, double elapsed_s, void *payload)
pub type ProgressCb = Option<unsafe extern "C" fn(u64, u64, u64, f64, *mut c_void) -> c_int>;

#[repr(C)]
pub struct PlanOptions {
    pub struct_size: u32,
    pub grasp_types: u32,
    pub mu: f64,
    pub max_face_sets_returned: u32,
    pub cone_edges: u32,
    pub edge_margin: f64,
    pub has_center_of_mass: u32,
    pub threads: u32,
    pub center_of_mass: [f64; 3],
    pub time_budget_s: f64,
    pub max_face_sets: u64,
    pub progress: ProgressCb,
    pub progress_payload: *mut c_void,
    pub progress_interval_s: f64,
    pub use_symmetry: u32,
}

// By hand: raw pointers have no Default.
impl Default for PlanOptions {
    fn default() -> Self {
        PlanOptions {
            struct_size: 0,
            grasp_types: 0,
            mu: 0.0,
            max_face_sets_returned: 0,
            cone_edges: 0,
            edge_margin: 0.0,
            has_center_of_mass: 0,
            threads: 0,
            center_of_mass: [0.0; 3],
            time_budget_s: 0.0,
            max_face_sets: 0,
            progress: None,
            progress_payload: std::ptr::null_mut(),
            progress_interval_s: 0.0,
            use_symmetry: 0,
        }
    }
}

#[repr(C)]
#[derive(Default)]
pub struct PlanStats {
    pub struct_size: u32,
    pub complete: u32,
    pub face_sets_total: u64,
    pub face_sets_examined: u64,
    pub orientation_ok: u64,
    pub position_ok: u64,
    pub concurrent_ok: u64,
    pub verification_rejected: u64,
    pub edge_margin: f64,
    pub torque_scale: f64,
    pub center_of_mass: [f64; 3],
    pub time_orientation_s: f64,
    pub time_position_s: f64,
    pub time_quality_s: f64,
    pub time_contacts_s: f64,
    pub time_verification_s: f64,
    pub time_total_s: f64,
    pub faces_excluded: u64,
    pub face_sets_evaluated: u64,
    pub symmetry_order: u32,
}

#[repr(C)]
#[derive(Default, Clone, Copy)]
pub struct Grasp {
    pub struct_size: u32,
    pub type_: u32,
    pub faces: [u32; 4],
    pub force_closure: u32,
    pub reserved0: u32,
    pub points: [[f64; 3]; 4],
    pub normals: [[f64; 3]; 4],
    pub force_directions: [[f64; 3]; 4],
    pub cone_half_angles: [f64; 4],
    pub quality: f64,
    pub q1: f64,
    pub q2: f64,
    pub q3: f64,
    pub epsilon: f64,
    pub regulus_offset: f64,
}

extern "C" {
    pub fn fcg_status_string(status: c_int) -> *const c_char;
    pub fn fcg_last_error() -> *const c_char;
    pub fn fcg_version_string() -> *const c_char;
    pub fn fcg_abi_version() -> c_int;
    pub fn fcg_object_load_file(out: *mut *mut Object, path: *const c_char, opts: *const LoadOptions) -> Status;
    pub fn fcg_object_destroy(obj: *mut Object);
    pub fn fcg_object_report(out: *mut MeshReport, obj: *const Object) -> Status;
    pub fn fcg_object_volume(out: *mut f64, obj: *const Object) -> Status;
    pub fn fcg_object_center_of_mass(out: *mut f64, obj: *const Object) -> Status;
    pub fn fcg_object_bounds(out_min: *mut f64, out_max: *mut f64, obj: *const Object) -> Status;
    pub fn fcg_object_face_count(out: *mut usize, obj: *const Object) -> Status;
    pub fn fcg_object_face_normal(out: *mut f64, obj: *const Object, face: usize) -> Status;
    pub fn fcg_object_face_area(out: *mut f64, obj: *const Object, face: usize) -> Status;
    pub fn fcg_plan_options_init(opts: *mut PlanOptions, struct_size: usize) -> Status;
    pub fn fcg_plan_grasps(out: *mut *mut PlanResult, obj: *const Object, opts: *const PlanOptions) -> Status;
    pub fn fcg_plan_result_destroy(result: *mut PlanResult);
    pub fn fcg_plan_result_reason(result: *const PlanResult) -> *const c_char;
    pub fn fcg_plan_result_stats(out: *mut PlanStats, result: *const PlanResult) -> Status;
    pub fn fcg_plan_result_grasp_count(out: *mut usize, result: *const PlanResult) -> Status;
    pub fn fcg_plan_result_grasp(out: *mut Grasp, result: *const PlanResult, index: usize) -> Status;
    pub fn fcg_score_options_init(opts: *mut ScoreOptions, struct_size: usize) -> Status;
    pub fn fcg_score_contacts(out: *mut ContactScore, points: *const f64, normals: *const f64,
                              opts: *const ScoreOptions) -> Status;
    pub fn fcg_score_contacts_on_object(out: *mut ContactScore, out_faces: *mut u32, obj: *const Object,
                                        points: *const f64, opts: *const ScoreOptions) -> Status;
}
