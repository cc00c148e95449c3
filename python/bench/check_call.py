"""The cost of one `steadfast.check` call from Python (the full static
analysis: potential stability with evidence, margin, μ_min, PS, guaranteed
stability, the JSON report parsed into a Report), per n_c.

The instances are the library's standard ones (n_c contacts on a 0.06 m
square, μ = 0.3, pyramid:4) under the load of thesis eq. (4.21), and thesis
Case 1 (5 contacts, PS exact). Each size runs `--rounds` rounds of `--calls`
calls; the table gives the median over rounds of the time per call.

    python python/bench/check_call.py [--contacts 4,5,6,8] [--calls 50] [--rounds 21]
"""

from __future__ import annotations

import argparse
import os
import pathlib
import platform
import statistics
import time

import numpy as np

import steadfast as sf

ROOT = pathlib.Path(__file__).resolve().parents[2]


def per_call(fn, calls: int) -> float:
    t0 = time.perf_counter()
    for _ in range(calls):
        fn()
    return (time.perf_counter() - t0) / calls


def cpu_model() -> str:
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.machine()


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--contacts", default="4,5,6,8")
    ap.add_argument("--calls", type=int, default=50)
    ap.add_argument("--rounds", type=int, default=21)
    a = ap.parse_args(argv)
    print(f"check() per call · {cpu_model()} ({os.cpu_count()} logical CPUs) · Python {platform.python_version()} · "
          f"numpy {np.__version__} · steadfast {sf.__version__} · RAYON_NUM_THREADS={os.environ.get('RAYON_NUM_THREADS')}")
    print()
    print("| instance | n_c | verdict | PS (%) | method | median per check() |")
    print("|---|---:|---|---:|---|---:|")
    cases = [(f"standard, eq. (4.21)", sf.standard_instance(int(n)), sf.standard_load()) for n in a.contacts.split(",")]
    case1 = sf.load_scenario(ROOT / "scenarios/thesis/case1-torque.toml")
    cases.append(("thesis Case 1", case1.problem(), np.array(case1.reaction())))
    for name, p, w in cases:
        r = sf.check(p, reaction=w)
        method = (r.data["percentage"] or {}).get("method", "—")
        times = [per_call(lambda: sf.check(p, reaction=w), a.calls) for _ in range(a.rounds)]
        ps = "—" if r.percentage is None else f"{r.percentage:.2f}"
        print(f"| {name} | {len(p)} | {r.verdict} | {ps} | {method} | {statistics.median(times) * 1e3:.3f} ms |")


if __name__ == "__main__":
    main()
