#!/usr/bin/env bash
# libfuzzer-sys (the fuzz targets, a workspace member) compiles libFuzzer,
# which is C++: any build of the workspace, clippy's included, needs c++.
set -euo pipefail
cd "$(dirname "$0")/.."
command -v c++ >/dev/null 2>&1 || scripts/apt-install.sh g++
