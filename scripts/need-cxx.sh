#!/usr/bin/env bash
# libfuzzer-sys compiles libFuzzer, which is C++: real fuzzing
# (scripts/fuzz.sh, the fuzz crate's `libfuzzer` feature) needs c++.
set -euo pipefail
cd "$(dirname "$0")/.."
command -v c++ >/dev/null 2>&1 || scripts/apt-install.sh g++
