//! The C reference's dump (tests/ffi/reference_dump.c), made through Rust's
//! FFI: load a mesh, plan, read every field of every grasp and of the
//! statistics, score the first grasp's contacts both ways. Doubles print as
//! the hex of their bits, so the test compares bit for bit.
//!   fcg_rust_dump MESH MU     the dump
//!   fcg_rust_dump --layout    this file's struct layouts, as struct_layout.txt
mod fcg;

use fcg::*;
use std::ffi::{CStr, CString};
use std::mem::{align_of, offset_of, size_of, size_of_val, MaybeUninit};
use std::process::exit;

fn hexd(v: &[f64]) -> String {
    v.iter().map(|x| format!("{:016x}", x.to_bits())).collect::<Vec<_>>().join(" ")
}

fn text(p: *const std::os::raw::c_char) -> String {
    unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
}

fn check(st: Status, what: &str) {
    if st != FCG_OK {
        eprintln!("fcg_rust_dump: {what}: {} ({})", text(unsafe { fcg_status_string(st) }), text(unsafe { fcg_last_error() }));
        exit(1);
    }
}

fn flat(a: &[[f64; 3]; 4]) -> Vec<f64> {
    a.iter().flatten().copied().collect()
}

macro_rules! layout {
    ($t:ty, $cname:expr, $($f:ident => $fname:expr),*) => {{
        println!("{} size {} align {}", $cname, size_of::<$t>(), align_of::<$t>());
        let v = MaybeUninit::<$t>::uninit();
        let p = v.as_ptr();
        $( println!("{}.{} offset {} size {}", $cname, $fname, offset_of!($t, $f),
                    size_of_val(unsafe { &(*p).$f })); )*
    }};
}

fn print_layout() {
    layout!(LoadOptions, "fcg_load_options", struct_size => "struct_size", bodies => "bodies",
            weld_tolerance => "weld_tolerance", coplanar_angle_rad => "coplanar_angle_rad",
            coplanar_distance => "coplanar_distance", flags => "flags");
    layout!(MeshReport, "fcg_mesh_report", struct_size => "struct_size", bodies_found => "bodies_found",
            input_vertices => "input_vertices", input_triangles => "input_triangles", vertices => "vertices",
            triangles => "triangles", degenerate_triangles => "degenerate_triangles",
            reoriented_triangles => "reoriented_triangles", dropped_triangles => "dropped_triangles",
            inside_out => "inside_out", bodies_dropped => "bodies_dropped", faces => "faces",
            convex_pieces => "convex_pieces");
    layout!(ScoreOptions, "fcg_score_options", struct_size => "struct_size", cone_edges => "cone_edges",
            mu => "mu", center_of_mass => "center_of_mass", torque_scale => "torque_scale",
            has_center_of_mass => "has_center_of_mass");
    layout!(ContactScore, "fcg_contact_score", struct_size => "struct_size", force_closure => "force_closure",
            epsilon => "epsilon", torque_scale => "torque_scale", center_of_mass => "center_of_mass");
    layout!(PlanOptions, "fcg_plan_options", struct_size => "struct_size", grasp_types => "grasp_types",
            mu => "mu", max_face_sets_returned => "max_face_sets_returned", cone_edges => "cone_edges",
            edge_margin => "edge_margin", has_center_of_mass => "has_center_of_mass", threads => "threads",
            center_of_mass => "center_of_mass", time_budget_s => "time_budget_s",
            max_face_sets => "max_face_sets", progress => "progress", progress_payload => "progress_payload",
            progress_interval_s => "progress_interval_s", use_symmetry => "use_symmetry");
    layout!(PlanStats, "fcg_plan_stats", struct_size => "struct_size", complete => "complete",
            face_sets_total => "face_sets_total", face_sets_examined => "face_sets_examined",
            orientation_ok => "orientation_ok", position_ok => "position_ok", concurrent_ok => "concurrent_ok",
            verification_rejected => "verification_rejected", edge_margin => "edge_margin",
            torque_scale => "torque_scale", center_of_mass => "center_of_mass",
            time_orientation_s => "time_orientation_s", time_position_s => "time_position_s",
            time_quality_s => "time_quality_s", time_contacts_s => "time_contacts_s",
            time_verification_s => "time_verification_s", time_total_s => "time_total_s",
            faces_excluded => "faces_excluded", face_sets_evaluated => "face_sets_evaluated",
            symmetry_order => "symmetry_order");
    layout!(Grasp, "fcg_grasp", struct_size => "struct_size", type_ => "type", faces => "faces",
            force_closure => "force_closure", reserved0 => "reserved0", points => "points",
            normals => "normals", force_directions => "force_directions",
            cone_half_angles => "cone_half_angles", quality => "quality", q1 => "q1", q2 => "q2", q3 => "q3",
            epsilon => "epsilon", regulus_offset => "regulus_offset");
}

fn dump(path: &str, mu: f64) {
    unsafe {
        let cpath = CString::new(path).unwrap();
        let mut obj: *mut Object = std::ptr::null_mut();
        check(fcg_object_load_file(&mut obj, cpath.as_ptr(), std::ptr::null()), "load");
        let mut n = 0usize;
        check(fcg_object_face_count(&mut n, obj), "face_count");
        println!("faces {n}");
        let (mut d, mut v3, mut lo, mut hi) = (0f64, [0f64; 3], [0f64; 3], [0f64; 3]);
        fcg_object_volume(&mut d, obj);
        println!("volume {}", hexd(&[d]));
        fcg_object_center_of_mass(v3.as_mut_ptr(), obj);
        println!("center_of_mass {}", hexd(&v3));
        fcg_object_bounds(lo.as_mut_ptr(), hi.as_mut_ptr(), obj);
        println!("bounds_min {}", hexd(&lo));
        println!("bounds_max {}", hexd(&hi));
        for f in 0..n {
            fcg_object_face_normal(v3.as_mut_ptr(), obj, f);
            fcg_object_face_area(&mut d, obj, f);
            println!("face {f}");
            println!("normal {}", hexd(&v3));
            println!("area {}", hexd(&[d]));
        }
        let mut r = MeshReport { struct_size: size_of::<MeshReport>() as u32, ..Default::default() };
        check(fcg_object_report(&mut r, obj), "report");
        println!("report {} {} {} {} {} {} {} {} {} {} {} {}", r.bodies_found, r.input_vertices, r.input_triangles,
                 r.vertices, r.triangles, r.degenerate_triangles, r.reoriented_triangles, r.dropped_triangles,
                 r.inside_out, r.bodies_dropped, r.faces, r.convex_pieces);

        let mut po = PlanOptions::default();
        check(fcg_plan_options_init(&mut po, size_of::<PlanOptions>()), "plan_options_init");
        assert!(po.mu.is_nan(), "mu has no default");
        po.mu = mu;
        let mut res: *mut PlanResult = std::ptr::null_mut();
        check(fcg_plan_grasps(&mut res, obj, &po), "plan");
        let mut count = 0usize;
        check(fcg_plan_result_grasp_count(&mut count, res), "grasp_count");
        println!("grasps {count}");
        println!("reason {}", text(fcg_plan_result_reason(res)));
        let mut grasps = Vec::new();
        for i in 0..count {
            let mut g = Grasp { struct_size: size_of::<Grasp>() as u32, ..Default::default() };
            check(fcg_plan_result_grasp(&mut g, res, i), "grasp");
            println!("grasp {i} type {} faces {} {} {} {} force_closure {} reserved0 {}", g.type_, g.faces[0],
                     g.faces[1], g.faces[2], g.faces[3], g.force_closure, g.reserved0);
            println!("points {}", hexd(&flat(&g.points)));
            println!("normals {}", hexd(&flat(&g.normals)));
            println!("force_directions {}", hexd(&flat(&g.force_directions)));
            println!("cone_half_angles {}", hexd(&g.cone_half_angles));
            for (name, v) in [("quality", g.quality), ("q1", g.q1), ("q2", g.q2), ("q3", g.q3),
                              ("epsilon", g.epsilon), ("regulus_offset", g.regulus_offset)] {
                println!("{name} {}", hexd(&[v]));
            }
            assert!(g.force_closure == 1 && g.epsilon > 0.0, "a returned grasp is force closure");
            grasps.push(g);
        }
        let mut st = PlanStats { struct_size: size_of::<PlanStats>() as u32, ..Default::default() };
        check(fcg_plan_result_stats(&mut st, res), "stats");
        println!("stats {} {} {} {} {} {} {} {} {} {}", st.complete, st.face_sets_total, st.face_sets_examined,
                 st.orientation_ok, st.position_ok, st.concurrent_ok, st.verification_rejected, st.faces_excluded,
                 st.face_sets_evaluated, st.symmetry_order);
        println!("edge_margin {}", hexd(&[st.edge_margin]));
        println!("torque_scale {}", hexd(&[st.torque_scale]));
        println!("stats_center_of_mass {}", hexd(&st.center_of_mass));
        // Stage times vary between runs: read and checked, not compared.
        for t in [st.time_orientation_s, st.time_position_s, st.time_quality_s, st.time_contacts_s,
                  st.time_verification_s, st.time_total_s] {
            assert!(t.is_finite() && t >= 0.0, "stage time {t}");
        }

        if let Some(g) = grasps.first() {
            let (pts, nrm) = (flat(&g.points), flat(&g.normals));
            let mut so = ScoreOptions::default();
            check(fcg_score_options_init(&mut so, size_of::<ScoreOptions>()), "score_options_init");
            so.mu = po.mu;
            so.center_of_mass = st.center_of_mass;
            so.torque_scale = st.torque_scale;
            let mut sc = ContactScore { struct_size: size_of::<ContactScore>() as u32, ..Default::default() };
            check(fcg_score_contacts(&mut sc, pts.as_ptr(), nrm.as_ptr(), &so), "score");
            println!("score force_closure {}", sc.force_closure);
            println!("score_epsilon {}", hexd(&[sc.epsilon]));
            println!("score_torque_scale {}", hexd(&[sc.torque_scale]));
            println!("score_center_of_mass {}", hexd(&sc.center_of_mass));
            let mut sc = ContactScore { struct_size: size_of::<ContactScore>() as u32, ..Default::default() };
            let mut snapped = [0u32; 4];
            check(fcg_score_contacts_on_object(&mut sc, snapped.as_mut_ptr(), obj, pts.as_ptr(), &so),
                  "score_on_object");
            println!("score_on_object force_closure {} faces {} {} {} {}", sc.force_closure, snapped[0], snapped[1],
                     snapped[2], snapped[3]);
            println!("score_on_object_epsilon {}", hexd(&[sc.epsilon]));
        }
        fcg_plan_result_destroy(res);
        fcg_object_destroy(obj);

        let missing = CString::new("/nonexistent/mesh.stl").unwrap();
        let mut none: *mut Object = std::ptr::null_mut();
        let s = fcg_object_load_file(&mut none, missing.as_ptr(), std::ptr::null());
        assert!(none.is_null() && !text(fcg_last_error()).is_empty());
        println!("missing_file status {s} {}", text(fcg_status_string(s)));
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    match args.as_slice() {
        [_, flag] if flag == "--layout" => print_layout(),
        [_, mesh, mu] => dump(mesh, mu.parse().expect("MU is a number")),
        _ => {
            eprintln!("usage: fcg_rust_dump MESH MU | --layout");
            exit(2);
        }
    }
}
