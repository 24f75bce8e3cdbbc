#!/usr/bin/env bash
# Builds the book (docs/, mdBook) into target/book and checks its links.
# mdBook is installed into target/mdbook with cargo when it is not on PATH
# (Debian has no package for it).
#
#   tools/book.sh
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
python3 tools/check_links.py
MDBOOK="$(command -v mdbook || true)"
if [ -z "$MDBOOK" ]; then
    MDBOOK=target/mdbook/bin/mdbook
    if [ ! -x "$MDBOOK" ]; then
        echo "book: installing mdbook into target/mdbook" >&2
        cargo install mdbook --locked --version "^0.4" --root target/mdbook >&2
    fi
fi
"$MDBOOK" build docs
