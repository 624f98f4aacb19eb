"""libfcg through ctypes, loaded from an installed prefix (FCG_LIBDIR, set by
with_install.sh): load a mesh, plan, read every field of every grasp and of
the statistics, score four contacts, and print it all exactly as the C
reference (reference_dump.c, built against the same installed library) does;
the two texts must be identical, doubles bit for bit."""
import ctypes
import math
import os
import struct
import subprocess
import sys

import pytest

import fcg_ctypes as F
from meshes import MESHES

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from fcg_meshes import prism_obj  # noqa: E402

LIBDIR = os.environ["FCG_LIBDIR"]
ABI = int(os.environ["FCG_ABI_VERSION"])


@pytest.fixture(scope="module")
def lib():
    return F.load(os.path.join(LIBDIR, f"libfcg.so.{ABI}"))


def hexd(values):
    return " ".join(struct.pack(">d", v).hex() for v in values)


def flat(arr):
    return [x for row in arr for x in row]


def python_dump(lib, path, mu):
    out = []
    put = out.append
    obj = ctypes.c_void_p()
    F.check(lib, lib.fcg_object_load_file(ctypes.byref(obj), path.encode(), None), "load")
    n = ctypes.c_size_t()
    F.check(lib, lib.fcg_object_face_count(ctypes.byref(n), obj), "face_count")
    put(f"faces {n.value}")
    d = ctypes.c_double()
    lib.fcg_object_volume(ctypes.byref(d), obj)
    put(f"volume {hexd([d.value])}")
    v3, lo, hi = (ctypes.c_double * 3)(), (ctypes.c_double * 3)(), (ctypes.c_double * 3)()
    lib.fcg_object_center_of_mass(v3, obj)
    put(f"center_of_mass {hexd(v3)}")
    lib.fcg_object_bounds(lo, hi, obj)
    put(f"bounds_min {hexd(lo)}")
    put(f"bounds_max {hexd(hi)}")
    for f in range(n.value):
        lib.fcg_object_face_normal(v3, obj, f)
        lib.fcg_object_face_area(ctypes.byref(d), obj, f)
        put(f"face {f}")
        put(f"normal {hexd(v3)}")
        put(f"area {hexd([d.value])}")
    rep = F.MeshReport(struct_size=ctypes.sizeof(F.MeshReport))
    F.check(lib, lib.fcg_object_report(ctypes.byref(rep), obj), "report")
    put("report " + " ".join(str(getattr(rep, name)) for name, _ in F.MeshReport._fields_[1:]))

    po = F.PlanOptions()
    F.check(lib, lib.fcg_plan_options_init(ctypes.byref(po), ctypes.sizeof(po)), "plan_options_init")
    assert math.isnan(po.mu)  # no default: must be set
    po.mu = float(mu)
    res = ctypes.c_void_p()
    F.check(lib, lib.fcg_plan_grasps(ctypes.byref(res), obj, ctypes.byref(po)), "plan")
    count = ctypes.c_size_t()
    lib.fcg_plan_result_grasp_count(ctypes.byref(count), res)
    put(f"grasps {count.value}")
    put(f"reason {lib.fcg_plan_result_reason(res).decode()}")
    grasps = []
    for i in range(count.value):
        g = F.Grasp(struct_size=ctypes.sizeof(F.Grasp))
        F.check(lib, lib.fcg_plan_result_grasp(ctypes.byref(g), res, i), "grasp")
        grasps.append(g)
        put(f"grasp {i} type {g.type} faces {' '.join(map(str, g.faces))} force_closure {g.force_closure} "
            f"reserved0 {g.reserved0}")
        put(f"points {hexd(flat(g.points))}")
        put(f"normals {hexd(flat(g.normals))}")
        put(f"force_directions {hexd(flat(g.force_directions))}")
        put(f"cone_half_angles {hexd(g.cone_half_angles)}")
        for name in ("quality", "q1", "q2", "q3", "epsilon", "regulus_offset"):
            put(f"{name} {hexd([getattr(g, name)])}")
    st = F.PlanStats(struct_size=ctypes.sizeof(F.PlanStats))
    F.check(lib, lib.fcg_plan_result_stats(ctypes.byref(st), res), "stats")
    put("stats " + " ".join(str(getattr(st, k)) for k in (
        "complete", "face_sets_total", "face_sets_examined", "orientation_ok", "position_ok", "concurrent_ok",
        "verification_rejected", "faces_excluded", "face_sets_evaluated", "symmetry_order")))
    put(f"edge_margin {hexd([st.edge_margin])}")
    put(f"torque_scale {hexd([st.torque_scale])}")
    put(f"stats_center_of_mass {hexd(st.center_of_mass)}")
    # The stage times vary between runs, so they are not compared; they are read.
    times = [getattr(st, k) for k, _ in F.PlanStats._fields_ if k.startswith("time_")]
    assert len(times) == 6 and all(math.isfinite(t) and t >= 0 for t in times)

    if grasps:
        g = grasps[0]
        pts, nrm = (ctypes.c_double * 12)(*flat(g.points)), (ctypes.c_double * 12)(*flat(g.normals))
        so = F.ScoreOptions()
        lib.fcg_score_options_init(ctypes.byref(so), ctypes.sizeof(so))
        so.mu = po.mu
        so.center_of_mass[:] = st.center_of_mass[:]
        so.torque_scale = st.torque_scale
        sc = F.ContactScore(struct_size=ctypes.sizeof(F.ContactScore))
        F.check(lib, lib.fcg_score_contacts(ctypes.byref(sc), pts, nrm, ctypes.byref(so)), "score")
        put(f"score force_closure {sc.force_closure}")
        put(f"score_epsilon {hexd([sc.epsilon])}")
        put(f"score_torque_scale {hexd([sc.torque_scale])}")
        put(f"score_center_of_mass {hexd(sc.center_of_mass)}")
        sc = F.ContactScore(struct_size=ctypes.sizeof(F.ContactScore))
        snapped = (ctypes.c_uint32 * 4)()
        F.check(lib, lib.fcg_score_contacts_on_object(ctypes.byref(sc), snapped, obj, pts, ctypes.byref(so)),
                "score_on_object")
        put(f"score_on_object force_closure {sc.force_closure} faces {' '.join(map(str, snapped))}")
        put(f"score_on_object_epsilon {hexd([sc.epsilon])}")
        # out_faces may be NULL (score.h); the score is the same.
        again = F.ContactScore(struct_size=ctypes.sizeof(F.ContactScore))
        F.check(lib, lib.fcg_score_contacts_on_object(ctypes.byref(again), None, obj, pts, ctypes.byref(so)),
                "score_on_object without faces")
        assert (again.force_closure, again.epsilon) == (sc.force_closure, sc.epsilon)
        # On the grasp's own faces: the plan's epsilon.
        F.check(lib, lib.fcg_score_contacts_on_faces(ctypes.byref(again), obj, pts, g.faces, ctypes.byref(so)),
                "score_on_faces")
        assert again.force_closure == 1 and abs(again.epsilon - g.epsilon) <= 1e-9
    lib.fcg_plan_result_destroy(res)
    lib.fcg_object_destroy(obj)

    missing = ctypes.c_void_p()
    s = lib.fcg_object_load_file(ctypes.byref(missing), b"/nonexistent/mesh.stl", None)
    assert missing.value is None and lib.fcg_last_error().decode() != ""
    put(f"missing_file status {s} {lib.fcg_status_string(s).decode()}")
    return "\n".join(out) + "\n", grasps


@pytest.mark.parametrize("name", sorted(MESHES))
def test_ctypes_answers_equal_the_c_apis(lib, tmp_path, name):
    text, mu = MESHES[name]
    mesh = tmp_path / f"{name}.obj"
    mesh.write_text(text)
    mine, grasps = python_dump(lib, str(mesh), mu)
    env = dict(os.environ, LD_LIBRARY_PATH=LIBDIR)
    ref = subprocess.run([os.environ["FCG_REFERENCE_DUMP"], str(mesh), mu], env=env, capture_output=True,
                         text=True, check=True).stdout
    assert mine == ref
    # And the answers are grasps: force closure, positive epsilon.
    assert grasps and all(g.force_closure == 1 and g.epsilon > 0 for g in grasps)
    assert "score force_closure 1" in mine and "missing_file status 10 " in mine


def test_struct_mirrors_match_the_committed_layout():
    layout = {}
    with open(os.environ["FCG_STRUCT_LAYOUT"]) as f:
        for line in f:
            w = line.split()
            layout[w[0]] = w[1:]
    for cname, cls in F.STRUCTS.items():
        assert layout[cname][:2] == ["size", str(ctypes.sizeof(cls))], cname
        fields = [k for k in layout if k.startswith(cname + ".")]
        assert [k.split(".", 1)[1] for k in fields] == [n for n, _ in cls._fields_], cname
        for k in fields:
            fname = k.split(".", 1)[1]
            fld = getattr(cls, fname)
            assert layout[k] == ["offset", str(fld.offset), "size", str(fld.size)], k


def test_library_versions(lib):
    assert lib.fcg_abi_version() == ABI
    assert lib.fcg_version_string().decode() == os.environ["FCG_VERSION"]


def test_a_python_progress_callback_reports_and_stops_the_search(lib, tmp_path):
    # A 24-gon prism: 26 faces, 14,950 face sets, seconds of search over
    # every set (with its 48 rotations it would be done in 0.04 s, around
    # the second report); the callback (called from the library's threads,
    # ctypes takes the GIL) stops it at its second report.
    path = tmp_path / "prism24.obj"
    path.write_text(prism_obj(24))
    obj = ctypes.c_void_p()
    F.check(lib, lib.fcg_object_load_file(ctypes.byref(obj), str(path).encode(), None), "load")
    calls = []

    def report(examined, total, valid, elapsed_s, payload):
        calls.append((examined, total, valid, elapsed_s, payload))
        return 1 if len(calls) >= 2 else 0

    cb = F.ProgressCallback(report)  # kept alive until the plan returns
    po = F.PlanOptions()
    F.check(lib, lib.fcg_plan_options_init(ctypes.byref(po), ctypes.sizeof(po)), "plan_options_init")
    assert po.progress_interval_s == 0.25 and not po.progress
    po.mu = 0.25
    po.threads = 2
    po.use_symmetry = 0
    po.progress = cb
    po.progress_payload = 1234
    po.progress_interval_s = 0.02
    res = ctypes.c_void_p()
    F.check(lib, lib.fcg_plan_grasps(ctypes.byref(res), obj, ctypes.byref(po)), "plan")
    st = F.PlanStats(struct_size=ctypes.sizeof(F.PlanStats))
    F.check(lib, lib.fcg_plan_result_stats(ctypes.byref(st), res), "stats")
    assert len(calls) == 2, calls
    assert all(c[1] == 14950 and c[4] == 1234 and c[2] <= c[0] for c in calls), calls
    assert calls[0][3] >= 0.02 and calls[1][3] >= calls[0][3] + 0.02 - 1e-3, calls
    assert st.complete == 0 and calls[1][0] <= st.face_sets_examined < st.face_sets_total == 14950
    lib.fcg_plan_result_destroy(res)
    lib.fcg_object_destroy(obj)
