"""OpenCascade, CadQuery and build123d, each imported only when asked for,
and the notebook views (SVG and HTML). Nothing here computes geometry: the
solids are bevelforge's STEP text read by OpenCascade, placed by the
matrices bevelforge reports."""

from __future__ import annotations

import html
import io
import re
from typing import TYPE_CHECKING, Any, List, Optional, Sequence

if TYPE_CHECKING:
    import numpy as np

    from ._core import Pair

#: The STEP solids' colour (the blank's, export/style.rs), RGB in 0..1.
SOLID_RGB = (0.75, 0.75, 0.75)


def _need(what: str, module: str, install: str) -> ImportError:
    return ImportError(f"{what} needs {module}, which is not installed: {install}")


def read_step(text: str, name: str) -> Any:
    """The one solid of a bevelforge STEP text, read by OpenCascade from
    memory (``STEPControl_Reader.ReadStream``; no temporary file)."""
    try:
        from OCP.IFSelect import IFSelect_RetDone
        from OCP.STEPControl import STEPControl_Reader
        from OCP.TopAbs import TopAbs_SOLID
        from OCP.TopExp import TopExp_Explorer
        from OCP.TopoDS import TopoDS
    except ImportError as e:
        raise _need("to_ocp()", "OpenCascade's Python bindings (OCP)",
                    "pip install cadquery-ocp (or cadquery, or build123d)") from e
    reader = STEPControl_Reader()
    if reader.ReadStream(name, io.BytesIO(text.encode("ascii"))) != IFSelect_RetDone:
        raise RuntimeError(f"OpenCascade could not read bevelforge's {name}")
    reader.TransferRoots()
    shape = reader.OneShape()
    found = TopExp_Explorer(shape, TopAbs_SOLID)
    if not found.More():
        raise RuntimeError(f"OpenCascade found no solid in bevelforge's {name}")
    cast = getattr(TopoDS, "Solid_s", None) or getattr(TopoDS, "Solid")
    return cast(found.Current())


def trsf(matrix: "np.ndarray") -> Any:
    """An OpenCascade ``gp_Trsf`` of a 4x4 rigid placement, mm."""
    from OCP.gp import gp_Trsf

    t = gp_Trsf()
    m = [[float(matrix[i][j]) for j in range(4)] for i in range(3)]
    t.SetValues(*m[0], *m[1], *m[2])
    return t


def placed(shape: Any, matrix: "Optional[np.ndarray]") -> Any:
    """A new handle of `shape` (the geometry shared) at the placement
    `matrix`, or in its own frame for None."""
    from OCP.TopLoc import TopLoc_Location
    from OCP.TopoDS import TopoDS

    location = TopLoc_Location() if matrix is None else TopLoc_Location(trsf(matrix))
    cast = getattr(TopoDS, "Solid_s", None) or getattr(TopoDS, "Solid")
    return cast(shape.Located(location))


def to_cadquery(pair: "Pair") -> Any:
    try:
        import cadquery as cq
    except ImportError as e:
        raise _need("Pair.to_cadquery()", "cadquery", "pip install cadquery") from e
    assembly = cq.Assembly(name=pair.name)
    for member in (pair.pinion, pair.gear):
        assembly.add(
            cq.Solid(member.to_ocp()),
            name=member.name,
            loc=cq.Location(trsf(member.placement)),
            color=cq.Color(*SOLID_RGB),
        )
    return assembly


def to_build123d(pair: "Pair") -> Any:
    try:
        import build123d as bd
    except ImportError as e:
        raise _need("Pair.to_build123d()", "build123d", "pip install build123d") from e
    children = []
    for member in (pair.pinion, pair.gear):
        solid = bd.Solid(member.to_ocp())
        solid.label = member.name
        solid.color = bd.Color(*SOLID_RGB)
        solid.location = bd.Location(trsf(member.placement))
        children.append(solid)
    return bd.Compound(children=children, label=pair.name)


_SIZE = re.compile(r'<svg[^>]*?\bwidth="([0-9.]+)[a-z]*"[^>]*?\bheight="([0-9.]+)[a-z]*"')


def side_by_side(svgs: Sequence[str]) -> str:
    """SVG drawings next to each other in one SVG (each kept whole as a
    nested ``<svg>``), for a notebook cell."""
    parts: List[str] = []
    x = 0.0
    height = 0.0
    for svg in svgs:
        found = _SIZE.search(svg)
        w, h = (float(found.group(1)), float(found.group(2))) if found else (600.0, 400.0)
        body = svg[svg.index("<svg"):]
        parts.append(body.replace("<svg", f'<svg x="{x:g}" y="0"', 1))
        x += w
        height = max(height, h)
    return (
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{x:g}" height="{height:g}" '
        f'viewBox="0 0 {x:g} {height:g}">' + "".join(parts) + "</svg>"
    )


def html_summary(pair: "Pair") -> str:
    """Key numbers, warnings and the drawing of `pair`, as HTML."""
    d = pair.design
    deg = 180.0 / 3.141592653589793
    rows = [
        ("teeth", f"{d['pinion']['teeth']} : {d['gear']['teeth']}"),
        ("module", f"{d['module_mm']:g} mm"),
        ("pressure angle", f"{d['pressure_angle_rad'] * deg:.4g} deg"),
        ("shaft angle", f"{d['shaft_angle_rad'] * deg:.4g} deg"),
        ("face width", f"{d['face_width_mm']:.4g} mm"),
        ("outer cone distance", f"{d['outer_cone_distance_mm']:.4g} mm"),
        ("virtual contact ratio", f"{d['virtual_contact_ratio']:.4g}"),
    ]
    for member in ("pinion", "gear"):
        m = d[member]
        rows.append((f"{member} pitch angle", f"{m['pitch_angle_rad'] * deg:.4g} deg"))
        rows.append((f"{member} outer pitch diameter", f"{m['outer_pitch_diameter_mm']:.4g} mm"))
        rows.append((f"{member} outside diameter", f"{m['outside_diameter_mm']:.4g} mm"))
    table = "".join(
        f"<tr><th style='text-align:left'>{html.escape(k)}</th><td>{html.escape(v)}</td></tr>"
        for k, v in rows
    )
    warnings = pair.warnings
    notes = (
        "<ul>" + "".join(f"<li>{html.escape(w)}</li>" for w in warnings) + "</ul>"
        if warnings else "<p>no warnings</p>"
    )
    return (
        f"<div><h4>bevelforge pair {html.escape(pair.name)}</h4><table>{table}</table>"
        f"<p><b>warnings</b></p>{notes}{pair._repr_svg_()}</div>"
    )
