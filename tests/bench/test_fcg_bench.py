"""fcg-bench runs, prints one JSON document, and its --anytime runs are what
they say: searches capped at 1, 3, 10, 30, ... face sets, then the complete
search, whose best epsilon fcg-tool finds too on the same solid."""
import json
import os
import subprocess
import tempfile
from math import comb

import pytest


@pytest.fixture(scope="module")
def bench_doc():
    path = os.environ.get("FCG_BENCH")
    # Run through CTest, which sets FCG_BENCH; without it the test must fail, not skip.
    assert path and os.path.exists(path), "FCG_BENCH must name the fcg-bench binary (run through ctest)"
    r = subprocess.run([path, "--quick", "--no-first", "--repeat", "1", "--max-face-sets", "20", "--time-budget",
                        "0", "--threads", "1", "--anytime", "--anytime-limit", "100", "--json"],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


def test_rows(bench_doc):
    objs = {o["name"]: o for o in bench_doc["objects"]}
    assert list(objs)[:3] == ["tetrahedron", "cube", "octahedron"]
    for o in objs.values():
        assert "error" not in o, o
        assert o["face_sets_total"] == comb(o["faces"], 4)
        assert o["face_sets_examined"] == min(20, o["face_sets_searchable"])
        assert o["complete"] == (o["face_sets_searchable"] <= 20)
    assert objs["cube"]["faces"] == 6 and objs["rhombicuboctahedron"]["faces"] == 26


def test_anytime_caps(bench_doc):
    done = 0
    for o in bench_doc["objects"]:
        a = o["anytime"]
        total = o["face_sets_searchable"]
        if total > 100:
            assert a == {"status": "too-large", "runs": []}, o["name"]
            continue
        done += 1
        assert a["status"] == "done", o["name"]
        caps = [r["face_set_cap"] for r in a["runs"]]
        expected = [c for d in (1, 10, 100) for c in (d, 3 * d) if c < total] + [None]
        assert caps == expected, o["name"]
        for r in a["runs"]:
            assert r["face_sets_examined"] == (r["face_set_cap"] or total)
            assert r["time_total_s"] > 0
            # Every capped search of these solids finds a grasp (the first set is valid).
            assert 0 < r["top_epsilon"] <= r["best_epsilon"] < 1, (o["name"], r)
    assert done == 4  # tetrahedron, cube, octahedron, prism-4


def test_complete_search_matches_fcg_tool(bench_doc):
    # The grasps do not change under translation and scaling (torques are
    # divided by the largest vertex distance, margins and boxes are relative)
    # nor with the face numbering (pipeline.Invariance*), so fcg-tool on a
    # moved, scaled, renumbered cube (exact in the floats assimp reads) finds
    # the same best epsilon. Before sets were ordered by their own geometry
    # this gave 0.0543 against 0.0735.
    tool = os.environ.get("FCG_TOOL")
    assert tool and os.path.exists(tool)
    cube = next(o for o in bench_doc["objects"] if o["name"] == "cube")
    v = [(x, y, z) for x in (0, 2) for y in (0, 2) for z in (0, 2)]
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "cube.obj")
        with open(path, "w") as f:
            f.writelines(f"v {x + 5} {y - 1} {z}\n" for x, y, z in v)
            f.writelines(f"f {a + 1} {b + 1} {c + 1} {e + 1}\n" for a, b, c, e in quads)
        r = subprocess.run([tool, "grasp", "--json", "--threads", "1", path], capture_output=True, text=True,
                           timeout=120)
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout)
    assert doc["search"]["complete"] and doc["faces"] == 6
    best = max(g["epsilon"] for g in doc["grasps"])
    assert abs(cube["anytime"]["runs"][-1]["best_epsilon"] - best) < 1e-9


def test_only_picks_objects_by_name():
    path = os.environ.get("FCG_BENCH")
    assert path and os.path.exists(path), "FCG_BENCH must name the fcg-bench binary (run through ctest)"
    args = [path, "--quick", "--no-first", "--repeat", "1", "--max-face-sets", "5", "--json"]
    r = subprocess.run(args + ["--only", "octahedron,cube"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    # Corpus order, not the order given.
    doc = json.loads(r.stdout)
    assert [o["name"] for o in doc["objects"]] == ["cube", "octahedron"]
    assert doc["options"]["only"] == ["octahedron", "cube"]
    for bad in ("no-such-object", "cube,,octahedron", ""):
        r = subprocess.run(args + ["--only", bad], capture_output=True, text=True, timeout=120)
        assert r.returncode == 2, (bad, r.stdout)
        assert "--only" in r.stderr and r.stdout == "", (bad, r.stderr)
