#!/usr/bin/env python3
"""Smallest mu and shortest T per 90 deg at which every move of a plan stays
executable (issue 16): plans FILE once, exports its moves, then bisects mu
and T on the exported motion scenarios with `steadfast analyze`.

Usage: scripts/plan-margins.py FILE [--bin target/release/steadfast]
"""
import json, re, subprocess, sys, tempfile, pathlib

args = sys.argv[1:]
binary = "target/release/steadfast"
if "--bin" in args:
    i = args.index("--bin"); binary = args[i + 1]; del args[i:i + 2]
problem = args[0]
out = pathlib.Path(tempfile.mkdtemp(prefix="plan-margins-"))
res = json.loads(subprocess.run([binary, "plan", problem, "--format", "json", "--export", str(out)],
                                check=True, capture_output=True, text=True).stdout)
if not res["executable"]:
    sys.exit(f"{problem}: no executable plan ({res['outcome']})")
moves = sorted(out.glob("*-move-*.toml"))
texts = [m.read_text() for m in moves]
turns = [abs(round(float(re.search(r"qf = (\S+)", t).group(1)) / (3.141592653589793 / 2))) for t in texts]

def executable(mu, T):
    for text, n in zip(texts, turns):
        t = re.sub(r"^mu = .*$", f"mu = {mu!r}", text, flags=re.M)
        t = re.sub(r"^t_f = .*$", f"t_f = {T * n!r}", t, flags=re.M)
        p = out / "probe.toml"; p.write_text(t)
        r = subprocess.run([binary, "analyze", str(p), "--potential-only", "--format", "json"],
                           capture_output=True, text=True)
        if r.returncode != 0 or not json.loads(r.stdout)["executable"]:
            return False
    return True

def bisect(ok, lo, hi, iters=30):
    # ok(hi) holds, ok(lo) does not (or lo is the floor): smallest ok value.
    if ok(lo):
        return lo
    for _ in range(iters):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if ok(mid) else (mid, hi)
    return hi

T0 = res["moves"][next(i for i, m in enumerate(res["moves"]) if m["rotations"])]["duration"] / \
    next(m["rotations"] for m in res["moves"] if m["rotations"])
mu0 = float(re.search(r"^mu = (\S+)", texts[0], flags=re.M).group(1))
mu_min = bisect(lambda m: executable(m, T0), 0.0, mu0)
t_min = bisect(lambda T: executable(mu0, T), 1e-3, T0)
print(json.dumps({"file": problem, "moves": len(res["moves"]), "rotations": res["total_rotations"],
                  "mu_min_at_T": {"T": T0, "mu_min": mu_min},
                  "T_min_at_mu": {"mu": mu0, "T_min": t_min}}, indent=2))
