"""One potential-stability query from Python on fixed contacts: steadfast's
Checker beside hpp-centroidal-dynamics' PP check, same instances, same run,
alternating.

The contacts are the library's standard instance (n_c contacts on a 0.06 m
square centred on the world origin, normals +z, μ = 0.3, the 4-sided
inscribed pyramid, which is hpp's 4-generator cone). Each query is a static
body of 1 kg at a random centre of mass c (|x|, |y| ≤ 4 cm, z in 1-20 cm),
about a third of them outside the support:

- steadfast: ``checker(w)`` with w = loads_from_com(1, c, gravity=(0, 0, -9.81),
  reference_point=(0, 0, 0)) computed beforehand (a (6,) float64 array);
- hpp: ``eq.checkRobustEquilibrium(c)`` of an Equilibrium set up with
  EQUILIBRIUM_ALGORITHM_PP (its polytope H·w ≤ h, computed once by cdd).

Every round times a loop over all instances with each tool, the order
swapped every round; the table gives the median over the rounds of the time
per call (the loop's own cost included for both). The verdicts must agree on
every instance (the script exits non-zero otherwise).

    python python/bench/single_query.py [--contacts 4,8,16] [--queries 2000] [--rounds 41]
"""

from __future__ import annotations

import argparse
import glob
import os
import platform
import statistics
import sys
import time


def _reexec_for_hpp() -> None:
    """The hpp wheel's libraries live in site-packages/cmeel.prefix/lib without
    an RPATH: put that directory on LD_LIBRARY_PATH and restart once."""
    try:
        import hpp_centroidal_dynamics  # noqa: F401
        return
    except ImportError:
        pass
    if os.environ.get("_SINGLE_QUERY_REEXEC"):
        return
    libs = [d for p in sys.path for d in glob.glob(os.path.join(p, "cmeel.prefix", "lib"))]
    if not libs:
        return
    env = dict(os.environ)
    env["LD_LIBRARY_PATH"] = os.pathsep.join(libs + [env.get("LD_LIBRARY_PATH", "")])
    env["_SINGLE_QUERY_REEXEC"] = "1"
    os.execve(sys.executable, [sys.executable] + sys.argv, env)


_reexec_for_hpp()

import numpy as np  # noqa: E402

import steadfast as sf  # noqa: E402

try:
    import hpp_centroidal_dynamics as hpp  # noqa: E402
except ImportError:  # pragma: no cover
    hpp = None

MU = 0.3
MASS = 1.0
G = 9.81  # hpp's gravity


def coms(k: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    c = np.empty((k, 3))
    c[:, :2] = rng.uniform(-0.04, 0.04, (k, 2))
    c[:, 2] = rng.uniform(0.01, 0.2, k)
    return c


def per_call(fn, args) -> float:
    t0 = time.perf_counter()
    for a in args:
        fn(a)
    return (time.perf_counter() - t0) / len(args)


def cpu_model() -> str:
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.machine()


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--contacts", default="4,8,16")
    ap.add_argument("--queries", type=int, default=2000, help="instances (CoMs) per size")
    ap.add_argument("--rounds", type=int, default=41, help="timed rounds per tool (median reported)")
    a = ap.parse_args(argv)
    print(f"single query · {cpu_model()} ({os.cpu_count()} logical CPUs) · Python {platform.python_version()} · "
          f"numpy {np.__version__} · steadfast {sf.__version__} · hpp {'yes' if hpp else 'missing'}")
    print()
    print("| n_c | stable | steadfast checker(w) | steadfast checker(list) | hpp PP checkRobustEquilibrium(c) | hpp / sf |")
    print("|---:|---:|---:|---:|---:|---:|")
    bad = 0
    for n in (int(s) for s in a.contacts.split(",")):
        p = sf.standard_instance(n)
        checker = sf.Checker(p)
        c = coms(a.queries, seed=n)
        w = sf.loads_from_com(MASS, c, gravity=[0, 0, -G], reference_point=[0, 0, 0])
        ws = list(w)  # (6,) float64 arrays
        wl = [list(map(float, row)) for row in w]
        cs = list(c)
        ours = np.array([checker(x) for x in ws])
        eq = None
        if hpp is not None:
            eq = hpp.Equilibrium("single-query", MASS, 4, hpp.SolverLP.SOLVER_LP_QPOASES)
            if not eq.setNewContacts(p.points, p.normals, MU, hpp.EquilibriumAlgorithm.EQUILIBRIUM_ALGORITHM_PP):
                raise SystemExit("hpp: setNewContacts (PP) failed")
            theirs = np.array([eq.checkRobustEquilibrium(x)[1] for x in cs])
            diff = int(np.sum(theirs != ours))
            if diff:
                print(f"n_c = {n}: {diff} of {len(cs)} verdicts differ from hpp's", file=sys.stderr)
                bad += diff
        times: dict[str, list[float]] = {"sf": [], "sf_list": [], "hpp": []}
        tools = [("sf", checker, ws), ("sf_list", checker, wl)]
        if eq is not None:
            tools.append(("hpp", eq.checkRobustEquilibrium, cs))
        for r in range(a.rounds):
            for name, fn, args in (tools if r % 2 == 0 else tools[::-1]):
                times[name].append(per_call(fn, args))
        med = {k: statistics.median(v) for k, v in times.items() if v}
        hpp_cell = f"{med['hpp'] * 1e6:.3f} µs" if "hpp" in med else "—"
        ratio = f"{med['hpp'] / med['sf']:.2f}×" if "hpp" in med else "—"
        print(f"| {n} | {ours.mean() * 100:.0f} % | {med['sf'] * 1e6:.3f} µs | {med['sf_list'] * 1e6:.3f} µs | "
              f"{hpp_cell} | {ratio} |")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
