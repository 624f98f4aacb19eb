"""fcg-verify-bench runs and its table holds together: every grasp the
planner returned (verified at the default 8 cone edges) is certified by the
nearest-facet search at 8 edges, and its epsilon is qhull's to round-off."""
import os
import subprocess


def test_table():
    path = os.environ.get("FCG_VERIFY_BENCH")
    # Run through CTest, which sets FCG_VERIFY_BENCH; without it the test must fail, not skip.
    assert path and os.path.exists(path), "FCG_VERIFY_BENCH must name the fcg-verify-bench binary (run through ctest)"
    r = subprocess.run([path, "--quick", "--repeat", "1"], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    rows = {}
    for line in r.stdout.splitlines():
        f = line.split()
        if len(f) == 10 and f[1].isdigit() and f[6].endswith("x"):
            rows[(f[0], int(f[1]))] = f
    names = ["tetrahedron", "cube", "octahedron", "prism-4", "dodecahedron", "prism-10", "icosahedron",
             "rhombicuboctahedron"]
    assert sorted(rows) == sorted((n, e) for n in names for e in (4, 8)), r.stdout
    for (name, edges), f in rows.items():
        grasps, answered = int(f[2]), int(f[3])
        assert grasps >= 3 and 0 <= answered <= grasps, f
        if edges == 8:
            assert answered == grasps, f
        if answered:
            assert float(f[9]) <= 1e-12, f
            assert float(f[8]) > 0, f
            assert float(f[4]) > 0 and float(f[5]) > 0, f


def test_bad_usage():
    path = os.environ["FCG_VERIFY_BENCH"]
    for args in (["--repeat", "0"], ["--mu", "nan"], ["--frobnicate"]):
        r = subprocess.run([path] + args, capture_output=True, text=True, timeout=60)
        assert r.returncode == 2 and "usage" in r.stderr, args
