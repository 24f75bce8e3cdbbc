#!/usr/bin/env bash
# Builds the Python package's wheel: one abi3 wheel (CPython >= 3.9, this
# platform) into target/wheels/, with maturin in release mode, sharing
# target/ with cargo (so a tree already built by cargo compiles only the
# extension). Prints the wheel's path as the last line of stdout.
#
#   tools/build_wheel.sh                       # maturin from the cq venv
#   PYTHON=/path/to/python tools/build_wheel.sh
#   pip install target/wheels/bevelforge-*.whl # seconds: nothing is compiled
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$REPO"
PY="${PYTHON:-$(tools/ensure_venv.sh cq | tail -n 1)}"
rm -rf target/wheels
start=$SECONDS
"$PY" -m maturin build --release --locked --quiet -m python/Cargo.toml -o target/wheels \
  --interpreter "$PY" >&2
echo "build_wheel: built in $((SECONDS - start)) s" >&2
ls target/wheels/bevelforge-*-abi3-*.whl | tail -n 1
