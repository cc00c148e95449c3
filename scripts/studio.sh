#!/usr/bin/env bash
# Browser tests of `steadfast studio` (docs/studio.md): installs what they
# need (the wasm32 target, Debian's chromium, the npm lock of studio-tests/),
# builds the CLI with the `studio` feature (its build script compiles the
# engine to WebAssembly), writes the pages from scratch and runs `node
# --test` in studio-tests/. Idempotent.
# STS_SHOTS=DIR saves the screenshot of docs/img there; STS_TIMING=FILE
# writes the edit → answer figures.
set -euo pipefail
cd "$(dirname "$0")/.."
rustup target list --installed | grep -qx wasm32-unknown-unknown ||
  rustup target add wasm32-unknown-unknown
scripts/browser-suite.sh studio-tests
# The CLI as scripts/test.sh builds it (`cargo test --workspace`, same
# profile and features, so its dependencies are reused; the engine optimised
# for the CLI's checks of the exports), plus the studio feature: only the
# CLI's own units and the WebAssembly build (cached in the build script's
# OUT_DIR) are new.
target=${CARGO_TARGET_DIR:-$PWD/target}
cargo test --locked --workspace --no-run --features steadfast-cli/simulate,steadfast-cli/studio
# The CLI's tests of the page itself (crates/steadfast-cli/tests/studio.rs),
# which need the feature; the filter selects none of the other binaries'.
cargo test --locked --workspace --features steadfast-cli/simulate,steadfast-cli/studio --test integration -- studio::
bin=$target/debug/steadfast
out="$target/studio-tests"
rm -rf "$out"
mkdir -p "$out"
"$bin" studio scenarios/thesis/case1-torque.toml -o "$out/case1.html"
"$bin" studio -o "$out/blank.html"
"$bin" studio scenarios/thesis/case3-2c1l.toml -o "$out/case3.html"
"$bin" studio scenarios/planning/3l3c-translate.toml -o "$out/lattice.html"
"$bin" studio scenarios/urdf/arm/reach-and-lift.toml -o "$out/arm.html"
# A plan's rotations as motion scenarios (the motion mode plays them in turn).
"$bin" plan scenarios/planning/3l3c-translate.toml --export "$out/moves" >/dev/null
cd studio-tests
STS_BIN="$bin" STS_CASE1="$out/case1.html" STS_BLANK="$out/blank.html" STS_CASE3="$out/case3.html" \
  STS_LATTICE="$out/lattice.html" STS_ARM="$out/arm.html" \
  STS_MOVES="$out/moves" node --test --test-concurrency=1
