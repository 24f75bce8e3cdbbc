#!/usr/bin/env bash
# Every test of bevelforge, from a fresh clone: cargo fetches the crates, and
# the OpenCascade interop test (tests/interop.rs) creates its Python venv
# (cadquery-ocp, trimesh) through tools/ensure_venv.sh on first use; then the
# Python package's wheel is built and its pytest suite runs in two venvs of
# its own (cadquery 2.8, build123d 0.13; tools/python_test.sh).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
# The FE tests (tests/fe.rs) run CalculiX; CI (Debian, root) installs it
# when missing, so the README's two commands stay two.
if ! command -v ccx >/dev/null 2>&1 && [ "$(id -u)" = 0 ]; then
    (apt-get update && apt-get install -y calculix-ccx) >/dev/null
fi
cargo test --release --locked "$@"
tools/python_test.sh
