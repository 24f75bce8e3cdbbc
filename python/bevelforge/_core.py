"""Pair, Member, Mesh and batch: the package's public classes (re-exported by
``bevelforge/__init__.py``, which documents them)."""

from __future__ import annotations

import io
import json
import os
from pathlib import Path
from typing import (
    TYPE_CHECKING, Any, Callable, Dict, Iterable, Iterator, List, NamedTuple, Optional, Sequence,
    Tuple, Union,
)

from . import _cad, _native
from ._errors import InputError, SimulationStopped
from ._keywords import finite, named, nested, text_of
from ._run import Progress, Reporter, interruptible

if TYPE_CHECKING:  # numpy is imported when an array is asked for, not at import
    import numpy as np

#: The formats `Pair.write` can write (as `generate --write` names them).
FORMATS: Tuple[str, ...] = ("step", "stl", "3mf", "report", "drawing")

# The command line's flags of each call, by the keyword Python takes instead.
_CHECK_FLAGS = {
    "--step-deg": "step_deg", "--range-deg": "range_deg", "--rows": "rows", "--phase": "phase",
    "--offset": "offset", "--pinion-axial": "pinion_axial", "--gear-axial": "gear_axial",
    "--shaft-angle-error": "shaft_angle_error",
}
_LTCA_FLAGS = {
    "--positions": "positions", "--grid": "grid", "--offset": "offset",
    "--pinion-axial": "pinion_axial", "--gear-axial": "gear_axial",
    "--shaft-angle-error": "shaft_angle_error",
}
_SIMULATE_FLAGS = {
    "--sweep": "sweep", "--offset": "offset", "--pinion-axial": "pinion_axial",
    "--gear-axial": "gear_axial", "--shaft-angle-error": "shaft_angle_error",
}


def _native_call(flags: Optional[Dict[str, str]], call: Callable[..., Any], *args: Any) -> Any:
    """A native call, interruptible by Ctrl-C, its refusals in Python's words."""
    try:
        return interruptible(call, *args)
    except InputError as e:
        better = named(e, flags)
        if better is e:
            raise
        raise better from None


def _numbers(**values: Any) -> None:
    for word, value in values.items():
        finite(word, value)


def _matrix(values: Sequence[float]) -> "np.ndarray":
    import numpy as np

    return np.array(values, dtype=np.float64).reshape(4, 4)


class Mesh(NamedTuple):
    """A watertight triangle mesh of one member, in its own frame, mm."""

    #: (n, 3) float64 vertex positions, mm.
    vertices: "np.ndarray"
    #: (m, 3) uint32 vertex indices, counter-clockwise seen from outside.
    faces: "np.ndarray"

    def __repr__(self) -> str:
        lo, hi = self.vertices.min(axis=0), self.vertices.max(axis=0)
        size = " x ".join(f"{v:.1f}" for v in hi - lo)
        return f"<bevelforge.Mesh {len(self.vertices)} vertices, {len(self.faces)} triangles, {size} mm>"


class Member:
    """One member (pinion or gear) of a built :class:`Pair`, in its own frame:
    pitch-cone apex at the origin, axis +Z, body at z > 0, mm."""

    def __init__(self, pair: "Pair", index: int) -> None:
        self._pair = pair
        self._native: _native.NativePair = pair._native
        self._index = index
        #: ``"pinion"`` or ``"gear"``.
        self.name: str = self._native.member_name_of(index)
        self._ocp: Any = None

    def __repr__(self) -> str:
        return f"<bevelforge.Member {self.name} of {self._native.name}>"

    def __reduce__(self) -> Tuple[Any, ...]:
        return (getattr, (self._pair, self.name))

    @property
    def placement(self) -> "np.ndarray":
        """Where this member sits in the pair frame (the pinion's frame, the
        frame of ``pair.step``): a 4x4 homogeneous matrix, mm. The pinion's
        is the identity; the gear's is :attr:`Pair.gear_placement`."""
        import numpy as np

        if self._index == 0:
            return np.eye(4)
        return _matrix(self._native.gear_placement())

    def step(self) -> str:
        """The member's STEP file (AP214, mm) as text: the bytes of
        ``NAME/pinion.step`` / ``gear.step`` that ``generate`` writes."""
        return self._native.step(self._index)

    def stl(self, tolerance: Optional[float] = None, ascii: bool = False) -> bytes:
        """The member's STL. ``tolerance``: chordal tolerance, mm (0.0005 to 1;
        default the pair's ``output.stl_tolerance``); binary unless ``ascii``."""
        _numbers(tolerance=tolerance)
        return self._native.stl(self._index, tolerance, ascii)

    def mesh(self, tolerance: Optional[float] = None) -> Mesh:
        """The member's mesh as numpy arrays (the STL's triangles, shared
        vertices). ``tolerance`` as for :meth:`stl`."""
        import numpy as np

        _numbers(tolerance=tolerance)
        v, f = self._native.mesh_arrays(self._index, tolerance)
        vertices = np.frombuffer(v, dtype="<f8").reshape(-1, 3).copy()
        faces = np.frombuffer(f, dtype="<u4").reshape(-1, 3).copy()
        return Mesh(vertices, faces)

    @property
    def mass_properties(self) -> Dict[str, Any]:
        """``volume`` (mm^3), ``mass`` (kg), ``density`` (kg/mm^3),
        ``centroid`` (mm) and ``inertia`` (3x3, kg mm^2 about the centroid),
        from the exact faces."""
        result: Dict[str, Any] = json.loads(self._native.mass_json(self._index))
        return result

    def drawing(self) -> str:
        """The dimensioned axial-section drawing (SVG text), ``pinion.svg`` /
        ``gear.svg`` as ``generate`` writes it."""
        return self._native.drawing_svg(self._index)

    def _repr_svg_(self) -> str:
        return self.drawing()

    def to_ocp(self, placed: bool = False) -> Any:
        """The member as an OpenCascade ``TopoDS_Solid``, read from its STEP
        text in memory (no file), in its own frame, or in the pair frame
        with ``placed``. Needs OpenCascade's Python bindings (``OCP``, from
        cadquery or build123d). The first call reads the STEP text; later
        calls return new handles of the same solid (moving one in place, as
        ``Shape.move`` does, leaves the others where they are)."""
        if self._ocp is None:  # read once; each call gets its own handle
            self._ocp = _cad.read_step(self.step(), f"{self.name}.step")
        return _cad.placed(self._ocp, self.placement if placed else None)


def _unpickle(text: str, trust_stated: bool) -> "Pair":
    return Pair.from_toml(text, trust_stated)


class Pair:
    """A straight bevel gear pair, built at once: exact B-rep solids of both
    members, their meshes and mass properties, as ``bevelforge generate``.

    Args:
        teeth: (pinion, gear) tooth counts.
        module: outer transverse module, mm.
        pressure_angle: pressure angle, deg (default 20).
        face_width: face width, mm.
        shaft_angle: angle between the shafts, deg (default 90).
        name: the pair's name (its output folder).
        trust_stated: build from the ``stated_*`` values where given
            (``--trust stated``).
        **keys: any other parameter-file key (see :func:`keys`):
            ``tooth_system="gleason"``, ``pinion_bore=12``, ``gear={"bore": 25}``.

    Raises:
        InputError: a key, value or combination the command line refuses.
    """

    pinion: Member
    gear: Member
    #: True for a :func:`batch` row that had no name and was given ``row_NNNN``.
    default_name: bool = False

    def __init__(
        self,
        teeth: Optional[Tuple[int, int]] = None,
        module: Optional[float] = None,
        pressure_angle: Optional[float] = None,
        face_width: Optional[float] = None,
        shaft_angle: Optional[float] = None,
        *,
        name: Optional[str] = None,
        trust_stated: bool = False,
        **keys: Any,
    ) -> None:
        text = text_of(
            dict(
                teeth=teeth,
                module=module,
                pressure_angle=pressure_angle,
                face_width=face_width,
                shaft_angle=shaft_angle,
                name=name,
                **keys,
            )
        )
        self._init_text(text, trust_stated)

    def _init_text(self, text: str, trust_stated: bool) -> None:
        self._text = text
        self._trust = trust_stated
        self._native: _native.NativePair = _native_call(
            None, _native.NativePair, text, trust_stated)
        self._adopt()

    def _adopt(self) -> None:
        self.pinion = Member(self, 0)
        self.gear = Member(self, 1)
        self._design: Optional[Dict[str, Any]] = None

    def __reduce__(self) -> Tuple[Any, ...]:
        # Pickled as its parameter text: the pair is rebuilt on unpickling,
        # deterministically, so every output is byte-identical.
        return (_unpickle, (self._text, self._trust))

    def __copy__(self) -> "Pair":
        return Pair._from_native(self._native, self._text, self._trust)

    def __deepcopy__(self, memo: Dict[int, Any]) -> "Pair":
        return self.__copy__()  # the native pair is immutable: sharing it is safe

    @classmethod
    def from_toml(cls, text: str, trust_stated: bool = False) -> "Pair":
        """The pair of a parameter file's text (TOML, as ``generate`` reads)."""
        pair = cls.__new__(cls)
        pair._init_text(text, trust_stated)
        return pair

    @classmethod
    def from_file(cls, path: Union[str, "os.PathLike[str]"], trust_stated: bool = False) -> "Pair":
        """The pair of a parameter file (read as ``generate`` reads it: a
        regular file of at most 16 MiB)."""
        return cls.from_toml(_native.read_input(os.fspath(path)), trust_stated)

    @classmethod
    def _from_native(cls, native: Any, text: str, trust_stated: bool) -> "Pair":
        pair = cls.__new__(cls)
        pair._text, pair._trust, pair._native = text, trust_stated, native
        pair._adopt()
        return pair

    def __repr__(self) -> str:
        d = self.design
        return (
            f"<bevelforge.Pair {self.name}: {d['pinion']['teeth']}:{d['gear']['teeth']}, "
            f"m {d['module_mm']} mm>"
        )

    def _repr_svg_(self) -> str:
        """Both members' axial-section drawings side by side (SVG)."""
        return _cad.side_by_side([self.pinion.drawing(), self.gear.drawing()])

    def _repr_html_(self) -> str:
        """Key numbers, warnings and the drawing, for notebooks."""
        return _cad.html_summary(self)

    @property
    def name(self) -> str:
        """The pair's name (``name`` key; its output folder)."""
        return self._native.name

    @property
    def toml(self) -> str:
        """The parameter file of this pair (TOML text)."""
        return self._text

    @property
    def design(self) -> Dict[str, Any]:
        """Every derived number, as ``bevelforge explain --json`` (mm, rad,
        each field named with its unit)."""
        if self._design is None:
            self._design = json.loads(self._native.design_json())
        return self._design

    @property
    def warnings(self) -> List[str]:
        """The design's warnings (face width above Re/3, a thin top land, ...)."""
        return list(self._native.warnings())

    @property
    def report(self) -> Dict[str, Any]:
        """``report.json`` as ``generate`` writes it: input, design, fit
        certificate, mass properties and mesh counts of both members."""
        result: Dict[str, Any] = json.loads(self._native.report_json())
        return result

    @property
    def gear_placement(self) -> "np.ndarray":
        """The gear's placement in the pair frame (the pinion's frame): a 4x4
        homogeneous matrix (numpy, float64), mm, that takes a point of
        ``gear.step`` to where the gear meshes with the pinion, as in
        ``pair.step``."""
        return self.gear.placement

    def to_cadquery(self) -> Any:
        """Both members as a ``cadquery.Assembly`` named after the pair:
        ``pinion`` at the origin and ``gear`` placed meshing with it,
        coloured as the STEP solids. Needs cadquery."""
        return _cad.to_cadquery(self)

    def to_build123d(self) -> Any:
        """Both members as a build123d ``Compound`` named after the pair, its
        children the ``pinion`` and ``gear`` solids placed meshing, labelled
        and coloured as the STEP solids. Needs build123d."""
        return _cad.to_build123d(self)

    def assembly_step(self) -> str:
        """``pair.step``: both members, the gear in mesh position."""
        return self._native.assembly_step()

    def write(
        self,
        directory: Union[str, "os.PathLike[str]"] = "output",
        formats: Union[str, Iterable[str]] = FORMATS,
    ) -> List[Path]:
        """Writes ``directory/NAME/`` as ``generate`` does (the folder replaced
        whole, only when every file is written; other jobs' folders in it are
        kept); ``formats`` any of ``step``, ``stl``, ``3mf``, ``report``,
        ``drawing``, as a list or one comma-separated string. Returns the
        paths written."""
        if isinstance(formats, str):
            chosen = [f.strip() for f in formats.split(",")]
        else:
            chosen = list(formats)
        written = _native_call(None, self._native.write, os.fspath(directory), chosen)
        return [Path(p) for p in written]

    def stress(self, **load: Any) -> Dict[str, Any]:
        """The stress rating under the pair's ``[load]`` (ISO 10300 method B1,
        AGMA 2003, Hertz on the exact flanks), as ``bevelforge stress --json``.
        Keywords replace ``[load]`` keys for this call: ``torque_pinion=100``
        (N*m), ``speed_pinion=300`` (rpm), ..."""
        text = self._with("load", load)
        result: Dict[str, Any] = json.loads(
            _native_call(None, _native.stress_json, text, self._trust))
        return result

    def check(
        self,
        *,
        step_deg: float = 0.05,
        range_deg: Optional[float] = None,
        rows: int = 5,
        offset: float = 0.0,
        pinion_axial: float = 0.0,
        gear_axial: float = 0.0,
        shaft_angle_error: float = 0.0,
        phase: float = 0.0,
        progress: Optional[Progress] = None,
        tqdm: bool = False,
    ) -> Dict[str, Any]:
        """The unloaded tooth contact analysis (``bevelforge check``): the pair
        rolled on its exact flanks, by default one gear revolution at 0.05 deg.

        Args:
            step_deg: pinion roll step, deg (above 0, at most 10).
            range_deg: pinion roll range, deg (default one gear revolution).
            rows: lengthwise rows sampled on every flank (2 to 41).
            offset: shaft offset V along +Y, mm.
            pinion_axial: pinion axial shift H away from the crossing point, mm.
            gear_axial: gear axial shift G away from the crossing point, mm.
            shaft_angle_error: shaft angle error, deg.
            phase: extra rotation of the gear at pinion roll 0, deg.
            progress: called with (done, total) as the run goes: (0, 1)
                at the start and (1, 1) at the end (the roll runs as one
                native call).
            tqdm: show a tqdm bar (needs tqdm).

        Returns:
            ``check.json`` as a dict (summary: transmission error, backlash,
            clearances, interference), with ``tables["steps"]`` and
            ``tables["contact"]``: the columns of ``steps.csv`` and
            ``contact.csv`` by header name, as numpy arrays.
        """
        _numbers(step_deg=step_deg, range_deg=range_deg, offset=offset,
                 pinion_axial=pinion_axial, gear_axial=gear_axial,
                 shaft_angle_error=shaft_angle_error, phase=phase)
        report = Reporter(1, progress, tqdm, f"check {self.name}")
        report.step(0)
        try:
            files, _ = _native_call(
                _CHECK_FLAGS, _native.check_files,
                self._text, self._trust, float(step_deg),
                None if range_deg is None else float(range_deg), int(rows),
                float(offset), float(pinion_axial), float(gear_axial),
                float(shaft_angle_error), float(phase),
            )
            report.step()
        finally:
            report.close()
        files = dict(files)
        result: Dict[str, Any] = json.loads(files["check.json"])
        result["tables"] = {
            "steps": _columns(files["steps.csv"]),
            "contact": _columns(files["contact.csv"]),
        }
        return result

    def ltca(
        self,
        *,
        positions: int = 20,
        grid: Tuple[int, int] = (40, 20),
        half_space_only: bool = False,
        offset: float = 0.0,
        pinion_axial: float = 0.0,
        gear_axial: float = 0.0,
        shaft_angle_error: float = 0.0,
        progress: Optional[Progress] = None,
        tqdm: bool = False,
        **load: Any,
    ) -> Dict[str, Any]:
        """The loaded tooth contact analysis (``bevelforge ltca``) under the
        pair's ``[load]`` over one mesh cycle.

        Args:
            positions: roll positions over one mesh cycle (1 to 720).
            grid: cells (along the face, across the profile) per tooth pair.
            half_space_only: leave the tooth bending out (the half-space
                alone, as Hertz).
            offset, pinion_axial, gear_axial: mounting errors, mm.
            shaft_angle_error: shaft angle error, deg.
            progress: called with (done, total): (0, 1) at the start and
                (1, 1) at the end (one native call).
            tqdm: show a tqdm bar (needs tqdm).
            **load: ``[load]`` keys replaced for this call (``torque_gear=50``).

        Returns:
            ``ltca.json`` as a dict, with ``tables["positions"]`` and
            ``tables["pressure"]``: the columns of ``positions.csv`` and
            ``pressure.csv`` by header name, as numpy arrays.
        """
        _numbers(offset=offset, pinion_axial=pinion_axial, gear_axial=gear_axial,
                 shaft_angle_error=shaft_angle_error)
        nx, ny = grid
        report = Reporter(1, progress, tqdm, f"ltca {self.name}")
        report.step(0)
        try:
            files, _ = _native_call(
                _LTCA_FLAGS, _native.ltca_files,
                self._with("load", load), self._trust, int(positions), int(nx), int(ny),
                bool(half_space_only), float(offset), float(pinion_axial), float(gear_axial),
                float(shaft_angle_error),
            )
            report.step()
        finally:
            report.close()
        files = dict(files)
        result: Dict[str, Any] = json.loads(files["ltca.json"])
        result["tables"] = {
            "positions": _columns(files["positions.csv"]),
            "pressure": _columns(files["pressure.csv"]),
        }
        return result

    def simulate(
        self,
        *,
        model: str = "lumped",
        sweep: Optional[Tuple[float, float, int]] = None,
        offset: float = 0.0,
        pinion_axial: float = 0.0,
        gear_axial: float = 0.0,
        shaft_angle_error: float = 0.0,
        progress: Optional[Progress] = None,
        tqdm: bool = False,
        **simulation: Any,
    ) -> Dict[str, Any]:
        """The dynamics of the pair under ``[simulation]`` (``bevelforge
        simulate``): the lumped-parameter model or the multibody model with
        penalty contact on the exact flanks.

        Args:
            model: ``"lumped"`` (8 DOF) or ``"multibody"``.
            sweep: lumped only: (from_rpm, to_rpm, n) speeds for the dynamic
                factor against mesh frequency (``--sweep FROM:TO:N``).
            offset, pinion_axial, gear_axial: multibody only: mounting errors, mm.
            shaft_angle_error: multibody only: shaft angle error, deg.
            progress: called with (done, total): (0, 1) at the start and
                (1, 1) at the end (one native call).
            tqdm: show a tqdm bar (needs tqdm).
            **simulation: ``[simulation]`` keys replaced for this call
                (``duration=0.5``, ``input_speed="STEP(time, 0, 0, 0.1, 157)"``).

        Returns:
            the model's summary JSON (``lumped.json`` / ``multibody.json``)
            as a dict, with ``tables``: each CSV of the run (the time history,
            and ``sweep`` with a sweep) by name, columns as numpy arrays.

        Raises:
            SimulationStopped: the integrator could not finish with these
                settings; its ``result`` holds what was computed, marked
                ``"complete": False``.
        """
        if model not in ("lumped", "multibody"):
            raise InputError("model", repr(model), "lumped or multibody",
                             f"model = {model!r}: allowed lumped or multibody")
        mount = dict(offset=offset, pinion_axial=pinion_axial, gear_axial=gear_axial,
                     shaft_angle_error=shaft_angle_error)
        _numbers(**mount)
        if sweep is not None:
            _numbers(sweep=list(sweep))
        if model == "lumped" and any(v != 0 for v in mount.values()):
            given = ", ".join(f"{k}={v}" for k, v in mount.items() if v != 0)
            raise InputError("model", "lumped", "model='multibody' for mounting errors",
                             f"the lumped model has the nominal mounting only ({given} given); "
                             "use model='multibody' or drop them")
        if model == "multibody" and sweep is not None:
            raise InputError("sweep", repr(sweep), "model='lumped'",
                             "sweep runs the lumped model only; drop it or use model='lumped'")
        text = self._with("simulation", simulation)
        if not _native.has_section(text, "simulation"):
            raise InputError("simulation", "", "a [simulation] table or keywords",
                             "[simulation] is required (simulate takes its drives, load and "
                             "duration from it; give its keys as keywords, e.g. duration=1.0)")
        sweep_text = None if sweep is None else ":".join(str(v) for v in sweep)
        report = Reporter(1, progress, tqdm, f"simulate {self.name}")
        report.step(0)
        try:
            files, text_out, complete = _native_call(
                _SIMULATE_FLAGS, _native.simulate_files,
                text, self._trust, model == "multibody", sweep_text,
                float(offset), float(pinion_axial), float(gear_axial), float(shaft_angle_error),
            )
            report.step()
        finally:
            report.close()
        files = dict(files)
        summary = "multibody.json" if model == "multibody" else "lumped.json"
        result: Dict[str, Any] = json.loads(files[summary])
        result["tables"] = {
            name[: -len(".csv")].replace(".partial", ""): _columns(data)
            for name, data in files.items()
            if name.endswith(".csv")
        }
        if not complete:
            raise SimulationStopped(text_out, result)
        return result

    def _with(self, section: str, values: Dict[str, Any]) -> str:
        """The pair's text with ``values`` set in ``[section]``."""
        if not values:
            return self._text
        table = nested({section: values})
        return _native.merge_toml(self._text, json.dumps(table, allow_nan=False))


def _columns(csv_bytes: bytes) -> Dict[str, "np.ndarray"]:
    """A numeric CSV's columns by header name, as float64 arrays (an empty
    cell, such as a force centroid without contact, is NaN)."""
    import numpy as np

    text = csv_bytes.decode("utf-8")
    header, _, body = text.partition("\n")
    names = header.strip().split(",")
    if not body.strip():
        return {n: np.empty(0) for n in names}
    data = np.genfromtxt(io.StringIO(body), delimiter=",", dtype=np.float64,
                         filling_values=np.nan, ndmin=2)
    return {n: data[:, i].copy() for i, n in enumerate(names)}


#: How a row without a ``name`` is named: its 1-based position in the rows.
ROW_NAME = "row_{:04d}"


def batch(
    rows: Iterable[Union[Dict[str, Any], str]],
    *,
    trust_stated: bool = False,
    chunk: Optional[int] = None,
    progress: Optional[Progress] = None,
    tqdm: bool = False,
) -> Iterator[Union[Pair, InputError]]:
    """Builds many pairs in parallel (in Rust, on every core, the interpreter
    released) and yields each in the order given: a :class:`Pair`, or the
    :class:`InputError` that refused the row (a bad row never stops the
    others). A row is a dict of :class:`Pair`'s keywords or a parameter
    file's text. A row without a name is named ``row_0001`` (its position,
    from 1), so that ``write`` never puts two rows in one folder; the
    pair's ``default_name`` attribute says whether it got such a name.
    ``chunk`` rows are built at a time (default: 4 per core), so results
    stream and memory stays bounded. ``progress(done, total)`` is called
    as rows finish (``total`` is 0 when ``rows`` has no length); ``tqdm``
    shows a bar."""
    size = chunk or 4 * (os.cpu_count() or 1)
    total = len(rows) if hasattr(rows, "__len__") else 0  # type: ignore[arg-type]
    report = Reporter(total, progress, tqdm, "batch")
    pending: List[Tuple[str, bool]] = []

    def flush() -> Iterator[Union[Pair, InputError]]:
        for item in _flush(pending, trust_stated):
            report.step()
            yield item
        pending.clear()

    try:
        for number, row in enumerate(rows, start=1):
            try:
                pending.append(_row_text(row, number))
            except InputError as e:
                yield from flush()
                report.step()
                yield e
                continue
            if len(pending) >= size:
                yield from flush()
        yield from flush()
    finally:
        report.close()


def _row_text(row: Any, number: int) -> Tuple[str, bool]:
    """The row's parameter text, and whether it was given its default name."""
    default = ROW_NAME.format(number)
    if isinstance(row, str):
        if _native.has_key(row, "name"):
            return row, False
        return _native.merge_toml(row, json.dumps({"name": default})), True
    if isinstance(row, dict):
        if row.get("name") is None:
            return text_of({**row, "name": default}), True
        return text_of(dict(row)), False
    kind = type(row).__name__
    raise InputError("row", f"{kind} at row {number}",
                     "a dict of Pair keywords or a parameter file's text",
                     f"row {number} = {kind}: allowed a dict of Pair keywords or a "
                     "parameter file's text")


def _flush(texts: List[Tuple[str, bool]], trust_stated: bool) -> Iterator[Union[Pair, InputError]]:
    if not texts:
        return
    built = interruptible(_native.build_many, [t for t, _ in texts], trust_stated)
    for (text, default), item in zip(texts, built):
        if isinstance(item, InputError):
            yield named(item)
        elif isinstance(item, BaseException):
            raise item
        else:
            pair = Pair._from_native(item, text, trust_stated)
            pair.default_name = default
            yield pair
