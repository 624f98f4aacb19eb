"""fcg-bench runs, prints one JSON document, and its --anytime runs are what
they say: searches capped at 1, 3, 10, 30, ... face sets, then the complete
search."""
import json
import os
import subprocess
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

