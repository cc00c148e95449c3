#!/usr/bin/env bash
# What a browser suite needs: Debian's chromium, node and npm (installed
# with scripts/apt-install.sh when missing), and the npm lock of the folder
# given (playwright-core only). Idempotent.
# Usage: scripts/browser-suite.sh FOLDER
set -euo pipefail
[ "$#" -eq 1 ] || { echo "usage: $0 FOLDER" >&2; exit 2; }
cd "$(dirname "$0")/.."
need=()
command -v chromium >/dev/null 2>&1 || need+=(chromium)
command -v npm >/dev/null 2>&1 || need+=(nodejs npm)
[ "${#need[@]}" -eq 0 ] || scripts/apt-install.sh "${need[@]}"
(cd "$1" && npm ci --no-audit --no-fund --loglevel=error)
