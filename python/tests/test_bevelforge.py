"""The Python package against the command line (the same library, so the
same bytes), OpenCascade (the reader of record) and trimesh.

Run by tools/python_test.sh (from tools/test.sh): BEVELFORGE_BIN names the
release binary built from the same tree.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

import bevelforge
from bevelforge._keywords import nested, text_of

REPO = Path(__file__).resolve().parents[2]
TEMPLATES = REPO / "templates"
BIN = os.environ.get("BEVELFORGE_BIN", str(REPO / "target" / "release" / "bevelforge"))

# The templates a plain `generate` builds (the others hold [sweep] or analyses
# only and still build; the as-stated one is refused without --trust stated).
BUILDS = [
    "seed001_17x35.toml",
    "seed000_miter_35x35.toml",
    "gleason_20x40.toml",
    "seed002_12x12_120deg.toml",
]


def cli(*args: str, cwd: Path = REPO) -> subprocess.CompletedProcess:
    return subprocess.run([BIN, *args], cwd=cwd, capture_output=True, text=True)


def flatten(table: dict, prefix: str = "") -> dict:
    out = {}
    for k, v in table.items():
        dotted = f"{prefix}{k}"
        if isinstance(v, dict):
            out.update(flatten(v, dotted + "."))
        else:
            out[dotted] = v
    return out


def keywords_of(table: dict) -> dict:
    """A parameter file's table written as Pair keywords: [pair] keys bare,
    the others as section_key."""
    kw = {}
    for dotted, v in flatten(table).items():
        if "." not in dotted:
            kw[dotted] = v
        elif dotted.startswith("pair."):
            kw[dotted[5:]] = v
        else:
            kw[dotted.replace(".", "_", 1)] = v
    return kw


def test_every_key_has_a_keyword_that_lands_on_it():
    """Each key of `bevelforge keys` given as a keyword lands on that key of
    the file (the table the CLI reads), in both the flat and nested forms."""
    for doc in bevelforge.keys():
        dotted = doc["key"]
        path = dotted.split(".")
        value = 1.5  # the mapping does not look at the value
        if len(path) == 1:
            flat = {dotted: value}
        elif path[0] == "pair":
            flat = {path[1]: value}
        else:
            flat = {f"{path[0]}_{path[1]}": value}
        want: dict = {}
        node = want
        for p in path[:-1]:
            node = node.setdefault(p, {})
        node[path[-1]] = value
        assert nested(flat) == want, dotted
        if len(path) == 2 and path[0] != "pair":
            assert nested({path[0]: {path[1]: value}}) == want, dotted


def test_the_keys_are_those_of_the_cli():
    out = cli("keys", "--json")
    assert out.returncode == 0, out.stderr
    assert bevelforge.keys() == json.loads(out.stdout)


@pytest.mark.parametrize("template", BUILDS)
def test_keywords_build_the_same_pair_as_the_file(template, tmp_path):
    """A template given as keywords: report.json and explain --json equal
    the CLI's bytes for the file."""
    table = tomllib.loads((TEMPLATES / template).read_text())
    pair = bevelforge.Pair(**keywords_of(table))
    out = cli("generate", str(TEMPLATES / template), "--out", str(tmp_path))
    assert out.returncode == 0, out.stderr
    folder = tmp_path / table["name"]
    assert pair._native.report_json() == (folder / "report.json").read_text()
    explain = cli("explain", str(TEMPLATES / template), "--json")
    assert pair._native.design_json() == explain.stdout
    assert pair.design == json.loads(explain.stdout)
    # and the files themselves, byte for byte
    assert pair.pinion.step() == (folder / "pinion.step").read_text()
    assert pair.gear.stl() == (folder / "gear.stl").read_bytes()
    assert pair.assembly_step() == (folder / "pair.step").read_text()


def test_from_file_and_write_match_generate(tmp_path):
    path = TEMPLATES / "seed001_17x35.toml"
    pair = bevelforge.Pair.from_file(path)
    written = pair.write(tmp_path / "py")
    out = cli("generate", str(path), "--out", str(tmp_path / "cli"))
    assert out.returncode == 0, out.stderr
    cli_dir = tmp_path / "cli" / pair.name
    assert sorted(p.name for p in written) == sorted(p.name for p in cli_dir.iterdir())
    for p in written:
        assert p.read_bytes() == (cli_dir / p.name).read_bytes(), p.name


def test_stress_equals_the_cli():
    path = TEMPLATES / "seed000_miter_stress.toml"
    pair = bevelforge.Pair.from_file(path)
    out = cli("stress", str(path), "--json")
    assert out.returncode == 0, out.stderr
    assert pair.stress() == json.loads(out.stdout)


def test_stress_keywords_replace_the_load():
    """torque_pinion doubled: ISO sigma_H0 grows as sqrt(2) (ISO 10300-2,
    sigma_H0 proportional to sqrt(Fmt)), a law from outside the code."""
    pair = bevelforge.Pair.from_file(TEMPLATES / "seed000_miter_stress.toml")
    base = pair.stress()
    torque = base["load"]["torque_gear_nm"]
    doubled = pair.stress(torque_gear=2 * torque)
    assert doubled["load"]["torque_gear_nm"] == 2 * torque
    h0 = base["iso10300"]["sigma_h0_mpa"]
    h0_doubled = doubled["iso10300"]["sigma_h0_mpa"]
    assert h0_doubled / h0 == pytest.approx(2**0.5, rel=1e-9)


BAD = [
    # (keywords, key, message as the CLI prints it after "error: ")
    (dict(module=-3.0), "pair.module", "pair.module = -3.0 mm: allowed 0.05 to 100 mm"),
    (dict(pressure_angle=50), "pair.pressure_angle", None),
    (dict(pinion_bore=-1), "pinion.bore", None),
]


@pytest.mark.parametrize("change,key,message", BAD)
def test_input_error_carries_the_cli_message(change, key, message, tmp_path):
    base = dict(teeth=(17, 35), module=3.0, pressure_angle=25, face_width=12.0)
    base.update(change)
    with pytest.raises(bevelforge.InputError) as caught:
        bevelforge.Pair(**base)
    e = caught.value
    assert isinstance(e, ValueError)
    assert e.key == key
    assert e.value and e.allowed
    # the same file through the CLI: exit 2 and the same text
    text = text_of(base)
    f = tmp_path / "bad.toml"
    f.write_text(text)
    out = cli("generate", str(f), "--out", str(tmp_path / "o"))
    assert out.returncode == 2
    assert out.stderr.strip() == f"error: {e.message}"
    if message is not None:
        assert e.message == message


def test_unknown_keyword_is_named_with_a_suggestion():
    with pytest.raises(bevelforge.InputError) as caught:
        bevelforge.Pair(teeth=(17, 35), module=3.0, face_width=12.0, pinon_bore=12)
    assert caught.value.key == "pinon_bore"
    assert "pinion_bore" in caught.value.message


def test_a_refused_design_is_an_input_error_with_the_cli_text(tmp_path):
    # 5:5 teeth at 14.5 deg undercut: refused by the design, not one key
    kw = dict(teeth=(5, 5), module=3.0, pressure_angle=14.5, face_width=5.0)
    with pytest.raises(bevelforge.InputError) as caught:
        bevelforge.Pair(**kw)
    f = tmp_path / "p.toml"
    f.write_text(text_of(kw))
    out = cli("generate", str(f), "--out", str(tmp_path / "o"))
    assert out.returncode == 2
    assert out.stderr.strip() == f"error: {caught.value.message}"


def test_mesh_is_watertight_and_is_the_stl():
    trimesh = pytest.importorskip("trimesh")
    pair = bevelforge.Pair.from_file(TEMPLATES / "seed000_miter_35x35.toml")
    report = pair.report
    for member, rep in zip((pair.pinion, pair.gear), report["members"]):
        mesh = member.mesh()
        assert mesh.vertices.dtype.name == "float64" and mesh.vertices.shape[1] == 3
        assert mesh.faces.dtype.name == "uint32" and mesh.faces.shape[1] == 3
        tm = trimesh.Trimesh(mesh.vertices, mesh.faces, process=False)
        assert tm.is_watertight and tm.is_winding_consistent
        assert len(mesh.faces) == rep["stl_triangles"]
        # the STL read by trimesh has the same triangles
        import io

        stl = trimesh.load(io.BytesIO(member.stl()), file_type="stl")
        assert len(stl.faces) == len(mesh.faces)
        assert stl.volume == pytest.approx(tm.volume, rel=1e-6)  # STL stores float32


def test_batch_yields_every_row_in_order():
    rows = [
        dict(teeth=(20, 40), module=3.0, face_width=20.0, name="a"),
        dict(teeth=(20, 40), module=3.0, face_width=200.0, name="b"),  # beyond the cone
        dict(teeth=(17, 35), module=3.0, face_width=12.0, nonsense=1),
        (TEMPLATES / "seed002_12x12_120deg.toml").read_text(),
    ]
    got = list(bevelforge.batch(rows, chunk=2))
    assert [type(g).__name__ for g in got] == ["Pair", "InputError", "InputError", "Pair"]
    assert got[0].name == "a" and got[3].name == "seed002_12x12_120deg"
    single = bevelforge.Pair(**rows[0])
    assert got[0]._native.report_json() == single._native.report_json()


def test_import_is_light():
    """numpy is not imported until a mesh is asked for."""
    code = "import sys, bevelforge; print('numpy' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "False"


def test_check_equals_the_cli(tmp_path):
    path = TEMPLATES / "seed001_17x35.toml"
    pair = bevelforge.Pair.from_file(path)
    got = pair.check(range_deg=30, offset=0.02)
    out = cli("check", str(path), "--range-deg", "30", "--offset", "0.02", "--out", str(tmp_path))
    assert out.returncode == 0, out.stderr
    folder = tmp_path / pair.name / "check"
    want = json.loads((folder / "check.json").read_text())
    tables = got.pop("tables")
    steps, contact = tables["steps"], tables["contact"]
    assert got == want
    import numpy as np

    table = np.loadtxt(folder / "steps.csv", delimiter=",", skiprows=1, ndmin=2)
    assert np.array_equal(steps["transmission_error_rad"], table[:, 1])
    table = np.loadtxt(folder / "contact.csv", delimiter=",", skiprows=1, ndmin=2)
    assert np.array_equal(contact["distance_mm"], table[:, 3])


def test_ltca_equals_the_cli(tmp_path):
    path = TEMPLATES / "seed000_miter_stress.toml"
    pair = bevelforge.Pair.from_file(path)
    got = pair.ltca(positions=3, grid=(20, 10))
    out = cli("ltca", str(path), "--positions", "3", "--grid", "20x10", "--out", str(tmp_path))
    assert out.returncode == 0, out.stderr
    folder = tmp_path / pair.name / "ltca"
    tables = got.pop("tables")
    positions, pressure = tables["positions"], tables["pressure"]
    assert got == json.loads((folder / "ltca.json").read_text())
    assert sorted(set(positions["position"])) == [0, 1, 2]
    assert pressure["pressure_mpa"].max() == pytest.approx(got["summary"]["max_pressure_mpa"], rel=1e-6)


def test_check_refuses_a_bad_step_naming_the_keyword():
    pair = bevelforge.Pair.from_file(TEMPLATES / "seed001_17x35.toml")
    with pytest.raises(bevelforge.InputError) as caught:
        pair.check(step_deg=-0.1)
    assert caught.value.key == "step_deg"
    assert caught.value.message.startswith("step_deg = -0.1 deg: allowed")


def _simulate_cli(tmp_path, path, *args):
    out = cli("simulate", str(path), *args, "--out", str(tmp_path))
    return out, tmp_path


def test_lumped_simulation_equals_the_cli(tmp_path):
    import numpy as np

    text = (TEMPLATES / "seed002_lumped.toml").read_text().replace("duration = 1.0", "duration = 0.2")
    f = tmp_path / "short.toml"
    f.write_text(text)
    pair = bevelforge.Pair.from_toml(text)
    got = pair.simulate()
    out, _ = _simulate_cli(tmp_path / "o", f)
    assert out.returncode == 0, out.stderr
    folder = tmp_path / "o" / pair.name / "simulate"
    tables = got.pop("tables")
    assert got == json.loads((folder / "lumped.json").read_text())
    table = np.loadtxt(folder / "lumped.csv", delimiter=",", skiprows=1, ndmin=2)
    first = next(iter(tables["lumped"]))
    assert np.array_equal(tables["lumped"][first], table[:, 0])


def test_simulation_keywords_replace_the_section_and_a_stop_keeps_the_partial_run():
    """RK4 at 5e-5 s on seed 002's lumped pair is past RK4's stability limit
    (h w = 3.4 for the 10.7 kHz mode, limit 2.8 on the imaginary axis):
    the run stops, and the partial result comes with the error."""
    text = (TEMPLATES / "seed002_lumped.toml").read_text()
    pair = bevelforge.Pair.from_toml(text)
    with pytest.raises(bevelforge.SimulationStopped) as caught:
        pair.simulate(duration=0.2, integrator="rk4", rk4_step=5e-5)
    e = caught.value
    assert isinstance(e, bevelforge.InputError)
    assert e.result["complete"] is False
    assert 0 < e.result["stopped_at_s"] < 0.2
    assert f"stopped at t = {e.result['stopped_at_s']} s" in e.message


def test_multibody_equals_the_cli_and_mounting_is_checked(tmp_path):
    path = TEMPLATES / "seed001_multibody.toml"
    pair = bevelforge.Pair.from_file(path)
    got = pair.simulate(model="multibody")
    out, _ = _simulate_cli(tmp_path, path, "--model", "multibody")
    assert out.returncode == 0, out.stderr
    got.pop("tables")
    assert got == json.loads((tmp_path / pair.name / "simulate" / "multibody.json").read_text())
    with pytest.raises(bevelforge.InputError) as caught:
        pair.simulate(offset=0.02)  # the lumped model has no mounting errors
    assert caught.value.key == "model"
