"""fcg-tool grasp: exit codes, JSON, and every returned grasp checked here
independently: force closure from scipy's hull of wrenches built in numpy,
contacts on their faces, four different faces."""
import json
import math
import os
import resource
import subprocess

import numpy as np
import pytest

from conftest import run
from fcg_checks import wrench_hull_margin
from fcg_meshes import CUBE_OBJ

# Regular tetrahedron at alternate cube corners (centroid at the origin).
TETRA_OBJ = """v 1 1 1\nv 1 -1 -1\nv -1 1 -1\nv -1 -1 1
f 1 2 3\nf 1 4 2\nf 1 3 4\nf 2 4 3
"""


def faces_of(tool, mesh):
    doc = json.loads(run(tool, "faces", "--json", mesh).stdout)
    return {f["id"]: f for f in doc["face_table"]}


def check_grasps(tool, mesh, doc):
    faces = faces_of(tool, mesh)
    com = np.array(doc["center_of_mass"])
    assert doc["grasps"], "no grasp"
    for g in doc["grasps"]:
        assert g["force_closure"] is True and g["epsilon"] > 0
        assert len(set(g["faces"])) == 4 and [c["face"] for c in g["contacts"]] == g["faces"]
        for c in g["contacts"]:
            f = faces[c["face"]]
            n = np.array(f["normal"])
            assert np.allclose(c["normal"], n, atol=1e-12)
            # on the face's plane
            assert abs(n.dot(np.array(c["point"]) - np.array(f["polygon"][0]))) < 1e-9
            assert abs(np.linalg.norm(c["force_direction"]) - 1) < 1e-9
        # A 16-edge cone on the same tangent axes (the library's documented
        # rule, rebuilt here) contains the library's 8-edge one, so a grasp
        # the library calls force closure must pass here too.
        assert wrench_hull_margin(g["contacts"], doc["mu"], com, doc["torque_scale"]) > 0


def test_cube_grasps_verified_independently(tool, tmp_path):
    mesh = str(tmp_path / "cube.obj")
    (tmp_path / "cube.obj").write_text(CUBE_OBJ)
    r = run(tool, "grasp", mesh, "--mu", "0.25", "--json")
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout)
    for key in ("fcg_version", "mesh", "mu", "faces", "center_of_mass", "torque_scale", "search", "grasps"):
        assert key in doc
    assert doc["faces"] == 6 and doc["mu"] == 0.25
    assert abs(doc["torque_scale"] - math.sqrt(3) / 2) < 1e-12
    s = doc["search"]
    assert s["complete"] is True and s["face_sets"] == 15 and s["orientation_ok"] == 15
    assert sorted(g["type"] for g in doc["grasps"]) == ["concurrent", "flat-pencil", "regulus"]
    check_grasps(tool, mesh, doc)


def test_frictionless_cube_has_no_grasp(tool, tmp_path):
    (tmp_path / "cube.obj").write_text(CUBE_OBJ)
    r = run(tool, "grasp", str(tmp_path / "cube.obj"), "--mu", "0")
    assert r.returncode == 3
    assert "no face set passed orientation" in r.stdout
    r = run(tool, "grasp", str(tmp_path / "cube.obj"), "--mu", "0", "--json")
    assert r.returncode == 3 and json.loads(r.stdout)["grasps"] == []
    assert "no face set passed orientation" in r.stderr


def test_frictionless_tetrahedron_grasp_fails_verification(tool, tmp_path):
    # Its normals span R^3 without friction, so the set passes orientation
    # and position, but four frictionless contacts never hold an object.
    (tmp_path / "tetra.obj").write_text(TETRA_OBJ)
    r = run(tool, "grasp", str(tmp_path / "tetra.obj"), "--mu", "0", "--json")
    assert r.returncode == 3
    doc = json.loads(r.stdout)
    assert doc["grasps"] == [] and doc["search"]["valid"] == 1
    assert doc["search"]["verification_rejected"] >= 1
    assert "every constructed grasp failed verification" in r.stderr


def test_tetrahedron_concurrent_grasp_at_face_centres(tool, tmp_path):
    mesh = str(tmp_path / "tetra.obj")
    (tmp_path / "tetra.obj").write_text(TETRA_OBJ)
    r = run(tool, "grasp", mesh, "--json", "--types", "concurrent")
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout)
    check_grasps(tool, mesh, doc)
    g = doc["grasps"][0]
    assert g["type"] == "concurrent"
    centres = {tuple(np.round(-np.array(c) / 3, 9)) for c in [(1, 1, 1), (1, -1, -1), (-1, 1, -1), (-1, -1, 1)]}
    for c in g["contacts"]:
        assert min(np.linalg.norm(np.array(c["point"]) - np.array(x)) for x in centres) < 1e-6
        # the line of action through the contact passes through the centroid
        p, d = np.array(c["point"]), np.array(c["force_direction"])
        assert np.linalg.norm(np.cross(-p, d)) < 1e-6


def test_search_cap_reports_incomplete(tool):
    r = run(tool, "grasp", "--max-face-sets", "50", "--json")
    assert r.returncode in (0, 3)
    s = json.loads(r.stdout)["search"]
    assert s["complete"] is False and s["face_sets"] == 50 and s["face_sets_total"] == 14950


def test_bad_grasp_arguments(tool, tmp_path):
    (tmp_path / "cube.obj").write_text(CUBE_OBJ)
    m = str(tmp_path / "cube.obj")
    for args, text in ((["--mu", "-1"], "grasp: --mu must be a friction coefficient >= 0 (0: frictionless), got '-1'\n"),
                       (["--time-budget", "-0.5"], "grasp: --time-budget must be a number of seconds >= 0 "
                                                   "(0: no budget), got '-0.5'\n"),
                       (["--mu", "abc"], "needs a number"), (["--mu", "nan"], "needs a number"),
                       (["--types", "banana"], "unknown grasp type"), (["--mu"], "needs a value"),
                       (["--top", "0"], "grasp: --top must be a whole number from 1 to 1000000, got '0'\n"),
                       (["--top", "1000001"], "--top must be a whole number from 1 to 1000000, got '1000001'"),
                       (["--top", "1.5"], "--top must be a whole number"),
                       (["--edge-margin", "-5"], "grasp: --edge-margin must be a length >= 0 (leave it out for the "
                                                 "default), got '-5'\n"),
                       (["--edge-margin", "-1e-300"], "--edge-margin must be a length >= 0"),
                       (["--frob"], "unknown option"),
                       # Plain decimal numbers only (strtod alone took these), and counts as digits.
                       (["--mu", " 0.25"], "--mu needs a number, got ' 0.25'"),
                       (["--mu", "0.25 "], "--mu needs a number, got '0.25 '"),
                       (["--mu", "0x1p-3"], "--mu needs a number"), (["--mu", "inf"], "needs a number"),
                       (["--mu", "1e999"], "--mu is out of range, got '1e999'"),
                       (["--cone-edges", "1e1"], "--cone-edges must be a whole number from 3 to 64, got '1e1'"),
                       (["--threads", "2.0"], "--threads must be a whole number"),
                       (["--max-face-sets", "1e3"], "--max-face-sets must be a whole number"),
                       (["--max-face-sets", "99999999999999999999999"], "--max-face-sets must be a whole number")):
        r = run(tool, "grasp", m, *args)
        assert r.returncode == 2, (args, r.returncode, r.stderr)
        assert text in r.stderr, (args, r.stderr)
        # the C API's names
        for field in ("max_face_sets_returned", "edge_margin", "time_budget_s", "plan_grasps"):
            assert field not in r.stderr, (args, r.stderr)
    assert run(tool, "grasp", str(tmp_path / "missing.stl")).returncode == 2
    # An underflow is that tiny number as rounded (5e-324 was "needs a number"), a sign is allowed.
    for mu in ("5e-324", "1e-400", "+0.25"):
        r = run(tool, "grasp", m, "--mu", mu, "--json")
        assert r.returncode in (0, 3) and json.loads(r.stdout)["mu"] == float(mu), (mu, r.stderr)
    # The ends of the ranges are taken: an edge margin of 0 is a length, not the default.
    r = run(tool, "grasp", m, "--edge-margin", "0", "--top", "1000000", "--json")
    assert r.returncode == 0 and json.loads(r.stdout)["edge_margin"] == 0, r.stderr
    help_text = run(tool, "grasp", "--help").stdout
    assert "--top K          grasps for the best K face sets, 1..1000000" in help_text
    assert "--edge-margin L  contacts stay L >= 0 inside their faces" in help_text


def test_check_scores_grasp_output_and_own_contacts(tool, tmp_path):
    mesh = tmp_path / "cube.obj"
    mesh.write_text(CUBE_OBJ)
    r = run(tool, "grasp", str(mesh), "--json")
    assert r.returncode == 0
    (tmp_path / "g.json").write_text(r.stdout)
    planned = json.loads(r.stdout)["grasps"]
    r = run(tool, "check", str(mesh), str(tmp_path / "g.json"), "--json")
    assert r.returncode == 0, r.stderr
    checked = json.loads(r.stdout)["results"]
    assert len(checked) == len(planned)
    for p, c in zip(planned, checked):
        assert c["force_closure"] is True and c["faces"] == p["faces"]
        assert abs(c["epsilon"] - p["epsilon"]) < 1e-9
    # Four contacts at the centres of four side faces at mid-height: force closure with friction only.
    own = {"mu": 0.25, "contacts": [{"point": p} for p in ([0.5, 0, 0.5], [0.5, 1, 0.5], [0, 0.5, 0.5], [1, 0.5, 0.5])]}
    (tmp_path / "own.json").write_text(json.dumps(own))
    r = run(tool, "check", str(mesh), str(tmp_path / "own.json"))
    assert r.returncode == 0 and "force closure" in r.stdout
    r = run(tool, "check", str(mesh), str(tmp_path / "own.json"), "--mu", "0")
    assert r.returncode == 3 and "NOT force closure" in r.stdout
    # All four on one face: never force closure.
    bad = [[0.2, 0.2, 0], [0.8, 0.2, 0], [0.8, 0.8, 0], [0.2, 0.8, 0]]
    (tmp_path / "one.json").write_text(json.dumps(bad))
    r = run(tool, "check", str(mesh), str(tmp_path / "one.json"), "--mu", "0.5")
    assert r.returncode == 3


def test_check_asks_for_the_mesh_a_grasp_output_names(tool, tmp_path):
    (tmp_path / "cube.obj").write_text(CUBE_OBJ)
    r = run(tool, "grasp", str(tmp_path / "cube.obj"), "--json")
    (tmp_path / "g.json").write_text(r.stdout)
    r = run(tool, "check", str(tmp_path / "g.json"))  # no MESH: not scored on the built-in example
    assert r.returncode == 2, (r.returncode, r.stderr)
    assert f"g.json was planned on the mesh '{tmp_path / 'cube.obj'}'" in r.stderr, r.stderr
    assert run(tool, "check", str(tmp_path / "cube.obj"), str(tmp_path / "g.json")).returncode == 0
    r = run(tool, "grasp", "--json")  # the built-in example's own output checks without MESH
    (tmp_path / "ex.json").write_text(r.stdout)
    r = run(tool, "check", str(tmp_path / "ex.json"))
    assert r.returncode == 0, r.stderr


def test_check_scores_on_nearest_faces_a_document_of_another_face_count(tool, tmp_path):
    # A cube with one corner raised 0.005: 7 faces by default, 6 when the
    # bent sides are merged. A document planned on the 7 names faces that
    # the 6-face object numbers otherwise: its points go to their nearest
    # faces, with a warning, and the epsilon is that of those faces.
    mesh = tmp_path / "bent.obj"
    mesh.write_text(CUBE_OBJ.replace("v 1 1 1", "v 1 1 1.005"))
    merge = ["--coplanar-angle", "1", "--coplanar-distance", "1e-2"]
    r = run(tool, "grasp", str(mesh), "--top", "5", "--json")
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout)
    assert doc["faces"] == 7
    (tmp_path / "g.json").write_text(r.stdout)
    r = run(tool, "check", str(mesh), str(tmp_path / "g.json"), "--json")
    assert r.returncode == 0 and "warning" not in r.stderr, r.stderr
    r = run(tool, "check", str(mesh), str(tmp_path / "g.json"), "--json", *merge)
    assert r.returncode in (0, 3), r.stderr
    assert "was planned on a mesh of 7 faces (its \"faces\"), and " in r.stderr and "has 6:" in r.stderr, r.stderr
    assert r.stderr.count("warning") == 1, r.stderr
    # The same as a document naming no faces, on the 6-face object.
    bare = {"mu": doc["mu"], "grasps": [{"contacts": [{"point": k["point"]} for k in g["contacts"]]} for g in doc["grasps"]]}
    (tmp_path / "bare.json").write_text(json.dumps(bare))
    r2 = run(tool, "check", str(mesh), str(tmp_path / "bare.json"), "--json", *merge)
    assert r2.returncode == r.returncode, r2.stderr
    assert json.loads(r.stdout)["results"] == json.loads(r2.stdout)["results"]
    for bad, got in (("7.5", "got 7.5"), ("-1", "got -1"), ("\"seven\"", "got a string")):
        (tmp_path / "b.json").write_text('{"faces": %s, "mu": 0.25, "contacts": %s}' % (bad, json.dumps(bare["grasps"][0]["contacts"])))
        r = run(tool, "check", str(mesh), str(tmp_path / "b.json"))
        assert r.returncode == 2 and f"\"faces\" must be the face count of the mesh it was planned on (a whole number), {got}" in r.stderr, (bad, r.stderr)


def test_check_bad_input(tool, tmp_path):
    mesh = tmp_path / "cube.obj"
    mesh.write_text(CUBE_OBJ)
    (tmp_path / "broken.json").write_text('{"mu": 0.25, "contacts": [')
    r = run(tool, "check", str(mesh), str(tmp_path / "broken.json"))
    assert r.returncode == 2 and "not valid JSON" in r.stderr
    (tmp_path / "nomu.json").write_text(json.dumps([[0.5, 0, 0.5]] * 4))
    r = run(tool, "check", str(mesh), str(tmp_path / "nomu.json"))
    assert r.returncode == 2 and "friction coefficient" in r.stderr
    for mu, kind in (('"0.5"', "a string"), ("null", "null"), ("[0.5]", "an array")):
        (tmp_path / "mu.json").write_text('{"mu": ' + mu + ', "contacts": [[0.5, 0, 0.5], [0.5, 1, 0.5], '
                                          '[0, 0.5, 0.5], [1, 0.5, 0.5]]}')
        r = run(tool, "check", str(mesh), str(tmp_path / "mu.json"))
        assert r.returncode == 2 and f'mu.json: "mu" must be a number, got {kind}\n' in r.stderr, r.stderr
        r = run(tool, "check", str(mesh), str(tmp_path / "mu.json"), "--mu", "0.5")  # --mu wins
        assert r.returncode == 0, r.stderr
    for value in ("nan", "inf", "abc", ""):  # quoted, as grasp quotes it
        r = run(tool, "check", str(mesh), str(tmp_path / "nomu.json"), "--mu", value)
        assert r.returncode == 2 and f"check: --mu needs a number, got '{value}'\n" in r.stderr, r.stderr
    r = run(tool, "check", str(mesh), str(tmp_path / "nomu.json"), "--mu")
    assert r.returncode == 2 and "check: --mu needs a value\n" in r.stderr, r.stderr
    r = run(tool, "check", str(mesh), str(tmp_path / "nomu.json"), "--mu", "-0.1")
    assert r.returncode == 2 and "check: --mu must be a friction coefficient >= 0 (0: frictionless), got '-0.1'\n" \
        in r.stderr, r.stderr
    (tmp_path / "three.json").write_text(json.dumps({"mu": 0.3, "contacts": [[0.5, 0, 0.5]] * 3}))
    r = run(tool, "check", str(mesh), str(tmp_path / "three.json"))
    assert r.returncode == 2 and "exactly four" in r.stderr
    (tmp_path / "air.json").write_text(json.dumps({"mu": 0.3, "contacts": [[0.5, 0, 0.5]] * 3 + [[5, 5, 5]]}))
    r = run(tool, "check", str(mesh), str(tmp_path / "air.json"))
    assert r.returncode == 2 and "from the object's surface" in r.stderr
    assert run(tool, "check", str(mesh), str(tmp_path / "missing.json")).returncode == 2


OWN_CONTACTS = {"mu": 0.25, "contacts": [[0.5, 0, 0.5], [0.5, 1, 0.5], [0, 0.5, 0.5], [1, 0.5, 0.5]]}


def sanitized(tool):
    with open(tool, "rb") as f:
        return b"__asan_init" in f.read()


def run_limited(tool, *args, address_space=1 << 30):
    """run() with the address space capped, so that a tool that reads without
    a limit fails here instead of taking the machine's memory (not under ASan,
    whose shadow memory needs terabytes of address space)."""
    def cap():
        resource.setrlimit(resource.RLIMIT_AS, (address_space, address_space))
    return subprocess.run([tool, *args], capture_output=True, text=True, timeout=120,
                          preexec_fn=None if sanitized(tool) else cap)


def test_check_reads_only_regular_files_of_at_most_16_mib(tool, tmp_path):
    mesh = tmp_path / "cube.obj"
    mesh.write_text(CUBE_OBJ)
    r = run_limited(tool, "check", str(mesh), str(tmp_path))
    assert r.returncode == 2 and f"{tmp_path}: is a directory" in r.stderr, r.stderr
    r = run_limited(tool, "check", str(mesh), "/dev/zero")
    assert r.returncode == 2 and "/dev/zero: not a regular file" in r.stderr, (r.returncode, r.stderr)
    os.mkfifo(tmp_path / "fifo")  # refused, not waited on for a writer
    r = run_limited(tool, "check", str(mesh), str(tmp_path / "fifo"))
    assert r.returncode == 2 and "not a regular file" in r.stderr, r.stderr
    # Exactly 16 MiB (valid JSON padded with spaces) is read; one byte more is not.
    text = json.dumps(OWN_CONTACTS)
    (tmp_path / "at.json").write_text(text + " " * ((16 << 20) - len(text)))
    r = run_limited(tool, "check", str(mesh), str(tmp_path / "at.json"))
    assert r.returncode == 0 and "force closure" in r.stdout, r.stderr
    (tmp_path / "over.json").write_text(text + " " * ((16 << 20) + 1 - len(text)))
    r = run_limited(tool, "check", str(mesh), str(tmp_path / "over.json"))
    assert r.returncode == 2 and "larger than the limit of 16 MiB" in r.stderr, r.stderr
    r = run(tool, "check", "--help")
    assert "at most 16 MiB" in r.stdout


def test_out_of_memory_is_exit_2_not_an_abort(tool, tmp_path):
    # Within the size limit, but 8 million numbers need about 1 GB parsed: with
    # 256 MB of address space that is std::bad_alloc, which must be a message.
    if sanitized(tool):  # the one skip: the property does not exist in that build
        pytest.skip("ASan's operator new reports out of memory and aborts; it never throws std::bad_alloc")
    mesh = tmp_path / "cube.obj"
    mesh.write_text(CUBE_OBJ)
    (tmp_path / "numbers.json").write_text("[" + "0," * ((8 << 20) - 2) + "0]")
    r = run_limited(tool, "check", str(mesh), str(tmp_path / "numbers.json"), address_space=256 << 20)
    assert r.returncode == 2 and r.stderr == "fcg-tool: out of memory\n", (r.returncode, r.stderr)


def test_check_reads_strict_json(tool, tmp_path):
    mesh = tmp_path / "cube.obj"
    mesh.write_text(CUBE_OBJ)
    c = OWN_CONTACTS["contacts"]

    def check(text):
        (tmp_path / "c.json").write_bytes(text.encode() if isinstance(text, str) else text)
        return run(tool, "check", str(mesh), str(tmp_path / "c.json"))

    def refused(text, message):
        r = check(text)
        assert r.returncode == 2 and f"not valid JSON: {message}\n" in r.stderr, (text, r.stderr)

    # A key twice is refused where the second one starts (it used to merge
    # the two arrays into four contacts), also when spelled with escapes.
    text = json.dumps({"mu": 0.25, "contacts": c[:2]})[:-1] + ', "contacts": ' + json.dumps(c[2:]) + "}"
    refused(text, f'duplicate key "contacts" at byte {text.rindex(chr(34) + "contacts")}')
    text = '{"mu": 0.25, "contacts": [], "\\u0063ontacts": []}'
    refused(text, f"duplicate key \"contacts\" at byte {text.index(chr(92)) - 1}")
    text = '{"mu": 0.25, "contacts": [{"point": [0, 0, 0], "point": [1, 1, 1]}]}'
    refused(text, f'duplicate key "point" at byte {text.rindex(chr(34) + "point")}')
    # Numbers are RFC 8259's: these are not.
    for bad in (".5", "-.5", "5.", "1.e5", "1e", "1e+", "+1", "-", "Infinity", "NaN"):
        text = '{"mu": 0.25, "contacts": [[' + bad + ", 0, 0.5]]}"
        r = check(text)
        assert r.returncode == 2 and f"at byte {text.index(bad)}\n" in r.stderr, (bad, r.stderr)
    refused('{"mu": 01}', "invalid number (leading zero) at byte 7")
    refused('{"mu": -00.5}', "invalid number (leading zero) at byte 7")
    refused('{"mu": 1e400}', "number out of range at byte 7")
    # An underflow is zero, as strtod has it (it was "out of range"): mu 0 here;
    # an overflow with a negative exponent is still one.
    for tiny in ("1e-400", "0." + "0" * 400 + "1"):
        r = check('{"mu": ' + tiny + ', "contacts": [[0.5, 0, 0.5], [0.5, 1, 0.5], [0, 0.5, 0.5], [1, 0.5, 0.5]]}')
        assert r.returncode == 3 and "out of range" not in r.stderr, (tiny[:10], r.returncode, r.stderr)
    refused('{"mu": 1' + "0" * 400 + 'e-1}', "number out of range at byte 7")
    # ... and these are, with \u escapes decoded (a key "mu" spelled so).
    r = check('{"\\u006du": 25e-2, "contacts": [[5E-1, -0, 0.5e+0], [0.5, 1, 0.5], [0, 0.5, 0.5], [1, 0.5, 0.5]]}')
    assert r.returncode == 0 and "force closure" in r.stdout, r.stderr
    for lone in ("\\ud800", "\\udc00\\ud800", "\\ud800\\u0041", "\\ud800x"):
        refused('{"mu": 0.25, "s": "' + lone + '"}', "unpaired surrogate in a \\u escape at byte 19")
    refused('{"mu": 0.25, "s": "\\u00g0"}', "invalid \\u escape at byte 19")
    text = '{"\\ud83d\\ude00": 1, "\U0001F600": 2}'  # a surrogate pair is one code point, as UTF-8
    refused(text, f'duplicate key "\U0001F600" at byte {len(text.encode()) - 10}')
    # A trailing comma is named, at the comma.
    text = json.dumps(OWN_CONTACTS)[:-2] + ",]}"
    refused(text, f"trailing comma at byte {len(text) - 3}")
    text = json.dumps(OWN_CONTACTS)[:-1] + ",\n}"
    refused(text, f"trailing comma at byte {len(text) - 3}")
    refused('{"mu": }', "expected a value at byte 7")
    # A leading UTF-8 byte order mark is skipped (RFC 8259 8.1 allows it);
    # offsets still count its three bytes. Anywhere else it is not JSON.
    bom = b"\xef\xbb\xbf"
    r = check(bom + json.dumps(OWN_CONTACTS).encode())
    assert r.returncode == 0 and "force closure" in r.stdout, r.stderr
    refused(bom + b'{"mu": .5}', "invalid number at byte 10")
    refused(b" " + bom + b"{}", "expected a value at byte 1")
    refused(bom, "unexpected end of input at byte 3")
    assert "byte order mark is skipped" in run(tool, "check", "--help").stdout


def test_time_budget_stops_the_search(tool):
    # The 26-face example needs seconds for all 14,950 sets when each is
    # evaluated; a 0.2 s budget must stop it early and say so (a functional
    # check, not a timing test).
    r = run(tool, "grasp", "--time-budget", "0.2", "--json", "--no-symmetry", "--threads", "1")
    assert r.returncode in (0, 3), r.stderr
    s = json.loads(r.stdout)["search"]
    assert s["complete"] is False and 0 < s["face_sets"] < s["face_sets_total"]


def test_symmetry_spares_sets_and_changes_no_number(tool):
    # The example's 24 rotations: the same counts, Q and epsilons with and
    # without them, with far fewer sets evaluated.
    runs = {}
    for flag in ([], ["--no-symmetry"]):
        r = run(tool, "grasp", "--json", "--top", "2", *flag)
        assert r.returncode == 0, r.stderr
        runs[bool(flag)] = json.loads(r.stdout)
    sym, full = runs[False], runs[True]
    assert sym["search"]["symmetry_order"] == 24 and full["search"]["symmetry_order"] == 1
    assert full["search"]["face_sets_evaluated"] == full["search"]["face_sets"] == 14950
    assert 14950 / 24 <= sym["search"]["face_sets_evaluated"] < 14950 / 10
    for key in ("complete", "face_sets", "orientation_ok", "valid", "concurrent_ok"):
        assert sym["search"][key] == full["search"][key], key
    assert len(sym["grasps"]) == len(full["grasps"])
    left = list(sym["grasps"])
    for g in full["grasps"]:
        match = [h for h in left if h["type"] == g["type"] and abs(h["quality"] - g["quality"]) < 1e-9
                 and abs(h["epsilon"] - g["epsilon"]) < 1e-9]
        assert match, g
        left.remove(match[0])
    r = run(tool, "grasp", "--no-symmetry", "--top", "1")
    assert r.returncode == 0 and "symmetry:" not in r.stdout
    r = run(tool, "grasp", "--top", "1")
    assert r.returncode == 0 and "symmetry:    24 rotations" in r.stdout


def icosphere_stl(path, subdivisions):
    t = (1 + 5 ** 0.5) / 2
    v = [np.array(p, float) / np.linalg.norm(p) for p in
         ([-1, t, 0], [1, t, 0], [-1, -t, 0], [1, -t, 0], [0, -1, t], [0, 1, t], [0, -1, -t], [0, 1, -t],
          [t, 0, -1], [t, 0, 1], [-t, 0, -1], [-t, 0, 1])]
    f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2), (10, 7, 6),
         (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10),
         (8, 6, 7), (9, 8, 1)]
    for _ in range(subdivisions):
        mids, nf = {}, []

        def mid(a, b):
            key = (min(a, b), max(a, b))
            if key not in mids:
                m = v[a] + v[b]
                v.append(m / np.linalg.norm(m))
                mids[key] = len(v) - 1
            return mids[key]
        for a, b, c in f:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            nf += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        f = nf
    with open(path, "w") as out:
        out.write("solid s\n")
        for tri in f:
            out.write("facet normal 0 0 0\nouter loop\n")
            for i in tri:
                out.write("vertex %.9g %.9g %.9g\n" % tuple(v[i]))
            out.write("endloop\nendfacet\n")
        out.write("endsolid s\n")
    return len(f)


def test_a_long_search_keeps_memory_to_the_best_sets(tool, tmp_path):
    # A 320-face sphere has 428 million face sets, over half of them valid at
    # mu 0.5. Keeping every valid set's candidate until the search ended took
    # about 170 MB per second of search (3.5 GB in 20 s, 2 threads); the
    # search now keeps those that can still be among the best.
    mesh = tmp_path / "sphere320.stl"
    assert icosphere_stl(mesh, 2) == 320
    # Under ASan the freed blocks of the candidate drops wait in its
    # quarantine (256 MB by default), which is not memory the search keeps:
    # 16 MB of it, so that the peak is the search's (ignored by other builds).
    # With the sets of the first faces first the sanitizer build now meets
    # 80,000-170,000 valid sets in the budget, and its default quarantine
    # took the peak to 265-451 MB, against 101 MB with 16 MB of it; the
    # release build peaks at 20 MB over 2.3 million.
    env = dict(os.environ)
    env["ASAN_OPTIONS"] = (env.get("ASAN_OPTIONS", "") + ":quarantine_size_mb=16").lstrip(":")
    p = subprocess.Popen([tool, "grasp", str(mesh), "--mu", "0.5", "--edge-margin", "0.01", "--time-budget", "4",
                          "--threads", "2", "--json"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env)
    out = p.stdout.read()
    err = p.stderr.read()
    _, status, usage = os.wait4(p.pid, 0)  # this child's own peak RSS (KiB)
    p.returncode = os.waitstatus_to_exitcode(status)
    assert p.returncode == 0, err
    s = json.loads(out)["search"]
    # Enough valid sets that the workers drop (at 8,192 each); the sanitizer
    # build gets through ~20 times fewer sets (42,000 valid) than the release
    # build's million, where keeping them all took 588 MB.
    assert s["complete"] is False and s["valid"] > 8192, s
    assert usage.ru_maxrss < 250 * 1024, (usage.ru_maxrss, s["valid"])


CUT_CUBE_OFF = """OFF
10 16 0
0 0 0
0 0 100
0 100 0
0 100 100
100 0 0
100 0 100
100 100 0
100 100 99.99
100 99.99 100
99.99 100 100
3 8 7 9
3 6 0 2
3 6 4 0
3 5 0 4
3 5 1 0
3 3 2 0
3 3 0 1
3 9 6 2
3 9 7 6
3 9 2 3
3 8 4 6
3 8 5 4
3 8 6 7
3 8 1 5
3 8 3 1
3 8 9 3
"""


def test_check_scores_contacts_on_the_faces_the_grasp_names(tool, tmp_path):
    # With no edge margin, contacts lie on face edges; check snapped each to
    # the nearest face (the lower id), so 8 of these 56 grasps came back on
    # other faces with other epsilons (an audit). The "face" of each contact
    # now decides, as the plan verified it.
    mesh = tmp_path / "cut_cube.off"
    mesh.write_text(CUT_CUBE_OFF)
    r = run(tool, "grasp", str(mesh), "--edge-margin", "0", "--top", "20", "--json")
    assert r.returncode == 0, r.stderr
    planned = json.loads(r.stdout)
    (tmp_path / "g.json").write_text(r.stdout)
    r = run(tool, "check", str(mesh), str(tmp_path / "g.json"), "--json")
    assert r.returncode == 0, r.stderr
    checked = json.loads(r.stdout)["results"]
    assert len(checked) == len(planned["grasps"]) > 40
    on_edges = 0
    for g, c in zip(planned["grasps"], checked):
        assert c["faces"] == g["faces"] and c["force_closure"], (g["faces"], c)
        assert abs(c["epsilon"] - g["epsilon"]) <= 1e-7 * max(1.0, abs(g["epsilon"])), (g["faces"], c["epsilon"], g["epsilon"])
        # a contact with two coordinates on the cube's sides lies on an edge
        on_edges += any(sum(min(abs(y), abs(y - 100)) < 1e-6 for y in k["point"]) >= 2 for k in g["contacts"])
    assert on_edges > 0  # the case the faces decide
    # Without faces the nearest face is taken, as before; some but not all is an error.
    g = planned["grasps"][0]
    bare = {"mu": planned["mu"], "contacts": [{"point": k["point"]} for k in g["contacts"]]}
    (tmp_path / "bare.json").write_text(json.dumps(bare))
    assert run(tool, "check", str(mesh), str(tmp_path / "bare.json")).returncode in (0, 3)
    bare["contacts"][1]["face"] = g["faces"][1]
    (tmp_path / "part.json").write_text(json.dumps(bare))
    r = run(tool, "check", str(mesh), str(tmp_path / "part.json"))
    assert r.returncode == 2 and "either every contact names its \"face\" or none does (1 of 4 do)" in r.stderr, r.stderr
    # Faces that do not hold their points (another mesh, other load options):
    # the nearest faces, with a warning naming the one that did not.
    wrong = {"mu": planned["mu"], "contacts": [dict(k) for k in g["contacts"]]}
    wrong["contacts"][0]["face"] = g["faces"][1]
    (tmp_path / "wrong.json").write_text(json.dumps(wrong))
    r = run(tool, "check", str(mesh), str(tmp_path / "wrong.json"), "--json")
    assert r.returncode == 0, r.stderr
    assert f"from face {g['faces'][1]}, the face given for it" in r.stderr and "nearest face instead" in r.stderr
    assert json.loads(r.stdout)["results"][0]["faces"][0] == g["faces"][0]
    wrong["contacts"][0]["face"] = 10**6
    (tmp_path / "wrong.json").write_text(json.dumps(wrong))
    r = run(tool, "check", str(mesh), str(tmp_path / "wrong.json"))
    assert r.returncode == 0 and "faces[0] is 1000000" in r.stderr, r.stderr


def test_check_gives_every_planned_grasp_its_epsilon(tool, tmp_path):
    # The example's concurrent grasps have contacts whose normal lines pass
    # through the centre; their cones are turned by the other contacts, so
    # epsilon depends on how the contacts are ordered: the planner scores
    # them in the order it returns them (it had scored them in its own order,
    # and check differed for 12 of 30 grasps, by up to 0.4%; a review).
    for mu in ("0.25", "0.5"):
        r = run(tool, "grasp", "--top", "10", "--mu", mu, "--json")
        assert r.returncode == 0, r.stderr
        planned = json.loads(r.stdout)["grasps"]
        (tmp_path / "g.json").write_text(r.stdout)
        r = run(tool, "check", str(tmp_path / "g.json"), "--json")
        assert r.returncode == 0, r.stderr
        for g, c in zip(planned, json.loads(r.stdout)["results"]):
            assert abs(c["epsilon"] - g["epsilon"]) <= 1e-12, (mu, g["faces"], g["type"], c["epsilon"], g["epsilon"])
