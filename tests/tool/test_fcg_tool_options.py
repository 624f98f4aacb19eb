"""fcg-tool's pass-through of the library's options: --center-of-mass and
--cone-edges (grasp, check), the load options (grasp, faces, check), and
check taking them from the document grasp --json wrote. Epsilon is
recomputed here from the contacts with numpy and scipy."""
import json
import math
import os
import sys

import numpy as np
from scipy.spatial import ConvexHull

from conftest import run

# A 2 x 1 x 1 box from (1, -2, 3), triangles wound outward.
BOX = [(1, -2, 3), (3, -2, 3), (3, -1, 3), (1, -1, 3), (1, -2, 4), (3, -2, 4), (3, -1, 4), (1, -1, 4)]
BOX_TRIS = [(1, 3, 2), (1, 4, 3), (5, 6, 7), (5, 7, 8), (1, 2, 6), (1, 6, 5), (2, 3, 7), (2, 7, 6), (3, 4, 8),
            (3, 8, 7), (4, 1, 5), (4, 5, 8)]


def box_obj(path, top_rise=0.0):
    """The box; with top_rise its top is a shallow four-sided pyramid whose
    apex is top_rise above the top's centre (four triangles tilted by
    atan(top_rise / 0.5) and atan(top_rise / 1))."""
    lines = [f"v {x} {y} {z}" for x, y, z in BOX]
    tris = [t for t in BOX_TRIS if t not in ((5, 6, 7), (5, 7, 8))]
    lines.append(f"v 2 -1.5 {4 + top_rise!r}")  # vertex 9
    tris += [(5, 6, 9), (6, 7, 9), (7, 8, 9), (8, 5, 9)]
    lines += [f"f {a} {b} {c}" for a, b, c in tris]
    path.write_text("\n".join(lines) + "\n")
    return str(path)


def epsilon_by_the_documented_rule(contacts, mu, com, scale, edges):
    """Ferrari-Canny epsilon with score.h's cone rule: edge k is
    n + mu (cos(2 pi k/m) u + sin(2 pi k/m) n x u), u the unit part of
    (com - p) orthogonal to n; torques about com divided by scale."""
    w = []
    for c in contacts:
        p, n = np.array(c["point"]), np.array(c["normal"])
        u = (com - p) - n * n.dot(com - p)
        if np.linalg.norm(u) < 1e-6 * scale:
            a = np.eye(3)[np.argmin(np.abs(n))]
            u = np.cross(n, a)
        u /= np.linalg.norm(u)
        for k in range(edges):
            t = 2 * math.pi * k / edges
            e = n + mu * (math.cos(t) * u + math.sin(t) * np.cross(n, u))
            e /= np.linalg.norm(e)
            w.append(np.concatenate([e, np.cross(p - com, e) / scale]))
    hull = ConvexHull(np.array(w))
    return float(np.min(-hull.equations[:, -1]))


def grasp_json(tool, *args):
    r = run(tool, "grasp", "--json", *args)
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


def test_center_of_mass_and_cone_edges_reach_the_plan_and_check(tool, tmp_path):
    mesh = box_obj(tmp_path / "box.obj")
    com = np.array([2.5, -1.25, 3.75])  # off the centroid (2, -1.5, 3.5)
    doc = grasp_json(tool, mesh, "--mu", "0.5", "--center-of-mass", "2.5,-1.25,3.75", "--cone-edges", "12")
    assert doc["center_of_mass"] == com.tolist() and doc["cone_edges"] == 12
    farthest = max(np.linalg.norm(np.array(v) - com) for v in BOX)
    assert abs(doc["torque_scale"] - farthest) < 1e-12
    assert doc["grasps"]
    for g in doc["grasps"]:
        eps = epsilon_by_the_documented_rule(g["contacts"], 0.5, com, farthest, 12)
        assert abs(g["epsilon"] - eps) < 1e-6, (g["type"], g["epsilon"], eps)
    # check takes the centre and the edges from the document...
    path = tmp_path / "g.json"
    path.write_text(json.dumps(doc))
    r = run(tool, "check", mesh, str(path), "--json")
    assert r.returncode == 0, r.stderr
    checked = json.loads(r.stdout)
    assert checked["cone_edges"] == 12
    for g, s in zip(doc["grasps"], checked["results"], strict=True):
        assert s["faces"] == sorted(g["faces"]) or s["faces"] == g["faces"]
        assert s["center_of_mass"] == com.tolist() and abs(s["torque_scale"] - farthest) < 1e-12
        assert abs(s["epsilon"] - g["epsilon"]) < 1e-9
    # ... unless told otherwise: the centroid and 8 edges give another epsilon, recomputed here.
    r = run(tool, "check", mesh, str(path), "--json", "--center-of-mass", "2,-1.5,3.5", "--cone-edges", "8")
    assert r.returncode in (0, 3), r.stderr
    centroid = np.array([2.0, -1.5, 3.5])
    scale = max(np.linalg.norm(np.array(v) - centroid) for v in BOX)
    for g, s in zip(doc["grasps"], json.loads(r.stdout)["results"], strict=True):
        assert s["center_of_mass"] == centroid.tolist()
        eps = epsilon_by_the_documented_rule(g["contacts"], 0.5, centroid, scale, 8)
        assert abs(s["epsilon"] - eps) < 1e-6 and abs(s["epsilon"] - g["epsilon"]) > 1e-6


def test_coplanar_angle_merges_a_bent_side_and_check_loads_it_the_same_way(tool, tmp_path):
    # The top's triangles tilt by 0.11 and 0.23 degrees (opposite ones
    # differ by 0.46), their corners up to ~0.004 off each other's planes
    # (1.6e-3 of the diagonal): the top is four faces by default (1e-3 rad = 0.057
    # degrees, 1e-6), so the box has 9 faces, as with either allowance
    # alone; with both the top is one face and the box 6.
    mesh = box_obj(tmp_path / "bent.obj", top_rise=0.002)

    def face_count(*options):
        r = run(tool, "faces", "--json", mesh, *options)
        assert r.returncode == 0, r.stderr
        return len(json.loads(r.stdout)["face_table"])

    assert face_count() == 9
    assert face_count("--coplanar-distance", "3e-3") == 9
    assert face_count("--coplanar-angle", "0.5") == 9
    assert face_count("--coplanar-angle", "0.2", "--coplanar-distance", "3e-3") == 9
    assert face_count("--coplanar-angle", "0.5", "--coplanar-distance", "3e-3") == 6
    load = json.loads(run(tool, "faces", "--json", mesh, "--weld-tolerance", "0", "--one-body").stdout)["load"]
    assert load == {"coplanar_angle_rad": 1e-3, "coplanar_distance": 1e-6, "weld_tolerance": 0, "bodies": "one",
                    "allow_risky_formats": False, "fit_face_planes": False}
    doc = grasp_json(tool, mesh, "--coplanar-angle", "0.5", "--coplanar-distance", "3e-3")
    assert doc["faces"] == 6
    assert abs(doc["load"]["coplanar_angle_rad"] - math.radians(0.5)) < 1e-15
    assert doc["load"]["coplanar_distance"] == 3e-3
    path = tmp_path / "g.json"
    path.write_text(json.dumps(doc))
    # Each load option given to check overrides only itself: the document's
    # coplanar settings still hold beside --allow-risky-formats.
    for extra in ([], ["--allow-risky-formats"]):
        r = run(tool, "check", mesh, str(path), "--json", *extra)
        assert r.returncode == 0, r.stderr
        checked = json.loads(r.stdout)
        assert checked["load"]["coplanar_distance"] == 3e-3
        for g, s in zip(doc["grasps"], checked["results"], strict=True):
            assert sorted(s["faces"]) == sorted(g["faces"]) and abs(s["epsilon"] - g["epsilon"]) < 1e-9


def test_one_body_refuses_two_bodies(tool, tmp_path):
    lines = [f"v {x} {y} {z}" for x, y, z in BOX] + [f"v {x + 10} {y} {z}" for x, y, z in BOX]
    lines += [f"f {a} {b} {c}" for a, b, c in BOX_TRIS] + [f"f {a + 8} {b + 8} {c + 8}" for a, b, c in BOX_TRIS]
    (tmp_path / "two.obj").write_text("\n".join(lines) + "\n")
    mesh = str(tmp_path / "two.obj")
    kept = run(tool, "faces", mesh)
    assert kept.returncode == 0 and "warning:" in kept.stdout
    refused = run(tool, "grasp", mesh, "--one-body")
    assert refused.returncode == 2 and "bod" in refused.stderr, refused.stderr


def test_bad_option_values_name_the_option(tool, tmp_path):
    mesh = box_obj(tmp_path / "box.obj")
    cases = [
        (["grasp", mesh, "--center-of-mass", "1,2"], "--center-of-mass needs three numbers X,Y,Z"),
        (["grasp", mesh, "--center-of-mass", "1,2,x"], "--center-of-mass needs a number"),
        (["grasp", mesh, "--center-of-mass", "1,2,3,4"], "--center-of-mass needs three numbers"),
        (["grasp", mesh, "--center-of-mass", "1e300,0,0"], "times its size"),
        (["grasp", mesh, "--cone-edges", "2"], "--cone-edges must be a whole number from 3 to 64"),
        (["grasp", mesh, "--coplanar-angle", "6"], "a coplanar angle above 0.1 rad (5.7295779 degrees; --coplanar-angle"),
        (["grasp", mesh, "--coplanar-angle", "5.7296"], "needs --fit-face-planes"),
        (["grasp", mesh, "--fit-face-planes", "--coplanar-angle", "58"],
         "--coplanar-angle must be a number of degrees from 0 to"),
        (["faces", mesh, "--coplanar-distance", "-1"], "--coplanar-distance must be"),
        (["check", mesh, "x.json", "--weld-tolerance", "0.5"], "--weld-tolerance must be"),
        (["faces", mesh, "--coplanar-angle"], "--coplanar-angle needs a value"),
    ]
    for args, message in cases:
        r = run(tool, *args)
        assert r.returncode == 2 and message in r.stderr, (args, r.stderr)
    # A document whose recorded options are malformed is refused, not half-read.
    doc = grasp_json(tool, mesh)
    for key, bad in (("load", {"coplanar_angle_rad": 0.5}), ("load", {"coplanar_angle_rad": 1.5, "fit_face_planes": True}),
                     ("load", {"fit_face_planes": 1}), ("cone_edges", 2.5), ("center_of_mass", [1, 2])):
        path = tmp_path / "bad.json"
        path.write_text(json.dumps({**doc, key: bad}))
        r = run(tool, "check", mesh, str(path))
        assert r.returncode == 2 and key in r.stderr, (key, r.stderr)


def audit_meshes():
    """tools/first_grasp_audit.py, whose scan-like meshes these tests load."""
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
    import first_grasp_audit
    return first_grasp_audit


def assert_pieces_cover_triangles(doc, verts, tris, size, what, straightened=0.0):
    """Each face's convex pieces cover exactly its triangles projected onto
    its plane, each piece is convex, and the faces partition the triangles.
    straightened: how far (of the size) outlines may be straightened beyond
    the default 1e-6 (--fit-face-planes: the coplanar distance)."""
    cross = np.cross(verts[tris[:, 1]] - verts[tris[:, 0]], verts[tris[:, 2]] - verts[tris[:, 0]])
    covered = []
    for f in doc["face_table"]:
        inward = np.array(f["normal"])
        covered += f["triangles"]
        # Triangles wound outward: their area vectors point against the inward normal.
        projected = -cross[f["triangles"]].dot(inward).sum() / 2
        pieces = 0.0
        for piece in f["convex_pieces"]:
            p = np.array(piece)
            # Each corner's distance from the line of its neighbours. The
            # outline tolerance t is 1e-6 of the size: merges keep corners
            # that turn right by up to t, and straightening each piece
            # afterwards (dropping flat corners) can turn its neighbours
            # by about as much again; 3.4 t was seen on 600 scan loads.
            e1, e2 = np.roll(p, -1, 0) - p, np.roll(p, -2, 0) - np.roll(p, -1, 0)
            turns = np.cross(e1, e2).dot(-inward) / np.linalg.norm(e1 + e2, axis=1)
            assert turns.min() > -4e-6 * size, (what, f["id"], "a piece turns right")
            pieces += -np.cross(p, np.roll(p, -1, 0)).sum(0).dot(inward) / 2
        # Outlines are straightened within 1e-6 of the size (the default
        # coplanar distance, whatever the one asked): so much per unit of
        # outline, doubled for the pieces' own straightening along the
        # diagonals between them (the most seen was a sixth of this).
        perimeter = sum(np.linalg.norm(np.roll(np.array(l), -1, 0) - np.array(l), axis=1).sum()
                        for l in [f["polygon"]] + f["holes"])
        assert abs(pieces - projected) <= (2e-6 + straightened) * size * perimeter, (what, f["id"], pieces, projected)
    assert sorted(covered) == list(range(len(tris))), what


def test_scan_tolerances_give_faces_whose_pieces_cover_their_triangles(tool, tmp_path):
    """A scan loaded with the wide coplanar tolerances --coplanar-angle's help
    suggests for it: each face's convex pieces cover exactly its triangles
    projected onto its plane, and each piece is convex. These settings used to
    crash fcg-tool (a division by zero in the convex split), fail with "a face
    has no outer boundary" (internal error), or cut faces' outlines across by
    the coplanar distance (a noisy cone's faces lost 31% of their area)."""
    audit = audit_meshes()
    for kind, triangles, noise, angle, distance in (("box", 1000, 0.001, "2", "0.002"),
                                                    ("cylinder", 5000, 0.001, "5", "0.003"),
                                                    ("cone", 5000, 0.001, "5.7", "0.01")):
        verts, tris, size = audit.mesh(kind, triangles, noise, 7)
        path = str(tmp_path / f"{kind}.off")
        audit.write_off(path, verts, tris)
        what = f"{kind} {triangles} at {angle} deg, {distance}"
        r = run(tool, "faces", path, "--json", "--coplanar-angle", angle, "--coplanar-distance", distance)
        assert r.returncode == 0, (what, r.returncode, r.stderr)
        doc = json.loads(r.stdout)
        assert doc["faces"] < len(tris) / 2, what  # the tolerances did merge
        assert_pieces_cover_triangles(doc, verts, tris, size, what)


def test_fit_face_planes_merge_a_noisy_scans_flat_sides(tool, tmp_path):
    """--fit-face-planes: a scan whose vertices were moved by up to 0.1% of
    its size along their normals, so that its small triangles tilt by up to
    ~19 degrees, gets its flat sides back as faces, each triangle's corners
    within the distance of its face's plane, and its outline straightened
    within the distance (a box's sides are rectangles, one convex piece
    each); the grasp document records the option, and check loads the mesh
    the same way."""
    audit = audit_meshes()
    fit = ["--coplanar-distance", "2.5e-3", "--coplanar-angle", "30", "--fit-face-planes"]
    for kind, triangles, flat_sides in (("box", 5000, 6), ("cylinder", 5000, 2), ("disc", 20000, 2)):
        verts, tris, size = audit.mesh(kind, triangles, 0.001, 7)
        path = str(tmp_path / f"{kind}.off")
        audit.write_off(path, verts, tris)
        what = f"{kind} {triangles}"
        r = run(tool, "faces", path, "--json", *fit)
        assert r.returncode == 0, (what, r.stderr)
        doc = json.loads(r.stdout)
        assert doc["load"]["fit_face_planes"] is True
        assert_pieces_cover_triangles(doc, verts, tris, size, what, straightened=2.5e-3 * 1.01)
        lo, hi = verts.min(0), verts.max(0)
        diagonal = np.linalg.norm(hi - lo)  # what the distance is relative to
        surface = sum(f["area"] for f in doc["face_table"])
        sides = 0
        for f in doc["face_table"]:
            n = np.array(f["normal"])
            corners = verts[tris[f["triangles"]].ravel()]
            off = corners.dot(n) - np.dot(f["polygon"][0], n)
            # (the file's coordinates are read as floats: 1e-6 for their rounding)
            assert np.abs(off).max() <= (2.5e-3 + 1e-6) * diagonal, (what, f["id"], np.abs(off).max())
            if f["area"] > 0.08 * surface:
                # A flat side: its normal along an axis, its corners on the bounding box's side.
                axis = int(np.argmax(np.abs(n)))
                assert abs(n[axis]) > 1 - 1e-4, (what, f["id"], n)
                at = corners[:, axis].mean()
                assert min(abs(at - lo[axis]), abs(at - hi[axis])) < 2e-3 * size, (what, f["id"])
                if kind == "box":
                    assert len(f["polygon"]) == 4 and len(f["convex_pieces"]) == 1, (what, f["id"])
                sides += 1
        assert sides == flat_sides, (what, sides)
        # Without the option the same settings are refused, not clamped.
        r = run(tool, "faces", path, *fit[:-1])
        assert r.returncode == 2 and "needs --fit-face-planes" in r.stderr, (what, r.stderr)
    # The disc: by default its caps stay some 9,000 faces each, and no grasp
    # came within 65,536 face sets; with its caps merged, within 64.
    doc = grasp_json(tool, path, "--max-face-sets", "64", "--edge-margin", repr(0.001 * size), *fit)
    assert doc["grasps"] and doc["load"]["fit_face_planes"] is True
    gpath = tmp_path / "g.json"
    gpath.write_text(json.dumps(doc))
    r = run(tool, "check", path, str(gpath), "--json")
    assert r.returncode == 0, r.stderr
    checked = json.loads(r.stdout)
    assert checked["load"]["fit_face_planes"] is True
    for g, s in zip(doc["grasps"], checked["results"], strict=True):
        assert sorted(s["faces"]) == sorted(g["faces"]) and abs(s["epsilon"] - g["epsilon"]) < 1e-9
    # A document whose angle needs the flag it lacks: refused as it stands,
    # taken once check's own command line gives the flag.
    doc["load"]["fit_face_planes"] = False
    gpath.write_text(json.dumps(doc))
    r = run(tool, "check", path, str(gpath))
    assert r.returncode == 2 and "needs --fit-face-planes" in r.stderr, r.stderr
    r = run(tool, "check", path, str(gpath), "--json", "--fit-face-planes")
    assert r.returncode == 0, r.stderr
    rechecked = json.loads(r.stdout)
    assert rechecked["load"]["fit_face_planes"] is True
    assert [s["epsilon"] for s in rechecked["results"]] == [s["epsilon"] for s in checked["results"]]
