#!/usr/bin/env bash
# Prints the path of a Python venv holding the packages of a requirements
# file, creating it once: `scripts/python-venv.sh NAME REQUIREMENTS...`.
# The venvs are installs, not build output: they live in the user's cache
# (STEADFAST_CACHE, default ~/.cache/steadfast), keyed by the requirements'
# text and the interpreter, so a fresh clone reuses them and a changed list
# gets a new one. Everything but the path goes to stderr.
set -euo pipefail
cd "$(dirname "$0")/.."
name=$1
shift
PY=${PYTHON:-python3}
if ! command -v "$PY" >/dev/null || ! "$PY" -c 'import ensurepip, venv' 2>/dev/null; then
  scripts/apt-install.sh python3 python3-venv python3-dev >&2
  PY=python3
fi
key=$({ "$PY" --version; cat "$@"; } | sha256sum | cut -c1-12)
cache=${STEADFAST_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/steadfast}
venv=$cache/$name-$key
if [ ! -e "$venv/.complete" ]; then
  # Debian packages a requirements file names on a `# apt: PKG...` line.
  apt=$(sed -n 's/^# apt: //p' "$@" | tr '\n' ' ')
  missing=()
  for pkg in $apt; do
    dpkg -s "$pkg" >/dev/null 2>&1 || missing+=("$pkg")
  done
  [ "${#missing[@]}" -eq 0 ] || scripts/apt-install.sh "${missing[@]}" >&2
  rm -rf "$venv"
  mkdir -p "$cache"
  echo "python-venv.sh: installing $* into $venv (once)" >&2
  "$PY" -m venv "$venv" >&2
  "$venv/bin/python" -m pip install -q --upgrade pip >&2
  for req in "$@"; do
    "$venv/bin/python" -m pip install -q -r "$req" >&2
  done
  touch "$venv/.complete"
fi
echo "$venv"
