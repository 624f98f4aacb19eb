#!/usr/bin/env python3
"""Time to the first verified grasp on scan-like meshes, the kind users bring.

Generates meshes of ten kinds (box, plate, bar, cylinder, disc, cone, sphere,
long and flat ellipsoids, torus) at about 1,000, 5,000 and 20,000 triangles,
each vertex moved along its normal by up to 0.1% or 1% of the size (uniform,
fixed seed), so that their small faces do not merge. Solids of revolution
have fan caps and the ellipsoids fan poles, as CAD tessellations have: their
central triangles are too thin for the margin.

For each mesh, `fcg-tool grasp --json` runs with face-set caps 1, 2, 4, ...
until a grasp comes (or the last cap passes), with an edge margin of 0.001 of
the mesh's bounding-box diagonal, and the plan time of that run is printed
(fcg-tool's own `time_s.total`, loading not counted). This prints figures; it
is not a test (tests/bench runs it once on two small meshes). --load passes
load options to every run, for the faces a scan gets with its flat sides
merged.

    tools/first_grasp_audit.py --fcg-tool build/tools/fcg-tool/fcg-tool
    tools/first_grasp_audit.py --kinds cone,disc --triangles 20000 --max-cap 65536
    tools/first_grasp_audit.py --load="--fit-face-planes --coplanar-angle 30 --coplanar-distance 2.5e-3"
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

import numpy as np

KINDS = ["box", "plate", "bar", "cylinder", "disc", "cone", "sphere", "ellipsoid_long", "ellipsoid_flat", "torus"]


def revolution(profile, around):
    """Surface of revolution of (r, z) points from axis to axis (r = 0 at both ends)."""
    verts, index = [], {}
    for i, (r, z) in enumerate(profile):
        if r == 0:
            index[(i, 0)] = len(verts)
            verts.append((0.0, 0.0, z))
        else:
            for j in range(around):
                a = 2 * np.pi * j / around
                index[(i, j)] = len(verts)
                verts.append((r * np.cos(a), r * np.sin(a), z))

    def at(i, j):
        return index[(i, 0)] if profile[i][0] == 0 else index[(i, j % around)]

    tris = []
    for i in range(len(profile) - 1):
        for j in range(around):
            a, b, c, d = at(i, j), at(i, j + 1), at(i + 1, j), at(i + 1, j + 1)
            if a != b:
                tris.append((a, b, d) if c == d else (a, b, c))
            if c != d:
                tris.append((b, d, c) if a != b else (a, d, c))
    return np.array(verts, float), np.array(tris)


def solid_of_revolution(r_top, r_bottom, height, n):
    around = int(np.sqrt(n / 2 * 1.5))
    per = n / 2 / around
    rings = max(2, int(per * 0.25))
    rows = max(2, int(per - 2 * rings))
    prof = [(0.0, 0.0)] + [(r_bottom * k / rings, 0.0) for k in range(1, rings + 1)]
    prof += [(r_bottom + (r_top - r_bottom) * k / rows, height * k / rows) for k in range(1, rows)]
    if r_top > 0:
        prof += [(r_top * (1 - k / rings), height) for k in range(0, rings)]
    return revolution(prof + [(0.0, height)], around)


def lat_long(axes, n):
    around = int(np.sqrt(n))
    rows = int(n / 2 / around) + 1
    prof = [(np.sin(np.pi * k / rows), np.cos(np.pi * k / rows)) for k in range(rows + 1)]
    prof = [(0.0 if k in (0, rows) else r, z) for k, (r, z) in enumerate(prof)]
    verts, tris = revolution(prof, around)
    return verts * np.array(axes), tris


def box_grid(dims, n):
    dims = np.array(dims, float)
    h = np.sqrt(2 * (dims[0] * dims[1] + dims[1] * dims[2] + dims[0] * dims[2]) / (n / 2))
    verts, index, tris = [], {}, []

    def vid(p):
        key = tuple(np.round(p / h * 4).astype(int))
        if key not in index:
            index[key] = len(verts)
            verts.append(p)
        return index[key]

    for ax in range(3):
        u, v = [a for a in range(3) if a != ax]
        nu, nv = max(1, int(round(dims[u] / h))), max(1, int(round(dims[v] / h)))
        for side in (0, 1):
            for i in range(nu):
                for j in range(nv):
                    def corner(a, b):
                        p = np.zeros(3)
                        p[ax], p[u], p[v] = side * dims[ax], dims[u] * a / nu, dims[v] * b / nv
                        return p
                    a, b = vid(corner(i, j)), vid(corner(i + 1, j))
                    c, d = vid(corner(i, j + 1)), vid(corner(i + 1, j + 1))
                    tris += [(a, b, d), (a, d, c)]
    return np.array(verts) - dims / 2, np.array(tris)


def torus(n, big=1.0, small=0.35):
    nv = int(np.sqrt(n / 2 / 2.9))
    nu = int(n / 2 / nv)
    verts = [((big + small * np.cos(2 * np.pi * j / nv)) * np.cos(2 * np.pi * i / nu),
              (big + small * np.cos(2 * np.pi * j / nv)) * np.sin(2 * np.pi * i / nu),
              small * np.sin(2 * np.pi * j / nv)) for i in range(nu) for j in range(nv)]
    at = lambda i, j: (i % nu) * nv + (j % nv)
    tris = []
    for i in range(nu):
        for j in range(nv):
            a, b, c, d = at(i, j), at(i + 1, j), at(i, j + 1), at(i + 1, j + 1)
            tris += [(a, b, d), (a, d, c)]
    return np.array(verts, float), np.array(tris)


def outward(verts, tris, kind):
    """Each triangle counter-clockwise seen from outside (the solids are star-shaped
    about their centroid, the torus about its core circle)."""
    centre = verts.mean(0)
    out = []
    for t in tris:
        a, b, c = verts[t]
        mid = (a + b + c) / 3
        ref = mid - centre
        if kind == "torus":
            core = mid.copy()
            core[2] = 0
            ref = mid - core / np.linalg.norm(core)
        out.append(t if np.dot(np.cross(b - a, c - a), ref) > 0 else t[[0, 2, 1]])
    return np.array(out)


def mesh(kind, n, noise, seed):
    if kind == "box": verts, tris = box_grid((1, 0.8, 0.6), n)
    elif kind == "plate": verts, tris = box_grid((1, 0.8, 0.1), n)
    elif kind == "bar": verts, tris = box_grid((1, 0.15, 0.12), n)
    elif kind == "cylinder": verts, tris = solid_of_revolution(0.5, 0.5, 1.2, n)
    elif kind == "disc": verts, tris = solid_of_revolution(0.6, 0.6, 0.15, n)
    elif kind == "cone": verts, tris = solid_of_revolution(0.0, 1.0, 1.5, n)
    elif kind == "sphere": verts, tris = lat_long((1, 1, 1), n)
    elif kind == "ellipsoid_long": verts, tris = lat_long((0.4, 0.4, 1.2), n)
    elif kind == "ellipsoid_flat": verts, tris = lat_long((1, 0.7, 0.25), n)
    elif kind == "torus": verts, tris = torus(n)
    else: raise ValueError(kind)
    tris = outward(verts, tris, kind)
    size = float(np.linalg.norm(verts.max(0) - verts.min(0)))
    normals = np.zeros_like(verts)
    face_normals = np.cross(verts[tris[:, 1]] - verts[tris[:, 0]], verts[tris[:, 2]] - verts[tris[:, 0]])
    for k in range(3):
        np.add.at(normals, tris[:, k], face_normals)
    normals /= np.linalg.norm(normals, axis=1)[:, None]
    rng = np.random.default_rng(seed)
    verts = verts + normals * rng.uniform(-noise * size, noise * size, size=(len(verts), 1))
    return verts, tris, size


def write_off(path, verts, tris):
    with open(path, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(verts), len(tris)))
        for v in verts:
            f.write("%.17g %.17g %.17g\n" % tuple(v))
        for t in tris:
            f.write("3 %d %d %d\n" % tuple(t))


def first_grasp(tool, path, margin, max_cap, threads, load=()):
    """(faces, excluded, cap or None, plan seconds of the last run)."""
    cap = 1
    while True:
        r = subprocess.run([tool, "grasp", path, "--edge-margin", repr(margin), "--max-face-sets", str(cap),
                            "--threads", str(threads), "--json", *load], capture_output=True, text=True, timeout=600)
        if r.returncode not in (0, 3):
            raise RuntimeError("%s: fcg-tool exit %d: %s" % (path, r.returncode, r.stderr.strip()))
        doc = json.loads(r.stdout)
        s = doc["search"]
        if doc["grasps"]:
            return doc["faces"], s["faces_excluded"], cap, s["time_s"]["total"]
        if cap >= max_cap or s["complete"]:
            return doc["faces"], s["faces_excluded"], None, s["time_s"]["total"]
        cap *= 2


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--fcg-tool", default=os.environ.get("FCG_TOOL", "build/tools/fcg-tool/fcg-tool"))
    ap.add_argument("--kinds", default=",".join(KINDS))
    ap.add_argument("--triangles", default="1000,5000,20000")
    ap.add_argument("--noise", default="0.001,0.01", help="vertex moves, fractions of the size")
    ap.add_argument("--max-cap", type=int, default=65536)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--seed", type=int, default=7)
    ap.add_argument("--load", default="", help="load options for fcg-tool, in one string")
    a = ap.parse_args(argv)
    kinds = a.kinds.split(",")
    for k in kinds:
        if k not in KINDS:
            ap.error("unknown kind %r (kinds: %s)" % (k, ", ".join(KINDS)))
    if not os.access(a.fcg_tool, os.X_OK):
        ap.error("no fcg-tool at %s (--fcg-tool or FCG_TOOL)" % a.fcg_tool)
    print("%-16s %9s %6s %6s %10s %10s" % ("kind", "triangles", "noise", "faces", "first@sets", "plan ms"))
    under, total = 0, 0
    with tempfile.TemporaryDirectory() as tmp:
        for kind in kinds:
            for n in [int(x) for x in a.triangles.split(",")]:
                for noise in [float(x) for x in a.noise.split(",")]:
                    verts, tris, size = mesh(kind, n, noise, a.seed)
                    path = os.path.join(tmp, "%s_%d_%g.off" % (kind, n, noise))
                    write_off(path, verts, tris)
                    faces, excl, cap, t = first_grasp(a.fcg_tool, path, 0.001 * size, a.max_cap, a.threads,
                                                      a.load.split())
                    total += 1
                    under += cap is not None and t < 0.010
                    print("%-16s %9d %6g %6d %10s %10.2f%s" % (kind, len(tris), noise, faces,
                          cap if cap is not None else "none", 1e3 * t, "" if not excl else "  (%d excluded)" % excl))
                    sys.stdout.flush()
    print("first grasp under 10 ms: %d of %d" % (under, total))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
