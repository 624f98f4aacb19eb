"""A ctypes binding of libfcg's C API (no compiled extension): the structs
mirror include/fcg/*.h field for field (test_ctypes.py checks them against
tests/abi/struct_layout.txt), the functions get their exact prototypes."""
import ctypes
from ctypes import POINTER, c_char_p, c_double, c_int, c_size_t, c_uint32, c_uint64, c_void_p

c_status = c_int  # fcg_status: an enum, passed as int


class LoadOptions(ctypes.Structure):
    _fields_ = [("struct_size", c_uint32), ("bodies", c_uint32), ("weld_tolerance", c_double),
                ("coplanar_angle_rad", c_double), ("coplanar_distance", c_double), ("flags", c_uint32)]


class MeshReport(ctypes.Structure):
    _fields_ = [("struct_size", c_uint32), ("bodies_found", c_uint32), ("input_vertices", c_uint64),
                ("input_triangles", c_uint64), ("vertices", c_uint64), ("triangles", c_uint64),
                ("degenerate_triangles", c_uint64), ("reoriented_triangles", c_uint64),
                ("dropped_triangles", c_uint64), ("inside_out", c_uint32), ("bodies_dropped", c_uint32),
                ("faces", c_uint64), ("convex_pieces", c_uint64)]


class ScoreOptions(ctypes.Structure):
    _fields_ = [("struct_size", c_uint32), ("cone_edges", c_uint32), ("mu", c_double),
                ("center_of_mass", c_double * 3), ("torque_scale", c_double), ("has_center_of_mass", c_uint32)]


class ContactScore(ctypes.Structure):
    _fields_ = [("struct_size", c_uint32), ("force_closure", c_uint32), ("epsilon", c_double),
                ("torque_scale", c_double), ("center_of_mass", c_double * 3)]


# int (*fcg_progress_cb)(uint64_t examined, uint64_t total, uint64_t valid, double elapsed_s, void *payload)
ProgressCallback = ctypes.CFUNCTYPE(ctypes.c_int, c_uint64, c_uint64, c_uint64, c_double, ctypes.c_void_p)


class PlanOptions(ctypes.Structure):
    _fields_ = [("struct_size", c_uint32), ("grasp_types", c_uint32), ("mu", c_double),
                ("max_face_sets_returned", c_uint32), ("cone_edges", c_uint32), ("edge_margin", c_double),
                ("has_center_of_mass", c_uint32), ("threads", c_uint32), ("center_of_mass", c_double * 3),
                ("time_budget_s", c_double), ("max_face_sets", c_uint64), ("progress", ProgressCallback),
                ("progress_payload", ctypes.c_void_p), ("progress_interval_s", c_double),
                ("use_symmetry", c_uint32)]


class PlanStats(ctypes.Structure):
    _fields_ = [("struct_size", c_uint32), ("complete", c_uint32), ("face_sets_total", c_uint64),
                ("face_sets_examined", c_uint64), ("orientation_ok", c_uint64), ("position_ok", c_uint64),
                ("concurrent_ok", c_uint64), ("verification_rejected", c_uint64), ("edge_margin", c_double),
                ("torque_scale", c_double), ("center_of_mass", c_double * 3),
                ("time_orientation_s", c_double), ("time_position_s", c_double), ("time_quality_s", c_double),
                ("time_contacts_s", c_double), ("time_verification_s", c_double), ("time_total_s", c_double),
                ("faces_excluded", c_uint64), ("face_sets_evaluated", c_uint64), ("symmetry_order", c_uint32)]


class Grasp(ctypes.Structure):
    _fields_ = [("struct_size", c_uint32), ("type", c_uint32), ("faces", c_uint32 * 4),
                ("force_closure", c_uint32), ("reserved0", c_uint32), ("points", (c_double * 3) * 4),
                ("normals", (c_double * 3) * 4), ("force_directions", (c_double * 3) * 4),
                ("cone_half_angles", c_double * 4), ("quality", c_double), ("q1", c_double), ("q2", c_double),
                ("q3", c_double), ("epsilon", c_double), ("regulus_offset", c_double)]


STRUCTS = {"fcg_load_options": LoadOptions, "fcg_mesh_report": MeshReport, "fcg_score_options": ScoreOptions,
           "fcg_contact_score": ContactScore, "fcg_plan_options": PlanOptions, "fcg_plan_stats": PlanStats,
           "fcg_grasp": Grasp}

FCG_OK = 0
FCG_E_IO = 10

_PROTOTYPES = {
    "fcg_status_string": (c_char_p, [c_int]),
    "fcg_last_error": (c_char_p, []),
    "fcg_version_string": (c_char_p, []),
    "fcg_abi_version": (c_int, []),
    "fcg_load_options_init": (c_status, [POINTER(LoadOptions), c_size_t]),
    "fcg_object_load_file": (c_status, [POINTER(c_void_p), c_char_p, POINTER(LoadOptions)]),
    "fcg_object_destroy": (None, [c_void_p]),
    "fcg_object_last_error": (c_char_p, [c_void_p]),
    "fcg_object_report": (c_status, [POINTER(MeshReport), c_void_p]),
    "fcg_object_volume": (c_status, [POINTER(c_double), c_void_p]),
    "fcg_object_center_of_mass": (c_status, [c_double * 3, c_void_p]),
    "fcg_object_bounds": (c_status, [c_double * 3, c_double * 3, c_void_p]),
    "fcg_object_face_count": (c_status, [POINTER(c_size_t), c_void_p]),
    "fcg_object_face_normal": (c_status, [c_double * 3, c_void_p, c_size_t]),
    "fcg_object_face_area": (c_status, [POINTER(c_double), c_void_p, c_size_t]),
    "fcg_plan_options_init": (c_status, [POINTER(PlanOptions), c_size_t]),
    "fcg_plan_grasps": (c_status, [POINTER(c_void_p), c_void_p, POINTER(PlanOptions)]),
    "fcg_plan_result_destroy": (None, [c_void_p]),
    "fcg_plan_result_last_error": (c_char_p, [c_void_p]),
    "fcg_plan_result_reason": (c_char_p, [c_void_p]),
    "fcg_plan_result_stats": (c_status, [POINTER(PlanStats), c_void_p]),
    "fcg_plan_result_grasp_count": (c_status, [POINTER(c_size_t), c_void_p]),
    "fcg_plan_result_grasp": (c_status, [POINTER(Grasp), c_void_p, c_size_t]),
    "fcg_score_options_init": (c_status, [POINTER(ScoreOptions), c_size_t]),
    # Pointers, as the header declares them: a (c_double * 12) array or a
    # grasp's points pass as they are, and out_faces may be None (NULL).
    "fcg_score_contacts": (c_status, [POINTER(ContactScore), POINTER(c_double), POINTER(c_double),
                                      POINTER(ScoreOptions)]),
    "fcg_score_contacts_on_object": (c_status, [POINTER(ContactScore), POINTER(c_uint32), c_void_p,
                                                POINTER(c_double), POINTER(ScoreOptions)]),
    "fcg_score_contacts_on_faces": (c_status, [POINTER(ContactScore), c_void_p, POINTER(c_double),
                                               POINTER(c_uint32), POINTER(ScoreOptions)]),
}


def load(path):
    """libfcg at path, with every function above given its prototype."""
    lib = ctypes.CDLL(path)
    for name, (restype, argtypes) in _PROTOTYPES.items():
        fn = getattr(lib, name)
        fn.restype = restype
        fn.argtypes = argtypes
    return lib


class FcgError(RuntimeError):
    pass


def check(lib, status, what):
    if status != FCG_OK:
        raise FcgError(f"{what}: {lib.fcg_status_string(status).decode()}: {lib.fcg_last_error().decode()}")
