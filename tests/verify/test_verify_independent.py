"""Independent check of libfcg's wrench-space test on random contact sets.

The C++ answer comes from verify_driver (path in $FCG_VERIFY_DRIVER). Here the
same wrenches are rebuilt with numpy from the documented rules, force closure
is decided by a linear programme (no convex hull involved), and epsilon is
recomputed with scipy's ConvexHull. Sets whose |epsilon| <= 1e-6 are too close
to the boundary for a yes/no comparison to mean anything and are left out of
the force-closure comparison only; epsilon itself is compared on every set.
"""
import os
import subprocess

import numpy as np
import pytest
from scipy.optimize import brentq, linprog
from scipy.spatial import ConvexHull, QhullError

N_SETS = 1200
SEED = 20050401
NEAR_BOUNDARY = 1e-6   # |epsilon| at or below this: no FC comparison
EPS_AGREEMENT = 1e-6   # absolute agreement on epsilon
FC_TOLERANCE = 1e-9    # libfcg's default WrenchOptions::tolerance
LP_T_MIN = 1e-8        # see lp_force_closure


def driver_path():
    path = os.environ.get("FCG_VERIFY_DRIVER")
    if not path:
        pytest.fail("FCG_VERIFY_DRIVER is not set: run this test through ctest")
    if not os.access(path, os.X_OK):
        pytest.fail(f"FCG_VERIFY_DRIVER={path} is not an executable")
    return path


# ---------------------------------------------------------------- wrenches --

BASIS_STEPS = {"centre": 0, "centroid": 0, "farthest": 0, "axes": 0}  # which rule decided, for coverage


def off_line(d, n):
    return d - np.dot(d, n) * n


def tangent_basis(i, points, n, c, min_length):
    # The rule stated in verify/wrenches.h, written again: u is the unit part
    # orthogonal to n of the first of these longer than 1e-6 L: c - p; the
    # other contacts' centroid - p; p_j - p for the other contact farthest off
    # the normal line (the first in order within a relative 1e-6 of it);
    # else the axis with the smallest |n_i| (np.argmin takes the lowest index
    # on ties), u = n x a / |n x a|.
    p = points[i]
    others = [q - p for j, q in enumerate(points) if j != i]
    lengths = [np.linalg.norm(off_line(d, n)) for d in others]
    farthest = max(lengths)
    tied = [d for d, l in zip(others, lengths) if l >= (1 - 1e-6) * farthest]
    for step, d in [("centre", c - p), ("centroid", sum(others) / len(others))] + [("farthest", d) for d in tied]:
        t = off_line(d, n)
        if np.linalg.norm(t) > min_length:
            BASIS_STEPS[step] += 1
            u = t / np.linalg.norm(t)
            return u, np.cross(n, u)
    BASIS_STEPS["axes"] += 1
    a = np.zeros(3)
    a[int(np.argmin(np.abs(n)))] = 1.0
    u = np.cross(n, a)
    u /= np.linalg.norm(u)
    return u, np.cross(n, u)


def wrenches(s):
    blocks = []
    for i, (p, n) in enumerate(zip(s["points"], s["normals"])):
        if s["mu"] == 0.0:
            edges = n[None, :]
        else:
            u, v = tangent_basis(i, list(s["points"]), n, s["c"], 1e-6 * s["L"])
            th = 2.0 * np.pi * np.arange(s["m"]) / s["m"]
            edges = n + s["mu"] * (np.outer(np.cos(th), u) + np.outer(np.sin(th), v))
            edges = edges / np.linalg.norm(edges, axis=1, keepdims=True)
        blocks.append(np.hstack([edges, np.cross(p - s["c"], edges) / s["L"]]))
    return np.vstack(blocks)


def spans_r6(w):
    return len(w) >= 7 and np.linalg.matrix_rank(w - w.mean(axis=0)) == 6


def lp_force_closure(w):
    """Origin strictly inside conv(w) iff the points span R^6 and 0 is a
    convex combination with every weight > 0. Maximise the smallest weight t
    with the weights summing to N (so t <= 1). If the origin is inside by
    epsilon, t >= epsilon / (epsilon + |mean w|) > 6e-7 for epsilon > 1e-6
    (|w| < 1.5 here), far above LP_T_MIN; outside, the LP is infeasible."""
    if not spans_r6(w):
        return False
    n = len(w)
    c = np.zeros(n + 1)
    c[-1] = -1.0                                   # maximise t
    a_eq = np.zeros((7, n + 1))
    a_eq[:6, :n] = w.T                             # sum lambda_i w_i = 0
    a_eq[6, :n] = 1.0                              # sum lambda_i = N
    b_eq = np.zeros(7)
    b_eq[6] = n
    a_ub = np.hstack([-np.eye(n), np.ones((n, 1))])  # t - lambda_i <= 0
    tight = {"primal_feasibility_tolerance": 1e-10, "dual_feasibility_tolerance": 1e-10}
    # HiGHS's simplex sometimes ends with model status "unknown" (seen on
    # one machine for set 343, clearly outside: epsilon -5.8e-4); its
    # interior-point method, then default tolerances, decide such a set.
    # No answer from any of them fails the test.
    messages = []
    for method, options in (("highs", tight), ("highs-ipm", tight), ("highs", {})):
        res = linprog(c, A_ub=a_ub, b_ub=np.zeros(n), A_eq=a_eq, b_eq=b_eq,
                      bounds=[(0, None)] * n + [(0, 1)], method=method, options=options)
        if res.status == 2:                        # infeasible: 0 not in hull
            return False
        if res.status == 0:
            return -res.fun > LP_T_MIN
        messages.append(f"{method}: {res.message}")
    pytest.fail("no LP method decided the set: " + "; ".join(messages))


def hull_epsilon(w):
    """min over facets of -offset (scipy's equations are unit-normal,
    outward); 0 when there is no full-dimensional hull, as libfcg reports."""
    if not spans_r6(w):
        return 0.0
    try:
        return float(np.min(-ConvexHull(w).equations[:, -1]))
    except QhullError:
        return 0.0


# ------------------------------------------------------------ random sets --

def unit(v):
    return v / np.linalg.norm(v)


def tilt(rng, n, max_angle):
    """n turned by a random angle up to max_angle in a random direction."""
    t = unit(np.cross(n, rng.normal(size=3)))
    a = rng.uniform(0.0, max_angle)
    return unit(np.cos(a) * n + np.sin(a) * t)


def sphere_set(rng):
    """Four points on a sphere of random size and place, normals towards the
    centre, tilted. A random cap restricts where the points may lie: a small
    cap gives sets that cannot close."""
    r = 10.0 ** rng.uniform(-2, 2)
    centre = rng.uniform(-5, 5, size=3) * r
    axis = unit(rng.normal(size=3))
    cos_cap = rng.uniform(-1.0, 0.5)               # points with d.axis >= cos_cap
    dirs = []
    while len(dirs) < 4:
        d = unit(rng.normal(size=3))
        if d @ axis >= cos_cap:
            dirs.append(d)
    points = [centre + r * d for d in dirs]
    normals = [tilt(rng, -d, 0.4) for d in dirs]
    c = centre + rng.uniform(-0.2, 0.2, size=3) * r
    L = max(np.linalg.norm(p - c) for p in points) * rng.uniform(1.0, 1.5)
    return points, normals, c, L


def box_set(rng):
    """Four contacts on faces of a random box (faces may repeat), inward
    normals slightly tilted; L = distance from c to the farthest corner."""
    half = rng.uniform(0.5, 2.0, size=3) * 10.0 ** rng.uniform(-2, 2)
    centre = rng.uniform(-3, 3, size=3) * half
    points, normals = [], []
    for _ in range(4):
        axis, side = int(rng.integers(3)), rng.choice([-1.0, 1.0])
        q = rng.uniform(-0.9, 0.9, size=3) * half
        q[axis] = side * half[axis]
        n = np.zeros(3)
        n[axis] = -side
        points.append(centre + q)
        normals.append(tilt(rng, n, 0.15))
    c = centre + rng.uniform(-0.2, 0.2, size=3) * half
    corners = centre + np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1)
                                 for sz in (-1, 1)]) * half
    L = np.max(np.linalg.norm(corners - c, axis=1))
    return points, normals, c, L


def geometry_set(rng, i):
    points, normals, c, L = (sphere_set if i % 2 == 0 else box_set)(rng)
    return {"points": np.array(points), "normals": np.array(normals),
            "c": np.asarray(c), "L": float(L)}


def near_boundary_set(rng, i):
    """A geometry whose epsilon changes sign between mu = 0.01 and mu = 1,
    with mu set a relative 1e-3 .. 1e-1 to either side of the crossing found
    by a root search on the reference epsilon: decisions close to the boundary,
    where a loose tolerance or a wrong facet would show. Small cones
    (m = 3..5) keep the root search cheap."""
    while True:
        s = geometry_set(rng, i)
        s["m"] = int(rng.integers(3, 6))
        def eps_at(mu):
            return hull_epsilon(wrenches(dict(s, mu=mu)))
        lo, hi = 0.01, 1.0
        if not (eps_at(lo) < 0.0 < eps_at(hi)):
            continue
        # A crossing to 1e-6, well inside the smallest offset used below.
        crossing = brentq(eps_at, lo, hi, xtol=1e-6)
        side = rng.choice([-1.0, 1.0])
        s["mu"] = float(crossing * (1.0 + side * 10.0 ** rng.uniform(-3, -1)))
        return s


def random_sets(rng, count):
    """Seven in eight sets: random geometry, mu uniform in [0, 1] (exactly 0
    one time in twenty), m = 3..8. One in eight: near_boundary_set."""
    sets = []
    for i in range(count):
        if i % 8 == 7:
            sets.append(near_boundary_set(rng, i))
            continue
        s = geometry_set(rng, i)
        s["mu"] = 0.0 if rng.uniform() < 0.05 else float(rng.uniform(0.0, 1.0))
        s["m"] = int(rng.integers(3, 9))
        sets.append(s)
    return sets


def driver_line(s):
    fields = [s["mu"], s["m"], *s["c"], s["L"]]
    for p, n in zip(s["points"], s["normals"]):
        fields += [*p, *n]
    return " ".join(repr(float(x)) if not isinstance(x, int) else str(x) for x in fields)


def run_driver(lines):
    out = subprocess.run([driver_path()], input="\n".join(lines) + "\n",
                         capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stdout[-2000:] + out.stderr[-2000:]
    assert out.stderr == "", out.stderr[-2000:]
    rows = out.stdout.splitlines()
    assert len(rows) == len(lines)
    return [(int(a), float(b)) for a, b in (r.split() for r in rows)]


# ------------------------------------------------------------------ tests --

def test_agrees_with_lp_and_scipy_hull():
    rng = np.random.default_rng(SEED)
    sets = random_sets(rng, N_SETS)
    results = run_driver([driver_line(s) for s in sets])

    n_fc = n_not = n_near = n_flat = 0
    closest = np.inf  # smallest |epsilon| among the sets compared on FC
    fc_mismatch, eps_mismatch = [], []
    for i, (s, (fc, eps)) in enumerate(zip(sets, results)):
        w = wrenches(s)
        assert fc == (eps > FC_TOLERANCE), f"set {i}: fc flag and epsilon disagree"
        n_fc += fc
        n_not += 1 - fc
        eps_py = hull_epsilon(w)
        if abs(eps - eps_py) > EPS_AGREEMENT:
            eps_mismatch.append((i, eps, eps_py))
        if abs(eps) <= NEAR_BOUNDARY:
            n_near += 1
            n_flat += not spans_r6(w)
            continue
        closest = min(closest, abs(eps))
        if bool(fc) != lp_force_closure(w):
            fc_mismatch.append((i, fc, eps))

    summary = (f"{N_SETS} sets: {n_fc} force closure, {n_not} not, "
               f"{n_near} near the boundary (|eps| <= {NEAR_BOUNDARY}) "
               f"left out of the FC comparison, {n_flat} of them not spanning R^6, "
               f"the rest with the origin within {NEAR_BOUNDARY} of the hull boundary; "
               f"smallest |eps| compared "
               f"{closest:.2g}")
    print("\n" + summary)
    assert not fc_mismatch, f"{summary}; FC disagreements (set, fc, eps): {fc_mismatch[:10]}"
    assert not eps_mismatch, f"{summary}; epsilon disagreements: {eps_mismatch[:10]}"
    # The mix must exercise both answers, or agreement would prove little.
    assert n_fc >= 0.2 * N_SETS, summary
    assert n_not >= 0.2 * N_SETS, summary


def test_driver_reports_bad_input():
    good = "0.5 8 0 0 0 1 1 0 0 -1 0 0 -1 0 0 1 0 0 0 1 0 0 -1 0 0 -1 0 0 1 0"
    bad = "-0.5 8 0 0 0 1 1 0 0 -1 0 0"
    out = subprocess.run([driver_path()], input=good + "\n" + bad + "\n",
                         capture_output=True, text=True, timeout=60)
    rows = out.stdout.splitlines()
    assert out.returncode == 1
    assert rows[0].split()[0] == "1"               # cube sides, mu 0.5: closes
    assert rows[1].startswith("error 1 ") and "mu" in rows[1]


def rotation(rng):
    q, r = np.linalg.qr(rng.normal(size=(3, 3)))
    q = q * np.sign(np.diag(r))
    return q if np.linalg.det(q) > 0 else -q


def facing_sets(rng):
    """Contacts whose normal lines all pass through the centre, as in a
    concurrent grasp through it: on a sphere about c (the other contacts'
    centroid decides their cones), at a regular tetrahedron's face centres
    and at a cube's (the centroid on the line too: the farthest other
    contact, on a tie the first), each turned, scaled and placed at random."""
    s3 = 1 / np.sqrt(3.0)
    tetra = np.array([[s3, s3, s3], [s3, -s3, -s3], [-s3, s3, -s3], [-s3, -s3, s3]])
    cube = np.array([[1.0, 0, 0], [-1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]])
    sets = []
    for k in range(60):
        shape = (np.array([unit(rng.normal(size=3)) for _ in range(4)]), tetra, cube)[k % 3]
        R, r, c = rotation(rng), 10.0 ** rng.uniform(-2, 2), rng.uniform(-5, 5, size=3)
        points = np.array([c + r * (R @ d) for d in shape])
        normals = np.array([-(R @ d) / np.linalg.norm(d) for d in shape])
        sets.append({"points": points, "normals": normals, "c": c, "L": 1.2 * r,
                     "mu": float(rng.uniform(0.2, 1.0)), "m": int(rng.integers(3, 9))})
    return sets


def test_cones_of_contacts_facing_the_centre():
    # The first step of the cone rule never decides here: the library and
    # this file must agree on the later ones, which take over for every
    # contact, and both must be the same in every pose.
    rng = np.random.default_rng(SEED + 1)
    sets = facing_sets(rng)
    before = dict(BASIS_STEPS)
    reference = [hull_epsilon(wrenches(s)) for s in sets]
    used = {k: BASIS_STEPS[k] - before[k] for k in BASIS_STEPS}
    assert used["centre"] == 0 and used["centroid"] > 0 and used["farthest"] > 0, used
    results = run_driver([driver_line(s) for s in sets])
    for s, (fc, eps), ref in zip(sets, results, reference):
        assert abs(eps - ref) <= 1e-9 * max(1.0, abs(ref)), (eps, ref)
    # Each shape again in other poses: the same epsilon (the axes made it move).
    for k in range(3):
        base = sets[k]
        moved = []
        for _ in range(10):
            R, t = rotation(rng), rng.uniform(-50, 50, size=3)
            moved.append(dict(base, points=np.array([R @ p + t for p in base["points"]]),
                              normals=np.array([R @ n for n in base["normals"]]), c=R @ base["c"] + t))
        for fc, eps in run_driver([driver_line(m) for m in moved]):
            assert abs(eps - results[k][1]) <= 1e-9, (k, eps, results[k][1])
