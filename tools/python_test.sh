#!/usr/bin/env bash
# The Python package's tests (python/tests, pytest), in two venvs because
# cadquery 2.8 needs OCP 7.9 and build123d 0.13 pulls OCP 8.0:
#   target/cq-venv   cadquery 2.8.0 (cadquery-ocp 7.9): every test
#   target/b3d-venv  build123d 0.13.0 (cadquery-ocp 8.0): the OpenCascade,
#                    build123d and typing tests (test_cad.py, test_typing.py)
# Both venvs are made from PyPI on first use (tools/ensure_venv.sh; about
# 12 minutes, both made at once, on a loaded 2-core machine). One abi3 wheel is built
# (tools/build_wheel.sh) and installed into both.
#
#   tools/python_test.sh            # called by tools/test.sh
#   tools/python_test.sh -k pickle  # extra arguments go to both pytest runs
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$REPO"
# The two venvs are made side by side (pip is mostly waiting on downloads).
LOGS="$(mktemp -d)"
trap 'rm -rf "$LOGS"' EXIT
tools/ensure_venv.sh cq >"$LOGS/cq" &
cq_pid=$!
tools/ensure_venv.sh b3d >"$LOGS/b3d" &
b3d_pid=$!
wait "$cq_pid"
wait "$b3d_pid"
CQ="$(tail -n 1 "$LOGS/cq")"
B3D="$(tail -n 1 "$LOGS/b3d")"
WHEEL="$(PYTHON="$CQ" tools/build_wheel.sh | tail -n 1)"
for PY in "$CQ" "$B3D"; do
  start=$SECONDS
  "$PY" -m pip install --quiet --disable-pip-version-check --force-reinstall --no-deps "$WHEEL" >&2
  echo "python_test: installed $WHEEL into $PY in $((SECONDS - start)) s" >&2
done
cargo build --release --locked --bin bevelforge >&2
export BEVELFORGE_BIN="$REPO/target/release/bevelforge"
echo "python_test: cadquery venv (every test)" >&2
"$CQ" -m pytest -q -p no:cacheprovider python/tests "$@"
echo "python_test: build123d venv (OpenCascade, build123d and typing tests)" >&2
"$B3D" -m pytest -q -p no:cacheprovider python/tests/test_cad.py python/tests/test_typing.py "$@"
