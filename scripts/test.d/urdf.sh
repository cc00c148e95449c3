#!/usr/bin/env bash
# The shortest executable move durations of the URDF examples, as the
# guide's URDF page (docs/urdf.md, its table of examples) states them, by
# scripts/bisect-duration.sh on the debug binary `cargo test` already built
# (about ten seconds).
set -euo pipefail
cd "$(dirname "$0")/../.."
target=${CARGO_TARGET_DIR:-$PWD/target}
[ -x "$target"/debug/steadfast ] || cargo build --locked -p steadfast-cli --quiet
bin=$target/debug/steadfast
page=docs/urdf.md
check() {
  local file=$1 want got
  # The last cell of the file's row in the page's table: "| `FILE` | … | 1.5785 s |".
  want=$(grep -F "| \`$file\` |" "$page" | sed -E 's/.*\| *([0-9.]+) s *\| *$/\1/')
  [[ $want =~ ^[0-9.]+$ ]] || { echo "$page has no shortest duration for $file" >&2; exit 1; }
  got=$(scripts/bisect-duration.sh "$file" 0.5 2 "$bin" | sed -E 's/^executable for T >= ([0-9.]+) s.*/\1/')
  awk -v g="$got" -v w="$want" 'BEGIN { exit !(g - w < 1e-3 && w - g < 1e-3) }' || {
    echo "$file: shortest executable move $got s, $page says $want s" >&2
    exit 1
  }
  echo "$file: executable for moves of $got s or longer"
}
check scenarios/urdf/snake/lift-head.toml
check scenarios/urdf/arm/reach-and-lift.toml
