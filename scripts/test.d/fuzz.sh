#!/usr/bin/env bash
# Fuzz targets of fuzz/ (docs/reliability.md).
#
# CI (default): the targets are built as plain regression runners (libFuzzer
# linked, no coverage instrumentation, no cargo-fuzz needed) in the
# workspace's target folder (cargo builds the dependencies again for this
# separate workspace: docs/build-and-test-times.md), and each one
# runs every input of its seed corpus (fuzz/seeds/TARGET, the thesis
# scenarios, the shipped URDF robots and planning problems) and of the
# regression inputs (fuzz/regressions/TARGET): any panic, timeout (> 1 s),
# resident memory over 1 GB or single allocation over 1 GiB (the targets'
# allocator aborts) fails the step. Installing
# cargo-fuzz and building instrumented targets takes about 30 min on the
# 2-core CI machine, too slow for this step.
#
# FUZZ_SECONDS=N: also fuzz each target for N seconds with cargo-fuzz on the
# stable toolchain (installed if missing), one job.
set -euo pipefail
cd "$(dirname "$0")/../.."
export CARGO_BUILD_JOBS="${CARGO_BUILD_JOBS:-2}" RAYON_NUM_THREADS=1
targets=(scenario check analyze trajectory_csv urdf plan)

if ! command -v c++ >/dev/null 2>&1; then
  # libfuzzer-sys compiles libFuzzer (C++).
  scripts/apt-install.sh g++
fi

target=${CARGO_TARGET_DIR:-$PWD/target}
(cd fuzz && CARGO_TARGET_DIR="$target" cargo build --locked --bins)
# The targets' allocator (fuzz/src/alloc_limit.rs): an allocation over 1 GiB
# aborts, one at the limit does not.
(cd fuzz && CARGO_TARGET_DIR="$target" cargo test --locked --lib)
for t in "${targets[@]}"; do
  inputs=(fuzz/seeds/"$t"/*)
  if [ -d fuzz/regressions/"$t" ]; then
    inputs+=(fuzz/regressions/"$t"/*)
  fi
  log=$("$target"/debug/"$t" -timeout=1 -rss_limit_mb=1024 "${inputs[@]}" 2>&1) || {
    echo "$log"
    echo "fuzz regression: $t failed" >&2
    exit 1
  }
  ran=$(grep -c '^Executed ' <<<"$log" || true)
  echo "fuzz regression: $t ran $ran of ${#inputs[@]} inputs"
  [ "$ran" -eq "${#inputs[@]}" ]
done

if [ -n "${FUZZ_SECONDS:-}" ]; then
  command -v cargo-fuzz >/dev/null 2>&1 || cargo install cargo-fuzz --version '^0.13' --locked
  cd fuzz
  export RUSTFLAGS="-Cllvm-args=-max-loads-per-memcmp=0"
  for t in "${targets[@]}"; do
    mkdir -p corpus/"$t"
    cargo fuzz run --sanitizer none "$t" corpus/"$t" seeds/"$t" -- \
      -dict=scenario.dict -timeout=1 -rss_limit_mb=1024 \
      -max_total_time="$FUZZ_SECONDS" -jobs=1 -workers=1
  done
fi
