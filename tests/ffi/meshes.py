"""The meshes the FFI tests plan on, written as OBJ files: small, so planning
takes milliseconds (a box and a regular octahedron)."""


def box_obj(sx, sy, sz):
    v = [(0, 0, 0), (sx, 0, 0), (sx, sy, 0), (0, sy, 0), (0, 0, sz), (sx, 0, sz), (sx, sy, sz), (0, sy, sz)]
    f = [(1, 3, 2), (1, 4, 3), (5, 6, 7), (5, 7, 8), (1, 2, 6), (1, 6, 5),
         (2, 3, 7), (2, 7, 6), (3, 4, 8), (3, 8, 7), (4, 1, 5), (4, 5, 8)]
    return _obj(v, f)


def octahedron_obj(r):
    v = [(r, 0, 0), (-r, 0, 0), (0, r, 0), (0, -r, 0), (0, 0, r), (0, 0, -r)]
    f = [(1, 3, 5), (3, 2, 5), (2, 4, 5), (4, 1, 5), (3, 1, 6), (2, 3, 6), (4, 2, 6), (1, 4, 6)]
    return _obj(v, f)


def _obj(v, f):
    return "".join(f"v {x!r} {y!r} {z!r}\n" for x, y, z in v) + "".join(f"f {a} {b} {c}\n" for a, b, c in f)


MESHES = {"box": (box_obj(3.0, 2.0, 1.0), "0.3"), "octahedron": (octahedron_obj(1.5), "0.5")}
