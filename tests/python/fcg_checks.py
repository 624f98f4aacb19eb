"""Independent checks of grasps for the Python tests (numpy and scipy only,
nothing from libfcg): force closure from the hull of the contact wrenches."""
import math

import numpy as np
from scipy.spatial import ConvexHull


def wrench_hull_margin(contacts, mu, com, scale, edges=16):
    """Smallest facet distance of the origin inside the hull of the contact
    wrenches (positive: force closure), with this test's own cone basis.
    contacts: dicts with "point" and "normal" (unit, inward)."""
    w = []
    for c in contacts:
        p, n = np.array(c["point"]), np.array(c["normal"])
        a = np.eye(3)[np.argmin(np.abs(n))]
        u = np.cross(n, a)
        u /= np.linalg.norm(u)
        v = np.cross(n, u)
        for k in range(edges):
            t = 2 * math.pi * k / edges
            e = n + mu * (math.cos(t) * u + math.sin(t) * v)
            e /= np.linalg.norm(e)
            w.append(np.concatenate([e, np.cross(p - com, e) / scale]))
    hull = ConvexHull(np.array(w))
    return float(np.min(-hull.equations[:, -1]))
