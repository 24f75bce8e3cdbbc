"""OpenCascade, CadQuery and build123d: run in both venvs of
tools/python_test.sh (cadquery 2.8 with OCP 7.9, build123d 0.13 with OCP
8.0); a test whose library is missing from the venv is skipped there.
OpenCascade is the reader of record: the volumes, distances and transforms
asserted are what it reads and measures."""

from __future__ import annotations

import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
import pytest

import bevelforge

OCP = pytest.importorskip("OCP")
from OCP.BRepAlgoAPI import BRepAlgoAPI_Common  # noqa: E402
from OCP.BRepCheck import BRepCheck_Analyzer  # noqa: E402
from OCP.BRepExtrema import BRepExtrema_DistShapeShape  # noqa: E402
from OCP.BRepGProp import BRepGProp  # noqa: E402
from OCP.GProp import GProp_GProps  # noqa: E402
from OCP.IFSelect import IFSelect_RetDone  # noqa: E402
from OCP.STEPControl import STEPControl_Reader  # noqa: E402
from OCP.TopAbs import TopAbs_SOLID  # noqa: E402
from OCP.TopExp import TopExp_Explorer  # noqa: E402

REPO = Path(__file__).resolve().parents[2]
EXAMPLES = REPO / "python" / "examples"
SMALL = dict(teeth=(14, 28), module=3.0, face_width=12.0)


def volume(shape) -> float:
    props = GProp_GProps()
    BRepGProp.VolumeProperties_s(shape, props, 1e-10, False)
    return props.Mass()


def area(shape) -> float:
    props = GProp_GProps()
    BRepGProp.SurfaceProperties_s(shape, props, 1e-10, False)
    return props.Mass()


def solids(shape) -> list:
    out = []
    explorer = TopExp_Explorer(shape, TopAbs_SOLID)
    while explorer.More():
        out.append(explorer.Current())
        explorer.Next()
    return out


def matrix_of(trsf) -> np.ndarray:
    m = np.eye(4)
    for i in range(3):
        for j in range(4):
            m[i, j] = trsf.Value(i + 1, j + 1)
    return m


@pytest.fixture(scope="module")
def small():
    return bevelforge.Pair(**SMALL)


def test_to_ocp_is_a_valid_solid_of_the_exact_volume_without_a_file(monkeypatch):
    """On the 35:35 miter pair: one valid TopoDS_Solid (BRepCheck) whose
    volume is the exact one within area x fit bound, read from memory."""
    def no_files(*args, **kwargs):
        raise AssertionError("to_ocp() made a temporary file")

    monkeypatch.setattr(tempfile, "mkstemp", no_files)
    monkeypatch.setattr(tempfile, "NamedTemporaryFile", no_files)
    pair = bevelforge.Pair.from_file(REPO / "templates" / "seed000_miter_35x35.toml")
    for member, rep in zip((pair.pinion, pair.gear), pair.report["members"]):
        shape = member.to_ocp()
        assert type(shape).__name__ == "TopoDS_Solid"
        assert BRepCheck_Analyzer(shape).IsValid()
        assert len(solids(shape)) == 1
        # The solid's faces are fits within `max_deviation` of the exact ones,
        # so its volume is the exact volume within area x max_deviation.
        bound = area(shape) * rep["fit"]["max_deviation"]
        exact = member.mass_properties["volume"]
        assert abs(volume(shape) - exact) <= bound, (volume(shape), exact, bound)


def test_placement_is_pair_steps_assembly_transform(small):
    """pair.step read by OpenCascade: the gear component's location is
    Pair.gear_placement to 1e-9, and the pinion's the identity."""
    reader = STEPControl_Reader()
    text = small.assembly_step().encode("ascii")
    import io

    assert reader.ReadStream("pair.step", io.BytesIO(text)) == IFSelect_RetDone
    reader.TransferRoots()
    placed = solids(reader.OneShape())
    assert len(placed) == 2
    found = [matrix_of(s.Location().Transformation()) for s in placed]
    # the one that is not the identity is the gear
    gear = [m for m in found if not np.allclose(m, np.eye(4), atol=1e-12)]
    assert len(gear) == 1
    np.testing.assert_allclose(gear[0], small.gear_placement, rtol=0, atol=1e-9)
    np.testing.assert_array_equal(small.pinion.placement, np.eye(4))
    np.testing.assert_array_equal(small.gear.placement, small.gear_placement)
    # a rotation: orthonormal, det 1; the gear axis at the shaft angle from the pinion's
    r = small.gear_placement[:3, :3]
    np.testing.assert_allclose(r @ r.T, np.eye(3), atol=1e-12)
    assert np.linalg.det(r) == pytest.approx(1.0, abs=1e-12)
    assert r[:, 2] @ np.array([0.0, 0.0, 1.0]) == pytest.approx(0.0, abs=1e-12)  # 90 deg


def _touch(pinion, gear) -> tuple:
    dist = BRepExtrema_DistShapeShape(pinion, gear)
    assert dist.IsDone()
    common = BRepAlgoAPI_Common(pinion, gear)
    return dist.Value(), volume(common.Shape())


def test_cadquery_assembly_meshes(small):
    cq = pytest.importorskip("cadquery")
    assembly = small.to_cadquery()
    assert isinstance(assembly, cq.Assembly) and assembly.name == small.name
    assert set(assembly.objects) >= {"pinion", "gear"}
    gear = assembly.objects["gear"]
    np.testing.assert_allclose(matrix_of(gear.loc.wrapped.Transformation()),
                               small.gear_placement, rtol=0, atol=1e-9)
    assert gear.color.toTuple()[:3] == pytest.approx((0.75, 0.75, 0.75))
    pinion = assembly.objects["pinion"].obj.wrapped
    placed = gear.obj.wrapped.Moved(gear.loc.wrapped)
    distance, common = _touch(pinion, placed)
    assert distance < 1e-6  # zero backlash: the flanks touch
    assert common == pytest.approx(0.0, abs=1e-6)


def test_build123d_compound_meshes(small):
    bd = pytest.importorskip("build123d")
    compound = small.to_build123d()
    assert isinstance(compound, bd.Compound) and compound.label == small.name
    by_label = {c.label: c for c in compound.children}
    assert set(by_label) == {"pinion", "gear"}
    np.testing.assert_allclose(matrix_of(by_label["gear"].location.wrapped.Transformation()),
                               small.gear_placement, rtol=0, atol=1e-9)
    distance, common = _touch(by_label["pinion"].wrapped, by_label["gear"].wrapped)
    assert distance < 1e-6
    assert common == pytest.approx(0.0, abs=1e-6)


def test_placed_to_ocp_moves_the_gear(small):
    placed = small.gear.to_ocp(placed=True)
    np.testing.assert_allclose(matrix_of(placed.Location().Transformation()),
                               small.gear_placement, rtol=0, atol=1e-12)


@pytest.mark.parametrize("example,library", [
    ("cadquery_assembly.py", "cadquery"), ("build123d_assembly.py", "build123d"),
])
def test_examples_run(example, library, tmp_path):
    pytest.importorskip(library)
    out = subprocess.run([sys.executable, str(EXAMPLES / example)], cwd=tmp_path,
                         capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stderr
    assert (tmp_path / "gear_on_shaft.step").stat().st_size > 0
    assert (tmp_path / "pair_assembly.step").stat().st_size > 0
    assert "valid True" in out.stdout


def test_missing_library_is_named(monkeypatch, small):
    monkeypatch.setitem(sys.modules, "cadquery", None)
    monkeypatch.setitem(sys.modules, "build123d", None)
    with pytest.raises(ImportError, match="pip install cadquery"):
        small.to_cadquery()
    with pytest.raises(ImportError, match="pip install build123d"):
        small.to_build123d()
