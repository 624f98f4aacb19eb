"""Meshes the Python tests write as OBJ text."""
import math

# The unit cube [0, 1]^3, triangles wound outward.
CUBE_OBJ = """v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1
f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8
"""


def prism_obj(n, radius=1.0, height=2.0):
    """A regular n-gon prism (n + 2 faces) as OBJ text, triangles wound outward."""
    ring = [(radius * math.cos(2 * math.pi * k / n), radius * math.sin(2 * math.pi * k / n)) for k in range(n)]
    lines = [f"v {x!r} {y!r} {z!r}" for z in (-height / 2, height / 2) for x, y in ring]
    for k in range(n):
        a, b = k + 1, (k + 1) % n + 1  # bottom ring; the top ring is + n
        lines += [f"f {a} {b} {b + n}", f"f {a} {b + n} {a + n}"]
    for k in range(1, n - 1):
        lines += [f"f 1 {k + 2} {k + 1}", f"f {n + 1} {n + k + 1} {n + k + 2}"]
    return "\n".join(lines) + "\n"
