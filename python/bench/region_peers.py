"""The CoM's equilibrium region against pypoman's, on identical instances.

pypoman (Caron) projects the static-equilibrium polytope onto the CoM's
horizontal coordinates with Bretl and Lall's incremental method. Both sides
get the same contact set, the same inscribed pyramid (steadfast's edges:
n + mu (cos phi t1 + sin phi t2), phi = pi/2 + pi/N + 2 pi k/N, t1 the
world x projected on the tangent plane), the same weight, CoM height and
lateral force at a fixed point. Three kinds of set alternate: flat, on a
tilted plane, and non-coplanar with tilted normals.

The comparison: pypoman's polygon must lie inside steadfast's (to 1e-6 of
the footprint's size); each steadfast vertex outside pypoman's polygon is
settled by its witness, re-checked here in plain numpy (forces in their
pyramids that hold the body with the CoM at that vertex). The script
exits 1 on anything unsettled. Speed: each set is solved by both, in
alternation, ROUNDS times; the table gives medians per call.

    python python/bench/region_peers.py [--sets 200] [--rounds 3] [--seed 1]
"""

import argparse
import json
import math
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import pypoman

import steadfast as sf

G = 9.80665
KINDS = ("flat", "tilted", "non-coplanar")


def unit(v):
    return v / np.linalg.norm(v)


def frame(normal):
    """steadfast's tangent basis: t1 = world x projected on the tangent plane."""
    t1 = np.array([1.0, 0.0, 0.0]) - normal[0] * normal
    if np.linalg.norm(t1) < 1e-9:
        t1 = np.array([0.0, 1.0, 0.0]) - normal[1] * normal
    t1 = unit(t1)
    return t1, np.cross(normal, t1)


def scene(rng, kind):
    n_c = int(rng.integers(3, 9))
    size = 0.2
    if kind == "flat":
        pos = np.column_stack([rng.uniform(0, size, (n_c, 2)), np.zeros(n_c)])
        normals = np.tile([0.0, 0.0, 1.0], (n_c, 1))
    elif kind == "tilted":
        tilt, az = math.radians(rng.uniform(5, 25)), rng.uniform(0, 2 * math.pi)
        n = np.array([math.sin(tilt) * math.cos(az), math.sin(tilt) * math.sin(az), math.cos(tilt)])
        u, v = frame(n)
        ab = rng.uniform(0, size, (n_c, 2))
        pos = ab[:, :1] * u + ab[:, 1:] * v
        normals = np.tile(n, (n_c, 1))
    else:
        pos = np.column_stack([rng.uniform(0, size, (n_c, 2)), rng.uniform(0, 0.1, n_c)])
        normals = []
        for _ in range(n_c):
            tilt, az = math.radians(rng.uniform(0, 30)), rng.uniform(0, 2 * math.pi)
            normals.append([math.sin(tilt) * math.cos(az), math.sin(tilt) * math.sin(az), math.cos(tilt)])
        normals = np.array(normals)
    mass = float(rng.uniform(0.5, 5.0))
    com = np.append(pos[:, :2].mean(axis=0), pos[:, 2].max() + rng.uniform(0.05, 0.3))
    push = rng.uniform(0, 0.2) * mass * G if rng.random() < 0.7 else 0.0
    az = rng.uniform(0, 2 * math.pi)
    force = np.array([push * math.cos(az), push * math.sin(az), 0.0])
    return {
        "kind": kind, "pos": pos, "normals": normals, "mu": float(rng.uniform(0.3, 1.0)),
        "faces": int(rng.choice([4, 6, 8])), "mass": mass, "com": com, "force": force, "point": com.copy(),
    }


def toml(s):
    vec = lambda v: "[" + ", ".join(repr(float(x)) for x in v) + "]"  # noqa: E731
    lines = [f'name = "{s["kind"]}"', f"mu = {s['mu']!r}", f'friction = "pyramid:{s["faces"]}"']
    for p, n in zip(s["pos"], s["normals"]):
        lines += ["[[contacts]]", f"position = {vec(p)}", f"normal = {vec(n)}"]
    lines += ["[loads]", f"mass = {s['mass']!r}", f"center_of_mass = {vec(s['com'])}"]
    lines += ["[[loads.forces]]", f"force = {vec(s['force'])}", f"point = {vec(s['point'])}"]
    return "\n".join(lines) + "\n"


def edges(s):
    N = s["faces"]
    out = []
    for n in s["normals"]:
        t1, t2 = frame(n)
        for k in range(N):
            phi = math.pi / 2 + math.pi / N + 2 * math.pi * k / N
            out.append(n + s["mu"] * (math.cos(phi) * t1 + math.sin(phi) * t2))
    return np.array(out)


def pypoman_problem(s):
    """x = (lambda over every pyramid edge, c_x, c_y): force and moment balance
    about the origin with the CoM (c_x, c_y, h), lambda >= 0, projected on c."""
    N, pos = s["faces"], s["pos"]
    e = edges(s)
    m = len(e)
    points = np.repeat(pos, N, axis=0)
    W = np.array([0.0, 0.0, -s["mass"] * G])
    C = np.zeros((6, m + 2))
    C[:3, :m] = e.T
    C[3:, :m] = np.cross(points, e).T
    # c x W with W = (0, 0, Wz): (c_y Wz, -c_x Wz, 0).
    C[3, m + 1] = W[2]
    C[4, m] = -W[2]
    d = np.concatenate([-(W + s["force"]), -np.cross(s["point"], s["force"])])
    # The CoM height enters through c x W only as h * (W_x, W_y) = 0 here.
    A = np.hstack([-np.eye(m), np.zeros((m, 2))])
    b = np.zeros(m)
    E = np.zeros((2, m + 2))
    E[0, m], E[1, m + 1] = 1.0, 1.0
    return (E, np.zeros(2)), (A, b), (C, d)


def ccw(vs):
    vs = np.asarray(vs, dtype=float)
    c = vs.mean(axis=0)
    return vs[np.argsort(np.arctan2(vs[:, 1] - c[1], vs[:, 0] - c[0]))]


def area(vs):
    x, y = vs[:, 0], vs[:, 1]
    return 0.5 * abs(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


def outside(poly, q):
    """How far q lies outside the convex ccw polygon (<= 0 inside)."""
    worst = -math.inf
    for a, b in zip(poly, np.roll(poly, -1, axis=0)):
        edge = b - a
        length = np.linalg.norm(edge)
        if length == 0:
            continue
        normal = np.array([edge[1], -edge[0]]) / length
        worst = max(worst, float(np.dot(q - a, normal)))
    return worst


def witness_holds(s, vertex):
    """The vertex's forces, re-checked: in their pyramids, holding the body
    with the CoM at the vertex (force per unit weight, moment per weight x size)."""
    W = np.array([0.0, 0.0, -s["mass"] * G])
    f = np.array(vertex["forces"], dtype=float)
    c = np.array(vertex["com"], dtype=float)
    scale, size = abs(W[2]), max(np.ptp(s["pos"], axis=0).max(), 1e-9)
    tol = 1e-7
    if np.abs(f.sum(axis=0) + W + s["force"]).max() > tol * scale:
        return False
    moment = np.cross(s["pos"], f).sum(axis=0) + np.cross(c, W) + np.cross(s["point"], s["force"])
    if np.abs(moment).max() > tol * scale * size:
        return False
    N, mu = s["faces"], s["mu"]
    for fi, n in zip(f, s["normals"]):
        t1, t2 = frame(n)
        fn, a, b = fi @ n, fi @ t1, fi @ t2
        if fn < -tol * scale:
            return False
        for k in range(N):
            phi = math.pi / 2 + 2 * math.pi * k / N
            if math.cos(phi) * a + math.sin(phi) * b > mu * math.cos(math.pi / N) * fn + tol * scale:
                return False
    return True


def compare(s, region, peer):
    """(settled, pypoman's area shortfall per steadfast's area, its largest
    miss per footprint size, a note)."""
    size = max(np.ptp(s["pos"][:, :2], axis=0).max(), 1e-9)
    tol = 1e-6 * size
    if region["kind"] != "polygon":
        return peer is None, 0.0, 0.0, f"steadfast {region['kind']}, pypoman {'none' if peer is None else 'a polygon'}"
    ours = ccw([v["com"][:2] for v in region["vertices"]])
    if peer is None:
        # pypoman raised: every steadfast vertex must still hold.
        ok = all(witness_holds(s, v) for v in region["vertices"])
        return ok, 1.0, 0.0, "pypoman failed"
    theirs = ccw(peer)
    if any(outside(ours, q) > tol for q in theirs):
        return False, 0.0, 0.0, "a pypoman vertex outside steadfast's polygon"
    miss = 0.0
    for v in region["vertices"]:
        d = outside(theirs, np.array(v["com"][:2]))
        if d > tol:
            if not witness_holds(s, v):
                return False, 0.0, d / size, "a steadfast vertex beyond pypoman's without a valid witness"
            miss = max(miss, d / size)
    a_ours = area(ours)
    short = (a_ours - area(theirs)) / a_ours if a_ours > 0 else 0.0
    return True, max(short, 0.0), miss, ""


def run(sets, rounds, seed):
    rng = np.random.default_rng(seed)
    rows, failures = [], []
    with tempfile.TemporaryDirectory() as tmp:
        for i in range(sets):
            s = scene(rng, KINDS[i % 3])
            path = Path(tmp) / f"set{i}.toml"
            path.write_text(toml(s))
            scenario = sf.load_scenario(str(path))
            proj, ineq, eq = pypoman_problem(s)
            t_ours, t_theirs, peer, error = [], [], None, None
            for _ in range(rounds):
                t0 = time.perf_counter()
                text = scenario.region_json()
                t_ours.append(time.perf_counter() - t0)
                t0 = time.perf_counter()
                try:
                    peer = pypoman.project_polytope(proj, ineq, eq, method="bretl")
                except Exception as e:  # pypoman's failures are counted, not fatal
                    peer, error = None, f"{type(e).__name__}: {e}"
                t_theirs.append(time.perf_counter() - t0)
            region = json.loads(text)
            ok, short, miss, note = compare(s, region, peer)
            if not ok:
                failures.append(f"set {i} ({s['kind']}, n_c = {len(s['pos'])}): {note} {error or ''}")
            rows.append({"kind": s["kind"], "n_c": len(s["pos"]), "ours": statistics.median(t_ours),
                         "theirs": statistics.median(t_theirs), "short": short, "miss": miss,
                         "peer_failed": peer is None, "region": region["kind"]})
    return rows, failures


def report(rows):
    out = ["| sets | kind | steadfast (median) | pypoman bretl (median) | ratio | pypoman short of the region | largest short (area) | pypoman failed |",
           "|---|---|---|---|---|---|---|---|"]
    for kind in KINDS + ("all",):
        rs = [r for r in rows if kind in ("all", r["kind"])]
        if not rs:
            continue
        ours = statistics.median(r["ours"] for r in rs)
        theirs = statistics.median(r["theirs"] for r in rs)
        short = [r for r in rs if r["short"] > 1e-6 and not r["peer_failed"]]
        largest = max((r["short"] for r in short), default=0.0)
        out.append(f"| {len(rs)} | {kind} | {ours * 1e6:.0f} µs | {theirs * 1e6:.0f} µs | {theirs / ours:.1f}x | "
                   f"{len(short)} | {100 * largest:.2f} % | {sum(r['peer_failed'] for r in rs)} |")
    return "\n".join(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sets", type=int, default=200)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    rows, failures = run(args.sets, args.rounds, args.seed)
    print(report(rows))
    regions = {k: sum(r["region"] == k for r in rows) for k in ("polygon", "empty", "unbounded", "unknown")}
    print(f"\nsteadfast regions: {regions}; unsettled differences: {len(failures)}")
    for f in failures:
        print("UNSETTLED", f, file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
