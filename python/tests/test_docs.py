"""Every Python code block of the Python documentation runs as written (in
a fresh folder that sees the clone's templates/, one interpreter per page so a block may use the names an
earlier block made), and the package's doctests pass."""

from __future__ import annotations

import doctest
import re
import subprocess
import sys
from pathlib import Path

import pytest

import bevelforge

REPO = Path(__file__).resolve().parents[2]
BOOK_PAGE = REPO / "docs" / "src" / "guide" / "python.md"
FENCE = re.compile(r"^```python\n(.*?)^```", re.S | re.M)


def python_docs() -> str:
    """The Python page of the book, or the README's Python section where
    the book has none."""
    if BOOK_PAGE.exists():
        return BOOK_PAGE.read_text()
    readme = (REPO / "README.md").read_text()
    start = readme.index("\n## Python\n")
    end = readme.find("\n## ", start + 1)
    return readme[start:end if end > 0 else None]


def test_the_docs_have_python_blocks():
    assert len(FENCE.findall(python_docs())) >= 2


def test_every_python_block_runs(tmp_path):
    blocks = FENCE.findall(python_docs())
    if any("import cadquery" in b for b in blocks):
        pytest.importorskip("cadquery")
    program = "\n\n".join(f"# --- block {i + 1}\n{b}" for i, b in enumerate(blocks))
    (tmp_path / "blocks.py").write_text(program)
    (tmp_path / "templates").symlink_to(REPO / "templates")  # paths as from the clone
    out = subprocess.run([sys.executable, "blocks.py"], cwd=tmp_path, capture_output=True,
                         text=True, timeout=900)
    assert out.returncode == 0, out.stderr[-3000:]


def test_the_package_doctests_pass():
    failures, tried = doctest.testmod(bevelforge, verbose=False)
    assert tried >= 3 and failures == 0
