#!/usr/bin/env bash
# steadfast against hpp-centroidal-dynamics' C++ core, natively, on identical
# instances, in one run: builds the peer (build.sh) and steadfast (release),
# runs both over the same n_c, checks that both see the same generators and
# the same verdict, and prints the medians and ratios per row.
#   [ROUNDS=5] bash bench/peers/hpp-cd/run.sh [N_C ...]     (default 4 64 256 1024)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$here/../.."/..
ns=("${@:-4 64 256 1024}")
ns=(${ns[*]})
peer="$(bash "$here/build.sh")"
(cd "$root" && cargo build --release --locked -q -p steadfast-cli)
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
csv="$(IFS=,; echo "${ns[*]}")"
# Both sides in alternating rounds (ROUNDS, default 5): a noisy minute on
# this shared VM then hits one round of each side, not one side; the table
# gives, per side, the median of its rounds' medians.
rounds="${ROUNDS:-5}"
files=()
for r in $(seq "$rounds"); do
  "$peer" "${ns[@]}" > "$tmp/peer.$r.jsonl"
  "$root/target/release/steadfast" bench --suite peers --contacts "$csv" --format json > "$tmp/steadfast.$r.json"
  files+=("$tmp/peer.$r.jsonl" "$tmp/steadfast.$r.json")
done
python3 "$here/compare.py" "${files[@]}"
