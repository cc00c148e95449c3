#!/usr/bin/env bash
# The library's examples (crates/steadfast/examples/): each must run to the
# end. Needs only cargo; idempotent.
#
# `cargo test --workspace` (scripts/test.sh) has just built them, with the
# test profile (optimised, opt-level 2) and the workspace's features; the
# same build command finds them fresh and names their paths, so the suite
# compiles nothing (a `cargo run --release` here used to build the engine
# and its dev-dependencies again, in release).
set -euo pipefail
cd "$(dirname "$0")/../.."
paths=$(cargo build --workspace --locked --features steadfast-cli/simulate --profile test \
  -p steadfast --examples --message-format=json-render-diagnostics |
  python3 -c '
import json, sys
for line in sys.stdin:
    m = json.loads(line)
    if m.get("reason") == "compiler-artifact" and "example" in m["target"]["kind"] and m.get("executable"):
        print(m["target"]["name"], m["executable"])
')
for ex in static_check motion many_loads; do
  echo "-- example $ex"
  exe=$(awk -v n="$ex" '$1 == n { print $2 }' <<<"$paths")
  [ -x "$exe" ] || { echo "example $ex was not built" >&2; exit 1; }
  "$exe"
done
