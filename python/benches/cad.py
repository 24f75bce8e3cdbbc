"""Times Member.to_ocp() on the 35:35 miter pair (per member, split into
the STEP text and OpenCascade's read), a pickle round trip of a Pair, and
`pip install` of the built wheel into a fresh venv.

    tools/python_test.sh                       # builds the wheel, installs it
    target/cq-venv/bin/python python/benches/cad.py
    target/b3d-venv/bin/python python/benches/cad.py
"""

from __future__ import annotations

import glob
import pickle
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import bevelforge
from bevelforge import _cad

REPO = Path(__file__).resolve().parents[2]
RUNS = 5


def median_ms(work, runs: int = RUNS) -> str:
    times = []
    for _ in range(runs):
        t = time.perf_counter()
        work()
        times.append(time.perf_counter() - t)
    return f"median {statistics.median(times) * 1e3:.0f} ms (min {min(times) * 1e3:.0f}) over {runs}"


import OCP  # noqa: E402

pair = bevelforge.Pair.from_file(REPO / "templates" / "seed000_miter_35x35.toml")
print(f"OCP {getattr(OCP, '__version__', '?')}, Python {sys.version.split()[0]}")
for member in (pair.pinion, pair.gear):
    text = member.step()
    print(f"{member.name}.to_ocp(): {median_ms(member.to_ocp)}")
    print(f"  of which the STEP text: {median_ms(member.step)}; "
          f"OpenCascade's read: {median_ms(lambda: _cad.read_step(text, 'x.step'))}")
print(f"pickle round trip (dumps + loads, which rebuilds): "
      f"{median_ms(lambda: pickle.loads(pickle.dumps(pair)))}; "
      f"{len(pickle.dumps(pair))} bytes")
wheels = sorted(glob.glob(str(REPO / "target" / "wheels" / "bevelforge-*.whl")))
if wheels:
    with tempfile.TemporaryDirectory() as venv:
        subprocess.run([sys.executable, "-m", "venv", "--without-pip", venv], check=True)
        t = time.perf_counter()
        subprocess.run([sys.executable, "-m", "pip", "--python", f"{venv}/bin/python",
                        "install", "--quiet", "--no-deps", "--disable-pip-version-check",
                        wheels[-1]], check=True)
        print(f"pip install {Path(wheels[-1]).name} (no deps) into a fresh venv: "
              f"{time.perf_counter() - t:.1f} s")
