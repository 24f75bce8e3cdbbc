#!/usr/bin/env bash
# Create (once) the Python venv used by the OpenCascade interop test and
# print the path of its python as the last line of stdout.
#
#   tools/ensure_venv.sh            # venv at $REPO/target/interop-venv
#   BEVELFORGE_VENV=/some/dir tools/ensure_venv.sh
#
# The venv holds cadquery-ocp (OpenCascade's Python bindings, the STEP reader
# of record), trimesh (STL checks) and lib3mf (the 3MF Consortium's reader,
# for the 3MF checks of tests/it/exchange.rs). trimesh needs only numpy for what
# tests/interop/occ_check.py asks of it (load, merge vertices, volume,
# watertight, winding), so no optional extras are installed.
#
# When the venv's python already imports both OCP and trimesh, pip is not run.
set -euo pipefail

REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
VENV="${BEVELFORGE_VENV:-$REPO/target/interop-venv}"
PY="$VENV/bin/python"

# Tested on CPython 3.11 / Debian x86_64 with cadquery-ocp 8.0.1.1.0 (OCCT 8.0),
# trimesh 5.2.4, numpy 2.4.6. occ_check.py uses OCP 8 names (OCP.collections),
# which 7.x does not have, hence the 8.0 floor.
REQUIREMENTS=(
  "cadquery-ocp>=8.0.1,<8.1"
  "trimesh>=4.0,<6"
  "numpy>=1.24,<3"
  "lib3mf>=2.3,<3"
)

imports_ok() {
  [ -x "$PY" ] && "$PY" -c 'import OCP.STEPControl, trimesh, lib3mf' >/dev/null 2>&1
}

if ! imports_ok; then
  if [ ! -x "$PY" ]; then
    echo "ensure_venv: creating venv at $VENV" >&2
    python3 -m venv "$VENV"
  fi
  echo "ensure_venv: installing ${REQUIREMENTS[*]}" >&2
  "$PY" -m pip install --quiet --disable-pip-version-check "${REQUIREMENTS[@]}" >&2
  if ! imports_ok; then
    echo "ensure_venv: OCP, trimesh or lib3mf still does not import from $PY" >&2
    exit 1
  fi
fi

echo "$PY"
