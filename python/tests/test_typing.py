"""Types: the extension's stub checked against the built module (stubtest),
the package and the examples clean under ``mypy --strict``."""

from __future__ import annotations

import importlib.util
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
CONFIG = REPO / "python" / "mypy.ini"

pytest.importorskip("mypy")


def mypy(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "mypy", "--config-file", str(CONFIG), *args],
                          capture_output=True, text=True, cwd=REPO / "python")


def test_stubtest_finds_the_stub_equal_to_the_module():
    out = subprocess.run([sys.executable, "-m", "mypy.stubtest", "bevelforge",
                          "--mypy-config-file", str(CONFIG)],
                         capture_output=True, text=True, cwd=REPO / "python" / "tests")
    assert out.returncode == 0, out.stdout + out.stderr


def test_the_package_is_strict_clean():
    import bevelforge

    out = mypy("--strict", "-p", "bevelforge")
    assert out.returncode == 0, out.stdout + out.stderr
    assert Path(bevelforge.__file__).parent.joinpath("py.typed").exists()


@pytest.mark.parametrize("example,library", [
    ("cadquery_assembly.py", "cadquery"),
    ("build123d_assembly.py", "build123d"),
    ("numpy_trimesh.py", "trimesh"),
])
def test_examples_are_strict_clean(example, library):
    if importlib.util.find_spec(library) is None:
        pytest.skip(f"{library} is not in this venv")
    out = mypy("--strict", str(REPO / "python" / "examples" / example))
    assert out.returncode == 0, out.stdout + out.stderr
