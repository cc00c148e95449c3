"""Joins the hpp-cd peer's rows with `steadfast bench --suite peers` and
prints medians and ratios (peer time / steadfast time) per n_c.

Arguments: PEER.jsonl STEADFAST.json, repeated once per round; each time is
the median over the rounds of that side's per-round medians."""
import json
import platform
import statistics
import sys


def cpu():
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


TIMES = {
    "dlp_one_shot_us",
    "pp_query_us",
    "pp_setup_us",
    "one_shot_raw_us",
    "repeated_query_us",
    "repeated_setup_us",
}


def merged(rounds):
    """Per n_c: the first round's row with each time the median over rounds."""
    out = {}
    for n, row in rounds[0].items():
        row = dict(row)
        for k in TIMES & row.keys():
            if row[k] is not None:
                row[k] = statistics.median(r[n][k] for r in rounds)
        out[n] = row
    return out


args = sys.argv[1:]
if not args or len(args) % 2:
    sys.exit("usage: compare.py PEER.jsonl STEADFAST.json [PEER.jsonl STEADFAST.json ...]")
peers = [{r["n_c"]: r for r in map(json.loads, open(f))} for f in args[0::2]]
oursr = [{r["n_c"]: r for r in json.load(open(f))} for f in args[1::2]]
problems = []
for rnd in peers[1:]:
    if any(rnd[n]["dlp_equilibrium"] != peers[0][n]["dlp_equilibrium"] for n in rnd):
        problems.append("the peer's verdicts differ between rounds")
peer, ours = merged(peers), merged(oursr)
print(f"machine: {cpu()}, {platform.system()} {platform.machine()}; {len(peers)} alternating rounds")
print(
    "| n_c | hpp-cd DLP one-shot µs | steadfast one-shot from raw arrays µs | ratio "
    "| hpp-cd PP query µs (set-up) | steadfast repeated query µs (set-up) | query ratio | set-up ratio |"
)
print("|---|---|---|---|---|---|---|---|")
for n in sorted(ours):
    p, s = peer[n], ours[n]
    # hpp-cd's generators point from the contact into the body's side (its
    # sign convention); steadfast's edges are the forces on the body.
    def unit(v):
        n = sum(c * c for c in v) ** 0.5
        return tuple(round(c / n, 9) for c in v)

    hpp = sorted(unit(g) for g in p["generators_contact0"])
    edges = sorted(unit([-c for c in e]) for e in s["edges_contact0"])
    if hpp != edges:
        problems.append(f"n_c = {n}: generators differ: {hpp} vs {edges}")
    if p["dlp_equilibrium"] != s["stable"]:
        problems.append(f"n_c = {n}: verdicts differ")
    one = p["dlp_one_shot_us"] / s["one_shot_raw_us"]
    if p["pp_query_us"] is not None:
        pp = f'{p["pp_query_us"]:.3f} ({p["pp_setup_us"]:.0f})'
        qr = f'{p["pp_query_us"] / s["repeated_query_us"]:.1f}×'
        sr = f'{p["pp_setup_us"] / s["repeated_setup_us"]:.0f}×'
    else:
        pp, qr, sr = "–", "", ""
    print(
        f'| {n} | {p["dlp_one_shot_us"]:.2f} | {s["one_shot_raw_us"]:.2f} | {one:.1f}× '
        f'| {pp} | {s["repeated_query_us"]:.3f} ({s["repeated_setup_us"]:.1f}) | {qr} | {sr} |'
    )
for msg in problems:
    print("NOT IDENTICAL:", msg, file=sys.stderr)
sys.exit(1 if problems else 0)
