#!/usr/bin/env bash
# Create (once) one of the project's Python venvs and print the path of its
# python as the last line of stdout.
#
#   tools/ensure_venv.sh            # interop: target/interop-venv (tests/interop.rs)
#   tools/ensure_venv.sh cq         # CadQuery: target/cq-venv (tools/python_test.sh)
#   tools/ensure_venv.sh b3d        # build123d: target/b3d-venv (tools/python_test.sh)
#   BEVELFORGE_VENV=/some/dir tools/ensure_venv.sh [KIND]
#
# Why three: cadquery 2.8 needs its own OpenCascade bindings (cadquery-ocp
# 7.9), build123d 0.13 pulls cadquery-ocp 8.0, and the two cannot share a
# venv; the interop checks (tests/interop/occ_check.py) use OCP 8 names.
#
# interop: cadquery-ocp (the STEP reader of record), trimesh (STL checks; it
# needs only numpy for what occ_check.py asks of it) and lib3mf (the 3MF
# Consortium's reader, for tests/exchange.rs).
# cq / b3d: the CAD library, and what the Python tests use: pytest, maturin
# (builds the wheel), mypy (stubtest and --strict on the examples), trimesh,
# tqdm (the progress bar) and dask.distributed (bevelforge.distributed).
#
# When the venv's python already imports every module of its kind, pip is not
# run. Tested on CPython 3.11 / Debian x86_64.
set -euo pipefail

REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
KIND="${1:-interop}"
TOOLS=("pytest>=7,<10" "maturin>=1.7,<2" "mypy>=1.10,<2" "trimesh>=4.0,<6" "tqdm>=4.60,<5"
  "distributed>=2024.1")
case "$KIND" in
  interop)
    DIR="interop-venv"
    REQUIREMENTS=("cadquery-ocp>=8.0.1,<8.1" "trimesh>=4.0,<6" "numpy>=1.24,<3" "lib3mf>=2.3,<3")
    IMPORTS="import OCP.STEPControl, trimesh, lib3mf"
    ;;
  cq)
    DIR="cq-venv"
    # cadquery 2.8.0 pins cadquery-ocp 7.9 (OCCT 7.9).
    REQUIREMENTS=("cadquery==2.8.0" "${TOOLS[@]}")
    IMPORTS="import cadquery, OCP.STEPControl, pytest, maturin, mypy, trimesh, tqdm, distributed"
    ;;
  b3d)
    DIR="b3d-venv"
    # build123d 0.13.0 pulls cadquery-ocp 8.0 (OCCT 8.0).
    REQUIREMENTS=("build123d==0.13.0" "${TOOLS[@]}")
    IMPORTS="import build123d, OCP.STEPControl, pytest, maturin, mypy, trimesh, tqdm"
    ;;
  *)
    echo "ensure_venv: kind = $KIND: allowed interop, cq, b3d" >&2
    exit 2
    ;;
esac
VENV="${BEVELFORGE_VENV:-$REPO/target/$DIR}"
PY="$VENV/bin/python"

imports_ok() {
  [ -x "$PY" ] && "$PY" -c "$IMPORTS" >/dev/null 2>&1
}

if ! imports_ok; then
  start=$SECONDS
  if [ ! -x "$PY" ]; then
    echo "ensure_venv: creating venv at $VENV" >&2
    python3 -m venv "$VENV"
  fi
  echo "ensure_venv: installing ${REQUIREMENTS[*]}" >&2
  "$PY" -m pip install --quiet --disable-pip-version-check "${REQUIREMENTS[@]}" >&2
  if ! imports_ok; then
    echo "ensure_venv: '$IMPORTS' still fails from $PY" >&2
    exit 1
  fi
  echo "ensure_venv: $KIND venv ready in $((SECONDS - start)) s" >&2
fi

echo "$PY"
