"""fcg-tool as a user runs it: help, version, exit codes, human and JSON output,
checked against geometry computed here independently (scipy's qhull)."""
import base64
import json
import math
import os
import struct
import subprocess

import numpy as np
from scipy.spatial import ConvexHull

from conftest import run
from fcg_meshes import CUBE_OBJ

RHOMBI_VOLUME = (12 + 10 * math.sqrt(2)) / 3


def test_help_and_version(tool):
    r = run(tool, "--help")
    assert r.returncode == 0 and "faces" in r.stdout
    assert run(tool).returncode == 2  # no command is bad usage
    r = run(tool, "--version")
    assert r.returncode == 0 and r.stdout.startswith("fcg-tool 0.1.0")
    r = run(tool, "frobnicate")
    assert r.returncode == 2 and "unknown command" in r.stderr
    r = run(tool, "faces", "--bogus")
    assert r.returncode == 2 and "unknown option" in r.stderr
    assert run(tool, "faces", "--help").returncode == 0


def test_builtin_example_human(tool):
    r = run(tool, "faces")
    assert r.returncode == 0, r.stderr
    assert "faces:          26 (26 convex pieces)" in r.stdout
    assert "triangles:      44 in, 44 used" in r.stdout


def face_volume(doc):
    # Divergence theorem over the face polygons: V = 1/3 sum A_f (p_f . n_out).
    v = 0.0
    for f in doc["face_table"]:
        n_out = -np.array(f["normal"])
        p = np.array(f["polygon"][0])
        v += f["area"] * p.dot(n_out) / 3
    return v


def polygon_area(points, normal):
    pts = np.array(points)
    s = np.zeros(3)
    for i in range(len(pts)):
        s += np.cross(pts[i], pts[(i + 1) % len(pts)])
    return -0.5 * s.dot(normal)  # counter-clockwise seen from outside


def test_builtin_example_json(tool):
    r = run(tool, "faces", "--json")
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout)
    for key in ("mesh", "triangles", "faces", "volume", "center_of_mass", "bounds", "warnings", "face_table"):
        assert key in doc
    assert doc["faces"] == 26 and doc["triangles"] == 44 and len(doc["face_table"]) == 26
    assert doc["warnings"] == []
    assert abs(doc["volume"] - RHOMBI_VOLUME) < 1e-12
    assert max(abs(c) for c in doc["center_of_mass"]) < 1e-12
    pts = np.array([p for f in doc["face_table"] for p in f["polygon"]])
    hull = ConvexHull(pts)
    assert abs(hull.volume - doc["volume"]) < 1e-9
    assert abs(face_volume(doc) - doc["volume"]) < 1e-9
    assert np.allclose(doc["bounds"][0], pts.min(axis=0)) and np.allclose(doc["bounds"][1], pts.max(axis=0))
    for f in doc["face_table"]:
        n = np.array(f["normal"])
        assert abs(np.linalg.norm(n) - 1) < 1e-12
        assert abs(polygon_area(f["polygon"], n) - f["area"]) < 1e-12
        # inward: the centre (0,0,0) is on the normal's side of the face plane
        assert n.dot(-np.array(f["polygon"][0])) > 0
        assert f["id"] == doc["face_table"].index(f)


def test_json_is_deterministic(tool):
    assert run(tool, "faces", "--json").stdout == run(tool, "faces", "--json").stdout


def cube_gltf(path, translation=None, scale=None, depth=0):
    """A glTF 2 unit cube, buffer as a data URI, under one node with the given
    transform, or under a chain of `depth` nested nodes."""
    v = [(x, y, z) for z in (0, 1) for y in (0, 1) for x in (0, 1)]
    quads = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    idx = [i for a, b, c, d in quads for i in (a, b, c, a, c, d)]
    blob = b"".join(struct.pack("<3f", *p) for p in v) + b"".join(struct.pack("<H", i) for i in idx)
    leaf = {"mesh": 0}
    if translation is not None:
        leaf.update(translation=translation, scale=scale)
    nodes = [{"children": [i + 1]} for i in range(depth)] + [leaf]
    doc = {
        "asset": {"version": "2.0"},
        "scene": 0, "scenes": [{"nodes": [0]}],
        "nodes": nodes,
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "buffers": [{"byteLength": len(blob),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(blob).decode()}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 96},
                        {"buffer": 0, "byteOffset": 96, "byteLength": 72}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 8, "type": "VEC3",
                       "min": [0, 0, 0], "max": [1, 1, 1]},
                      {"bufferView": 1, "componentType": 5123, "count": 36, "type": "SCALAR"}],
    }
    path.write_text(json.dumps(doc))


def test_gltf_node_transform_is_applied(tool, tmp_path):
    p = tmp_path / "cube.gltf"
    cube_gltf(p, [10, -5, 2], [2, 3, 0.5])
    r = run(tool, "faces", "--json", str(p))
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout)
    assert doc["faces"] == 6
    assert abs(doc["volume"] - 3.0) < 1e-6
    assert np.allclose(doc["center_of_mass"], [11, -3.5, 2.25], atol=1e-6)
    assert np.allclose(doc["bounds"], [[10, -5, 2], [12, -2, 2.5]], atol=1e-6)


def cube_dae(path, unit_meter=None):
    v = [(x, y, z) for z in (0, 1) for y in (0, 1) for x in (0, 1)]
    quads = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    idx = " ".join(str(i) for a, b, c, d in quads for i in (a, b, c, a, c, d))
    pos = " ".join(f"{c}" for p in v for c in p)
    unit = f'<unit meter="{unit_meter}" name="u"/>' if unit_meter else ""
    path.write_text(f"""<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset>{unit}<up_axis>Z_UP</up_axis></asset>
  <library_geometries><geometry id="g"><mesh>
    <source id="p"><float_array id="pa" count="24">{pos}</float_array>
      <technique_common><accessor source="#pa" count="8" stride="3">
        <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
      </accessor></technique_common></source>
    <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
    <triangles count="12"><input semantic="VERTEX" source="#v" offset="0"/><p>{idx}</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="s"><node id="n">
    <translate>5 0 0</translate><instance_geometry url="#g"/></node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>""")


def test_collada_keeps_file_axes(tool, tmp_path):
    p = tmp_path / "cube.dae"
    cube_dae(p)
    r = run(tool, "faces", "--json", str(p))
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout)
    assert doc["faces"] == 6 and abs(doc["volume"] - 1) < 1e-6
    # Z_UP is not rotated to Y_UP: the file's own axes, node translation applied.
    assert np.allclose(doc["center_of_mass"], [5.5, 0.5, 0.5], atol=1e-6)


def test_bad_input_exit_code_2(tool, tmp_path):
    r = run(tool, "faces", str(tmp_path / "missing.stl"))
    assert r.returncode == 2 and "No such file" in r.stderr and r.stdout == ""
    r = run(tool, "faces", str(tmp_path))
    assert r.returncode == 2 and "directory" in r.stderr
    (tmp_path / "empty.obj").write_text("")
    r = run(tool, "faces", str(tmp_path / "empty.obj"))
    assert r.returncode == 2 and "empty" in r.stderr
    (tmp_path / "open.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\n")
    r = run(tool, "faces", "--json", str(tmp_path / "open.obj"))
    assert r.returncode == 2 and "3 boundary edges" in r.stderr and r.stdout == ""
    r = run(tool, "faces", "a.stl", "b.stl")
    assert r.returncode == 2 and "one mesh" in r.stderr


def test_warnings_reach_the_json(tool, tmp_path):
    # An inside-out tetrahedron: loaded, flipped, and said so.
    (tmp_path / "inv.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 4 2\nf 1 3 4\nf 2 4 3\n")
    r = run(tool, "faces", "--json", str(tmp_path / "inv.obj"))
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout)
    assert any("inside out" in w for w in doc["warnings"])
    assert abs(doc["volume"] - 1 / 6) < 1e-7
    r = run(tool, "faces", str(tmp_path / "inv.obj"))
    assert "warning:" in r.stdout and "inside out" in r.stdout


def test_grasp_reports_the_load_warnings_too(tool, tmp_path):
    # Two bodies (an assembly STL, say): grasps on the larger one, and both
    # outputs of grasp say so, as faces does; a clean mesh has none.
    big = CUBE_OBJ
    small = "".join(f"v {3 + x * 0.5} {y * 0.5} {z * 0.5}\n" for x, y, z in
                    ((0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)))
    faces = [line for line in CUBE_OBJ.splitlines() if line.startswith("f ")]
    shifted = "".join("f " + " ".join(str(int(i) + 8) for i in f.split()[1:]) + "\n" for f in faces)
    (tmp_path / "two.obj").write_text(big + small + shifted)
    r = run(tool, "grasp", "--json", str(tmp_path / "two.obj"))
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout)
    assert len(doc["warnings"]) == 1 and "2 disconnected bodies" in doc["warnings"][0], doc["warnings"]
    assert doc["faces"] == 6
    r = run(tool, "grasp", str(tmp_path / "two.obj"))
    assert r.returncode == 0 and "\nwarning:     the mesh holds 2 disconnected bodies" in r.stdout, r.stdout
    (tmp_path / "cube.obj").write_text(CUBE_OBJ)
    r = run(tool, "grasp", "--json", str(tmp_path / "cube.obj"))
    assert json.loads(r.stdout)["warnings"] == []
    assert "warning" not in run(tool, "grasp", str(tmp_path / "cube.obj")).stdout


def test_collada_unit_is_reported_not_applied(tool, tmp_path):
    p = tmp_path / "cm.dae"
    cube_dae(p, unit_meter=0.01)
    r = run(tool, "faces", "--json", str(p))
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout)
    assert abs(doc["volume"] - 1) < 1e-6  # the file's numbers, not metres
    assert any("unit of 0.01 m" in w for w in doc["warnings"]), doc["warnings"]


def test_deeply_nested_nodes_do_not_crash(tool, tmp_path):
    # 20,000 levels overflow an ordinary stack inside assimp; libfcg imports
    # on a large stack, so this loads.
    p = tmp_path / "deep.gltf"
    cube_gltf(p, depth=20000)
    r = run(tool, "faces", "--json", str(p))
    assert r.returncode == 0, r.stderr[-500:]
    assert json.loads(r.stdout)["faces"] == 6


def test_header_count_bombs_are_refused_before_allocating(tool, tmp_path):
    (tmp_path / "bomb.off").write_text("OFF\n200000000 1 0\n0 0 0\n")
    r = run(tool, "faces", str(tmp_path / "bomb.off"))
    assert r.returncode == 2 and "header claims 200000000 vertices" in r.stderr
    (tmp_path / "bomb.ply").write_text("ply\nformat ascii 1.0\nelement vertex 200000000\nproperty float x\n"
                                       "property float y\nproperty float z\nend_header\n0 0 0\n")
    r = run(tool, "faces", str(tmp_path / "bomb.ply"))
    assert r.returncode == 2 and "ends after 1 of the 200000000 vertex elements its header declares" in r.stderr


def test_risky_formats_are_refused_by_default(tool, tmp_path):
    # A self-referencing LightWave scene overflows assimp 5.2.5's stack.
    (tmp_path / "self.lws").write_text("LWSC\n3\n\nLoadObjectLayer 1 self.lws\n")
    r = run(tool, "faces", str(tmp_path / "self.lws"))
    assert r.returncode == 2 and "known memory-safety bugs" in r.stderr
    # It names the option that allows them here (an audit found it naming
    # only the C flag, as if it were an environment variable).
    assert "fcg-tool --allow-risky-formats" in r.stderr, r.stderr


def test_request_bounds_timeout_and_retry(tool):
    # Refused before LCM is set up; memq:// (in-process) in case they are not.
    for flag, value, text in (("--timeout", "1e10", "--timeout must be more than 0 and at most 86400 seconds"),
                              ("--timeout", "86400.5", "at most 86400 seconds, got '86400.5'"),
                              ("--timeout", "0", "--timeout must be more than 0"),
                              ("--retry", "1e300", "--retry must be from 0.01 to 86400 seconds, got '1e300'"),
                              ("--retry", "0.001", "--retry must be from 0.01 to 86400 seconds"),
                              ("--retry", "-1", "--retry must be from 0.01")):
        r = run(tool, "request", "--lcm-url", "memq://", "--timeout", "1", flag, value, timeout=30)
        assert r.returncode == 2 and text in r.stderr, (flag, value, r.returncode, r.stderr)
    # The bounds themselves are accepted: no daemon on memq://, so no answer.
    r = run(tool, "request", "--lcm-url", "memq://", "--timeout", "0.2", "--retry", "0.01", timeout=30)
    assert r.returncode == 4 and "no answer" in r.stderr, r.stderr
    r = run(tool, "request", "--help")
    assert "0 < S <= 86400" in r.stdout and "0.01..86400" in r.stdout


def test_request_checks_its_arguments_as_fcgd_does(tool):
    # fcgd refuses a channel suffix that makes its longest channel,
    # FCG_GRASP_RESPONSE + suffix, longer than LCM's 63 characters; the client used to wait out --timeout for it.
    # memq:// (in-process): nothing is sent even when a check is missing.
    r = run(tool, "request", "--lcm-url", "memq://", "--timeout", "5", "--channel-suffix", "x" * 46, timeout=30)
    assert r.returncode == 2, (r.returncode, r.stderr)
    assert "--channel-suffix '" + "x" * 46 + "' makes channel names longer than LCM's limit of 63" in r.stderr
    r = run(tool, "request", "--lcm-url", "memq://", "--timeout", "0.2", "--channel-suffix", "x" * 45, timeout=30)
    assert r.returncode == 4 and "no answer from fcgd on FCG_GRASP_REQUEST" + "x" * 45 in r.stderr, r.stderr
    assert "either none is running on this --lcm-url and --channel-suffix, or its search takes longer" in r.stderr
    assert "at most 45 characters" in run(tool, "request", "--help").stdout
    r = run(tool, "request", "--lcm-url", "memq://", "--timeout", "5", "--edge-margin", "-5", timeout=30)
    assert r.returncode == 2 and "--edge-margin must be a length >= 0" in r.stderr, (r.returncode, r.stderr)


def test_failed_writes_to_stdout_are_exit_2(tool, tmp_path):
    # /dev/full takes no byte (ENOSPC): what was printed was lost, so exit 2,
    # also where the command alone would say 0 or 3 (no grasp).
    assert os.path.exists("/dev/full"), "this test needs /dev/full (Linux)"
    mesh = str(tmp_path / "cube.obj")
    (tmp_path / "cube.obj").write_text(CUBE_OBJ)
    contacts = tmp_path / "c.json"
    contacts.write_text(json.dumps({"mu": 0.25, "contacts": [[0.5, 0, 0.5], [0.5, 1, 0.5], [0, 0.5, 0.5], [1, 0.5, 0.5]]}))
    for args in (["faces", mesh, "--json"], ["faces", mesh], ["faces"], ["grasp", mesh, "--json"], ["grasp", mesh],
                 ["grasp", mesh, "--mu", "0"], ["grasp", mesh, "--mu", "0", "--json"], ["check", mesh, str(contacts)],
                 ["check", mesh, str(contacts), "--json"], ["--help"], ["--version"], ["grasp", "--help"]):
        with open("/dev/full", "w") as full:
            r = subprocess.run([tool, *args], stdout=full, stderr=subprocess.PIPE, text=True, timeout=120)
        assert r.returncode == 2, (args, r.returncode, r.stderr)
        assert r.stderr.endswith("fcg-tool: cannot write standard output: No space left on device\n"), (args, r.stderr)
    # A closed stdout likewise.
    r = subprocess.run([tool, "faces", mesh], stderr=subprocess.PIPE, text=True, timeout=120,
                       preexec_fn=lambda: os.close(1))
    assert r.returncode == 2 and "cannot write standard output: Bad file descriptor" in r.stderr, r.stderr
    # Nothing printed, nothing to fail: bad input stays exit 2 with its own message only.
    r = subprocess.run([tool, "faces", str(tmp_path / "missing.stl")], stderr=subprocess.PIPE, text=True,
                       timeout=120, preexec_fn=lambda: os.close(1))
    assert r.returncode == 2 and "standard output" not in r.stderr, r.stderr


def test_control_characters_in_names_do_not_reach_the_terminal(tool, tmp_path):
    # An escape sequence or a newline in a file name would recolour the
    # terminal or split the report's lines: human output shows them escaped.
    name = tmp_path / "a\x1b[31mred\nx\x7f.obj"
    name.write_text(CUBE_OBJ)
    r = run(tool, "faces", str(name))
    assert r.returncode == 0, r.stderr
    (line,) = [l for l in r.stdout.splitlines() if l.startswith("mesh:")]
    assert "a\\x1B[31mred\\x0Ax\\x7F.obj" in line, line
    assert "\x1b" not in r.stdout and "\x7f" not in r.stdout
    r = run(tool, "grasp", str(name), "--mu", "0")
    assert r.returncode == 3 and "\x1b" not in r.stdout and "\\x1B[31m" in r.stdout, r.stdout
    # JSON keeps the name exactly (escaped as JSON).
    r = run(tool, "faces", str(name), "--json")
    assert json.loads(r.stdout)["mesh"] == str(name)
    # The load error names the file escaped too.
    missing = tmp_path / "gone\x1b]0;title\x07.stl"
    r = run(tool, "faces", str(missing))
    assert r.returncode == 2 and "\x1b" not in r.stderr and "\x07" not in r.stderr, r.stderr
    assert "gone\\x1B]0;title\\x07.stl" in r.stderr, r.stderr
