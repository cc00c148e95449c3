#!/usr/bin/env bash
# Installs Debian packages for a test suite: as root directly, otherwise with
# sudo when it exists; without either (or without apt-get) it names the
# packages to install and fails, so a suite never half-runs.
# Usage: scripts/apt-install.sh PACKAGE...
set -euo pipefail
[ "$#" -gt 0 ] || { echo "usage: $0 PACKAGE..." >&2; exit 2; }
need() {
  local hint=$1
  shift
  echo "error: this suite needs the packages: $*" >&2
  echo "  $hint" >&2
  exit 1
}
if ! command -v apt-get >/dev/null 2>&1; then
  need "install them with your system's package manager ($*), then run again" "$@"
fi
if [ "$(id -u)" -eq 0 ]; then
  run=()
elif command -v sudo >/dev/null 2>&1; then
  run=(sudo)
else
  need "run as root: apt-get update && apt-get install -y $*" "$@"
fi
echo "installing with apt-get${run:+ (via sudo)}: $*" >&2
"${run[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -qq
"${run[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "$@" >/dev/null
