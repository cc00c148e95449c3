#!/usr/bin/env bash
# Real fuzzing of the targets in fuzz/ (docs/reliability.md, "Fuzzing"):
# FUZZ_SECONDS=N (default 60) seconds per target with cargo-fuzz on the
# stable toolchain (installed if missing), one job. The test command only
# replays the targets' seeds and regression inputs (fuzz/tests/replay.rs).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/need-cxx.sh
export RAYON_NUM_THREADS=1
targets=(scenario check analyze trajectory_csv urdf plan)
command -v cargo-fuzz >/dev/null 2>&1 || cargo install cargo-fuzz --version '^0.13' --locked
cd fuzz
export RUSTFLAGS="-Cllvm-args=-max-loads-per-memcmp=0"
# Symbolised crash reports (a member crate cannot set the release profile).
export CARGO_PROFILE_RELEASE_DEBUG=1
for t in "${targets[@]}"; do
  mkdir -p corpus/"$t"
  cargo fuzz run --features libfuzzer --sanitizer none "$t" corpus/"$t" seeds/"$t" -- \
    -dict=scenario.dict -timeout=1 -rss_limit_mb=1024 \
    -max_total_time="${FUZZ_SECONDS:-60}" -jobs=1 -workers=1
done
