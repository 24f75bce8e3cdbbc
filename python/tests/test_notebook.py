"""Notebook and script use: display, pickle and process pools, progress,
batch names, and the refusals of issue 23 item 15 in Python's words."""

from __future__ import annotations

import copy
import math
import multiprocessing
import pickle
import threading
import time
import _thread
import xml.etree.ElementTree as ET
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import pytest

import bevelforge

REPO = Path(__file__).resolve().parents[2]
TEMPLATES = REPO / "templates"
SMALL = dict(teeth=(14, 28), module=3.0, face_width=12.0)
SVG = "{http://www.w3.org/2000/svg}svg"


def outputs(pair: bevelforge.Pair) -> tuple:
    """Every output of a pair, as bytes."""
    return (pair.pinion.step(), pair.gear.step(), pair.assembly_step(), pair.pinion.stl(),
            pair.gear.stl(), pair._native.report_json())


def test_public_names_only():
    assert sorted(bevelforge.__all__) == sorted(
        ["FORMATS", "InputError", "Member", "Mesh", "Pair", "SimulationStopped",
         "__version__", "batch", "keys"])
    public = {n for n in dir(bevelforge) if not n.startswith("_")}
    assert public == set(bevelforge.__all__) - {"__version__"}, public


def test_svg_and_html_views():
    pair = bevelforge.Pair(**SMALL)
    svg = pair._repr_svg_()
    root = ET.fromstring(svg)  # well-formed XML
    assert root.tag == SVG
    inner = root.findall(SVG)
    assert len(inner) == 2  # pinion and gear, each its generate drawing
    assert pair.gear._repr_svg_() == pair.gear.drawing()
    ET.fromstring(pair.pinion.drawing())
    page = pair._repr_html_()
    assert "14 : 28" in page and "<svg" in page and pair.name in page
    # the pitch angle shown is arctan(z1/z2) for a 90 deg pair
    assert f"{math.degrees(math.atan(14 / 28)):.4g} deg" in page
    mesh = pair.gear.mesh()
    assert repr(mesh).startswith(f"<bevelforge.Mesh {len(mesh.vertices)} vertices, "
                                 f"{len(mesh.faces)} triangles")


def test_pickle_round_trips_byte_identical_outputs():
    pair = bevelforge.Pair.from_file(TEMPLATES / "seed002_12x12_120deg.toml")
    data = pickle.dumps(pair)
    assert len(data) < 4 * len(pair.toml) + 200  # the parameter text, not the solids
    again = pickle.loads(data)
    assert again.toml == pair.toml
    assert outputs(again) == outputs(pair)
    assert pickle.loads(pickle.dumps(pair.gear)).step() == pair.gear.step()
    assert outputs(copy.deepcopy(pair)) == outputs(pair)
    assert copy.copy(pair).name == pair.name


def _build(pair: bevelforge.Pair) -> tuple:
    return outputs(pair)


def test_process_pool_over_four_pairs_equals_serial():
    pairs = [bevelforge.Pair(teeth=(z, 2 * z), module=2.0, face_width=8.0, name=f"z{z}")
             for z in (14, 15, 16, 17)]
    serial = [outputs(p) for p in pairs]
    # spawn: a forked child inherits rayon's pool without its threads and
    # hangs on the first parallel build (forkserver works too).
    with ProcessPoolExecutor(max_workers=2, mp_context=multiprocessing.get_context("spawn")) as pool:
        parallel = list(pool.map(_build, pairs))
    assert parallel == serial


def test_batch_names_rows_without_a_name_and_reports_progress():
    rows = [dict(SMALL), dict(SMALL, name="mine"), dict(SMALL, face_width=500.0), dict(SMALL)]
    seen = []
    got = list(bevelforge.batch(rows, chunk=2, progress=lambda d, t: seen.append((d, t))))
    assert [type(g).__name__ for g in got] == ["Pair", "Pair", "InputError", "Pair"]
    assert [g.name for g in got if isinstance(g, bevelforge.Pair)] == [
        "row_0001", "mine", "row_0004"]
    assert [g.default_name for g in got if isinstance(g, bevelforge.Pair)] == [True, False, True]
    assert seen == [(1, 4), (2, 4), (3, 4), (4, 4)]


def test_batch_text_rows_without_a_name_are_named_too():
    text = "[pair]\nteeth_pinion = 14\nteeth_gear = 28\nmodule = 3.0\nface_width = 12.0\n"
    got = list(bevelforge.batch([text, text]))
    assert [g.name for g in got] == ["row_0001", "row_0002"]


def test_batch_yields_a_bad_row_type_as_an_error():
    got = list(bevelforge.batch([None, dict(SMALL), 5]))  # type: ignore[list-item]
    assert isinstance(got[0], bevelforge.InputError) and got[0].key == "row"
    assert "row 1 = NoneType" in got[0].message
    assert isinstance(got[1], bevelforge.Pair)
    assert isinstance(got[2], bevelforge.InputError) and "row 3 = int" in got[2].message


def test_tqdm_bar_when_asked():
    pytest.importorskip("tqdm")
    got = list(bevelforge.batch([dict(SMALL)], tqdm=True))
    assert got[0].name == "row_0001"


@pytest.mark.parametrize("word,value", [
    ("module", math.nan), ("face_width", math.inf), ("pinion_bore", -math.inf),
])
def test_nan_and_infinity_are_refused_naming_the_keyword(word, value):
    kw = dict(SMALL)
    kw[word] = value
    with pytest.raises(bevelforge.InputError) as caught:
        bevelforge.Pair(**kw)
    assert caught.value.key == word
    assert caught.value.message == f"{word} = {value!r}: allowed a finite number"


def test_nan_in_an_analysis_keyword_is_refused_naming_it():
    pair = bevelforge.Pair(**SMALL)
    with pytest.raises(bevelforge.InputError) as caught:
        pair.check(offset=math.nan)
    assert caught.value.key == "offset"


def test_formats_take_a_string_or_a_list(tmp_path):
    pair = bevelforge.Pair(**SMALL)
    one = pair.write(tmp_path / "a", formats="report")
    assert [p.name for p in one] == ["report.json"]
    two = pair.write(tmp_path / "b", formats="report,drawing")
    assert sorted(p.name for p in two) == ["gear.svg", "pinion.svg", "report.json"]
    with pytest.raises(bevelforge.InputError) as caught:
        pair.write(tmp_path / "c", formats=["report", "pdf"])
    assert caught.value.key == "formats" and caught.value.value == "pdf"


def test_check_names_keywords_not_flags():
    pair = bevelforge.Pair(**SMALL)
    with pytest.raises(bevelforge.InputError) as caught:
        pair.check(rows=100)
    assert caught.value.key == "rows"
    assert caught.value.message == "rows = 100: allowed 2 to 41"
    with pytest.raises(bevelforge.InputError) as caught:
        pair.ltca(positions=0)
    assert caught.value.key == "positions" and "--" not in caught.value.message


def test_a_refused_combination_names_its_first_key():
    with pytest.raises(bevelforge.InputError) as caught:
        bevelforge.Pair(**SMALL, gear_keyway_width=6.0)  # no depth: give both or neither
    assert caught.value.key == "gear.keyway_width"
    assert caught.value.message.startswith("gear.keyway_width, gear.keyway_depth: ")
    assert "give both or neither" in caught.value.allowed


def test_a_refused_design_names_the_first_key_of_its_message():
    e = bevelforge.InputError("", "", "", "pinion.bore = 99 mm leaves no rim; ...")
    assert bevelforge._keywords.named(e).key == "pinion.bore"


def test_ctrl_c_lands_within_half_a_second():
    pair = bevelforge.Pair.from_file(TEMPLATES / "seed001_17x35.toml")
    timer = threading.Timer(0.3, _thread.interrupt_main)
    start = time.perf_counter()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        pair.check(step_deg=0.01, range_deg=200.0)  # 20000 steps, some 2 s of work
    late = time.perf_counter() - start - 0.3
    assert late < 0.5, late
