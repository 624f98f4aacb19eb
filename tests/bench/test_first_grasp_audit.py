"""tools/first_grasp_audit.py runs and its bookkeeping holds: the meshes it
makes are closed, their triangles face outwards (fcg-tool loads them without
repairs and finds the volume of the shape they sample), and a mesh that gets
a grasp at cap K got none at K / 2."""
import json
import os
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tools"))
import first_grasp_audit as audit  # noqa: E402


def tool():
    path = os.environ.get("FCG_TOOL")
    # Run through CTest, which sets FCG_TOOL; without it the test must fail, not skip.
    assert path and os.path.exists(path), "FCG_TOOL must name the fcg-tool binary (run through ctest)"
    return path


def test_meshes_are_closed_outward_and_of_the_right_volume():
    # Volumes of the shapes sampled, from the noise-free meshes' own formulas
    # (the tessellation cuts a little off: within 3% at 5,000 triangles).
    expected = {"box": 1 * 0.8 * 0.6, "cylinder": np.pi * 0.25 * 1.2, "cone": np.pi * 1.5 / 3,
                "sphere": 4 / 3 * np.pi, "ellipsoid_flat": 4 / 3 * np.pi * 0.7 * 0.25,
                "torus": 2 * np.pi ** 2 * 1.0 * 0.35 ** 2}
    with tempfile.TemporaryDirectory() as tmp:
        for kind, volume in expected.items():
            verts, tris, _ = audit.mesh(kind, 5000, 0.0, 1)
            path = os.path.join(tmp, kind + ".off")
            audit.write_off(path, verts, tris)
            r = subprocess.run([tool(), "faces", path, "--json"], capture_output=True, text=True, timeout=120)
            assert r.returncode == 0, (kind, r.stderr)
            doc = json.loads(r.stdout)
            rep = doc["report"]
            assert rep["reoriented_triangles"] == 0 and not rep["inside_out"], (kind, rep)
            assert rep["bodies_found"] == 1 and rep["degenerate_triangles"] == 0, (kind, rep)
            assert abs(doc["volume"] - volume) < 0.03 * volume, (kind, doc["volume"], volume)


def test_first_grasp_caps_double_until_a_grasp():
    with tempfile.TemporaryDirectory() as tmp:
        verts, tris, size = audit.mesh("box", 1000, 0.01, 7)
        path = os.path.join(tmp, "box.off")
        audit.write_off(path, verts, tris)
        faces, excluded, cap, seconds = audit.first_grasp(tool(), path, 0.001 * size, 64, 1)
        assert faces > 900 and excluded == 0 and cap is not None and seconds > 0
        if cap > 1:  # the cap before it gave none
            r = subprocess.run([tool(), "grasp", path, "--edge-margin", repr(0.001 * size), "--max-face-sets",
                                str(cap // 2), "--threads", "1", "--json"], capture_output=True, text=True)
            assert r.returncode == 3 and json.loads(r.stdout)["grasps"] == []
    out = subprocess.run([sys.executable, os.path.join(HERE, "..", "..", "tools", "first_grasp_audit.py"),
                          "--fcg-tool", tool(), "--kinds", "box,cone", "--triangles", "1000", "--noise", "0.01",
                          "--max-cap", "64"], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    rows = out.stdout.strip().splitlines()
    assert len(rows) == 4 and rows[-1].startswith("first grasp under 10 ms: ") and rows[-1].endswith(" of 2")


def test_load_options_reach_every_run():
    # --load: a box scanned at 0.1% noise has its six sides back as faces.
    out = subprocess.run([sys.executable, os.path.join(HERE, "..", "..", "tools", "first_grasp_audit.py"),
                          "--fcg-tool", tool(), "--kinds", "box", "--triangles", "1000", "--noise", "0.001",
                          "--max-cap", "64", "--load=--fit-face-planes --coplanar-angle 30 --coplanar-distance 2.5e-3"],
                         capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    row = out.stdout.strip().splitlines()[1].split()
    assert row[:4] == ["box", row[1], "0.001", "6"] and row[4] != "none", row
