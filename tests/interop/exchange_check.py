"""Independent readers of bevelforge's exchange files, for tests/exchange.rs.

Each sub-command reads one kind of file with a reader bevelforge has no part
in and prints one JSON object of what it found:

* ``assembly PAIR.step``: OpenCascade's document reader (STEPCAFControl_Reader
  into an XCAF document, colours and names on) -- whether the free shape is an
  assembly, its name, each component's name, its part's name, volume and the
  located shape's centroid, the volume common to the two located components,
  and the colour OpenCascade attached to every face of each part, by face name;
* ``volume FILE.step``: OpenCascade's volume and centroid of every solid;
* ``analyze FILE.step``: BOPAlgo_ArgumentAnalyzer on every solid with the
  curve-on-surface, self-interference and small-edge tests (the checks
  FreeCAD's "check geometry" runs with BOP checks on) -- the number of
  faulty results by status, and the largest curve-on-surface distance;
* ``threemf FILE.3mf``: lib3mf (the 3MF Consortium's reference library)
  reads the package in strict mode; per mesh object: name, vertex and
  triangle counts, lib3mf's manifold-and-oriented verdict, volume, bounding
  box, the area of the triangles lying on z = 0, its material's name and
  display colour, and the same numbers with its build item's transform
  applied; plus the model's unit, metadata and the reader's warnings;
* ``support FILE.stl``: trimesh reads it -- bed contact and overhang area
  (facets facing down more than 45 deg from the vertical) as written and
  laid on either end of its axis;
* ``stl FILE.stl``: trimesh reads it -- volume, watertightness, z range,
  the area of the triangles on z = 0, the flat faces (triangles grouped by
  plane) they belong to and the area of the largest flat face.

Exit status 0 when the reading ran (whatever it found), 2 on a bad argument.
"""

import argparse
import json
import sys


def shape_volume(shape):
    from OCP.BRepGProp import BRepGProp
    from OCP.GProp import GProp_GProps

    props = GProp_GProps()
    BRepGProp.VolumeProperties_s(shape, props, 1e-12, False, False)
    c = props.CentreOfMass()
    return props.Mass(), [c.X(), c.Y(), c.Z()]


def label_name(label):
    from OCP.TDataStd import TDataStd_Name

    attr = TDataStd_Name()
    if label.FindAttribute(TDataStd_Name.GetID_s(), attr):
        return attr.Get().ToExtString()
    return None


def faces(shape):
    from OCP.TopAbs import TopAbs_FACE
    from OCP.TopExp import TopExp_Explorer
    from OCP.TopoDS import TopoDS

    out = []
    exp = TopExp_Explorer(shape, TopAbs_FACE)
    while exp.More():
        out.append(TopoDS.Face(exp.Current()))
        exp.Next()
    return out


def step_face_names(reader, shape):
    """The STEP names of the faces of `shape`, through the transfer map."""
    from OCP.StepRepr import StepRepr_RepresentationItem

    ws = reader.Reader().WS()
    tr = ws.TransferReader()
    names = []
    for face in faces(shape):
        ent = tr.EntityFromShapeResult(face, 1)
        if isinstance(ent, StepRepr_RepresentationItem) and ent.Name() is not None:
            names.append(ent.Name().ToCString())
        else:
            names.append(None)
    return names


def assembly(path):
    from OCP.BRepAlgoAPI import BRepAlgoAPI_Common
    from OCP.IFSelect import IFSelect_ReturnStatus
    from OCP.Quantity import Quantity_Color, Quantity_TypeOfColor
    from OCP.STEPCAFControl import STEPCAFControl_Reader
    from OCP.TCollection import TCollection_ExtendedString
    from OCP.collections import Sequence_TDF_Label as TDF_LabelSequence
    from OCP.TDF import TDF_Label
    from OCP.TDocStd import TDocStd_Document
    from OCP.XCAFDoc import XCAFDoc_ColorType, XCAFDoc_DocumentTool, XCAFDoc_ShapeTool

    doc = TDocStd_Document(TCollection_ExtendedString("XmlOcaf"))
    reader = STEPCAFControl_Reader()
    reader.SetColorMode(True)
    reader.SetNameMode(True)
    status = reader.ReadFile(str(path))
    out = {"reader_status": str(status).split(".")[-1]}
    if status != IFSelect_ReturnStatus.IFSelect_RetDone:
        return out
    out["transfer_ok"] = bool(reader.Transfer(doc))
    shapes = XCAFDoc_DocumentTool.ShapeTool_s(doc.Main())
    colours = XCAFDoc_DocumentTool.ColorTool_s(doc.Main())
    free = TDF_LabelSequence()
    shapes.GetFreeShapes(free)
    out["free_shapes"] = free.Length()
    top = free.Value(1)
    out["top_name"] = label_name(top)
    out["top_is_assembly"] = bool(XCAFDoc_ShapeTool.IsAssembly_s(top))
    comps = TDF_LabelSequence()
    XCAFDoc_ShapeTool.GetComponents_s(top, comps, False)
    located = []
    out["components"] = []
    for k in range(1, comps.Length() + 1):
        comp = comps.Value(k)
        ref = TDF_Label()
        XCAFDoc_ShapeTool.GetReferredShape_s(comp, ref)
        part = XCAFDoc_ShapeTool.GetShape_s(ref)
        placed = XCAFDoc_ShapeTool.GetShape_s(comp)
        located.append(placed)
        volume, _ = shape_volume(part)
        _, centroid = shape_volume(placed)
        face_colours = {}
        step_names = step_face_names(reader, part)
        for face, name in zip(faces(part), step_names):
            colour = Quantity_Color()
            found = colours.GetColor(face, XCAFDoc_ColorType.XCAFDoc_ColorSurf, colour)
            # As written in the file: sRGB (OpenCascade keeps linear RGB inside).
            srgb = colour.Values(Quantity_TypeOfColor.Quantity_TOC_sRGB)
            rgb = list(srgb) if found else None
            face_colours[name or f"face{len(face_colours)}"] = rgb
        out["components"].append(
            {
                "name": label_name(comp),
                "part_name": label_name(ref),
                "part_volume": volume,
                "placed_centroid": centroid,
                "faces": len(step_names),
                "face_colours": face_colours,
            }
        )
    if len(located) == 2:
        common = BRepAlgoAPI_Common(located[0], located[1])
        out["overlap_volume"] = shape_volume(common.Shape())[0] if common.IsDone() else None
    return out


def read_solids(path):
    from OCP.IFSelect import IFSelect_ReturnStatus
    from OCP.STEPControl import STEPControl_Reader
    from OCP.TopAbs import TopAbs_SOLID
    from OCP.TopExp import TopExp_Explorer

    reader = STEPControl_Reader()
    if reader.ReadFile(str(path)) != IFSelect_ReturnStatus.IFSelect_RetDone:
        raise SystemExit(f"cannot read {path}")
    reader.TransferRoots()
    shape = reader.OneShape()
    solids = []
    exp = TopExp_Explorer(shape, TopAbs_SOLID)
    while exp.More():
        solids.append(exp.Current())
        exp.Next()
    return solids


def volume(path):
    out = {"solids": []}
    for solid in read_solids(path):
        v, c = shape_volume(solid)
        out["solids"].append({"volume": v, "centroid": c})
    return out


def analyze(path):
    from OCP.BOPAlgo import BOPAlgo_ArgumentAnalyzer

    out = {"solids": []}
    for solid in read_solids(path):
        a = BOPAlgo_ArgumentAnalyzer()
        a.SetShape1(solid)
        a.ArgumentTypeMode = True
        a.SelfInterMode = True
        a.SmallEdgeMode = True
        a.CurveOnSurfaceMode = True
        a.Perform()
        by_status = {}
        worst = 0.0
        for res in a.GetCheckResult():
            status = str(res.GetCheckStatus()).split(".")[-1]
            by_status[status] = by_status.get(status, 0) + 1
            if status == "BOPAlgo_InvalidCurveOnSurface":
                worst = max(worst, res.GetMaxDistance1())
        volume, centroid = shape_volume(solid)
        out["solids"].append(
            {
                "volume": volume,
                "centroid": centroid,
                "has_faulty": bool(a.HasFaulty()),
                "faults": by_status,
                "max_curve_on_surface_distance": worst,
            }
        )
    return out


def mesh_numbers(vertices, triangles):
    """Volume, bounding box, bed area and the count of edges not shared by
    exactly two triangles in opposite directions."""
    import numpy as np

    v = np.asarray(vertices, dtype=float)
    t = np.asarray(triangles, dtype=np.int64)
    a, b, c = v[t[:, 0]], v[t[:, 1]], v[t[:, 2]]
    volume = float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0)
    on_bed = (a[:, 2] == 0) & (b[:, 2] == 0) & (c[:, 2] == 0)
    area = np.linalg.norm(np.cross(b - a, c - a), axis=1) / 2.0
    edges = {}
    for tri in t.tolist():
        for k in range(3):
            e = (tri[k], tri[(k + 1) % 3])
            edges[e] = edges.get(e, 0) + 1
    bad = sum(1 for e, n in edges.items() if n != 1 or edges.get((e[1], e[0]), 0) != 1)
    return {
        "volume": volume,
        "bbox": v.min(axis=0).tolist() + v.max(axis=0).tolist(),
        "bed_area": float(area[on_bed].sum()),
        "bed_triangles": int(on_bed.sum()),
        "bad_edges": bad,
    }


def threemf(path):
    import lib3mf
    import numpy as np

    wrapper = lib3mf.get_wrapper()
    model = wrapper.CreateModel()
    reader = model.QueryReader("3mf")
    reader.SetStrictModeActive(True)
    reader.ReadFromFile(str(path))
    meta = model.GetMetaDataGroup()
    out = {
        "unit": lib3mf.ModelUnit(model.GetUnit()).name,
        "warnings": [reader.GetWarning(i)[1] for i in range(reader.GetWarningCount())],
        "metadata": {
            meta.GetMetaData(i).GetName(): meta.GetMetaData(i).GetValue()
            for i in range(meta.GetMetaDataCount())
        },
        "objects": [],
        "build_items": 0,
    }
    # Each build item's 3 x 4 transform (lib3mf's Transform.Fields: four rows
    # of three, the last row the translation), by object resource id.
    placed = {}
    items = model.GetBuildItems()
    while items.MoveNext():
        out["build_items"] += 1
        item = items.GetCurrent()
        rows = [list(item.GetObjectTransform().Fields[i]) for i in range(4)]
        placed[item.GetObjectResourceID()] = (bool(item.HasObjectTransform()), rows)
    it = model.GetMeshObjects()
    while it.MoveNext():
        obj = it.GetCurrentMeshObject()
        vertices = [tuple(p.Coordinates) for p in obj.GetVertices()]
        triangles = [tuple(t.Indices) for t in obj.GetTriangleIndices()]
        has_transform, rows = placed.get(obj.GetResourceID(), (False, None))
        numbers = mesh_numbers(vertices, triangles)
        if rows is not None:
            m = np.array(rows)
            world = np.array(vertices) @ m[:3] + m[3]
            placed_numbers = mesh_numbers(world, triangles)
            numbers["placed"] = {k: placed_numbers[k] for k in ("volume", "bbox", "bed_area")}
        # (the material group's unique resource id, lib3mf's property id of
        # the pindex, found).
        resource, index, found = obj.GetObjectLevelProperty()
        colour = None
        material = None
        if found:
            group = model.GetBaseMaterialGroupByID(resource)
            c = group.GetDisplayColor(index)
            colour = [c.Red, c.Green, c.Blue, c.Alpha]
            material = group.GetName(index)
        numbers.update(
            {
                "name": obj.GetName(),
                "vertices": len(vertices),
                "triangles": len(triangles),
                "manifold_and_oriented": bool(obj.IsManifoldAndOriented()),
                "has_transform": has_transform,
                "colour": colour,
                "material": material,
            }
        )
        out["objects"].append(numbers)
    return out


def stl(path):
    import numpy as np
    import trimesh

    mesh = trimesh.load(str(path), force="mesh", process=True)
    out = mesh_numbers(mesh.vertices, mesh.faces)
    out["watertight"] = bool(mesh.is_watertight)
    out["trimesh_volume"] = float(mesh.volume)
    z = mesh.vertices[:, 2]
    out["z_min"] = float(z.min())
    # Flat faces: triangles grouped by their plane (unit normal to 1e-6,
    # offset to 1e-4 mm); the bed is the triangles with every vertex on z = 0.
    tri = mesh.vertices[mesh.faces]
    bed = np.all(tri[:, :, 2] == 0, axis=1)
    normals = mesh.face_normals
    offsets = np.einsum("ij,ij->i", normals, tri[:, 0, :])
    areas = mesh.area_faces
    planes = {}
    for k in range(len(areas)):
        key = tuple(np.round(normals[k] * 1e6).astype(np.int64)) + (int(round(offsets[k] * 1e4)),)
        planes.setdefault(key, []).append(k)
    plane_areas = {key: float(areas[ks].sum()) for key, ks in planes.items()}
    out["largest_facet_area"] = max(plane_areas.values())
    bed_keys = {key for key, ks in planes.items() if bed[ks].any()}
    out["bed_facet_areas"] = [plane_areas[key] for key in sorted(bed_keys)]
    out["bed_normals_down"] = bool(np.all(normals[bed][:, 2] < -0.999999))
    return out


def support(path, limit_deg=45.0):
    """Bed contact and overhang areas of an STL in three poses: as written
    (resting on z = 0), and laid on each end of its axis (z): `axis_down`
    rests on its lowest points, `axis_up` turned over onto its highest.
    Contact: triangles with every vertex on the bed plane; overhang: the
    other triangles facing down more steeply than `limit_deg` from the
    vertical (unit normal z below -sin(limit))."""
    import numpy as np
    import trimesh

    mesh = trimesh.load(str(path), force="mesh", process=False)
    tri = mesh.vertices[mesh.faces]
    cross = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    area = np.linalg.norm(cross, axis=1) / 2
    ok = area > 0
    nz = np.where(ok, cross[:, 2] / np.where(ok, 2 * area, 1), 0)
    steep = -np.sin(np.radians(limit_deg))

    def pose(sign, bed_z):
        z = sign * tri[:, :, 2]
        bed = np.all(z == sign * bed_z, axis=1)
        over = (sign * nz < steep) & ~bed & ok
        return {"contact_area": float(area[bed].sum()), "overhang_area": float(area[over].sum())}

    z = tri[:, :, 2]
    return {
        "as_written": pose(1, 0.0),
        "axis_down": pose(1, z.min()),
        "axis_up": pose(-1, z.max()),
    }


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("what", choices=["assembly", "volume", "analyze", "threemf", "stl", "support"])
    p.add_argument("file")
    args = p.parse_args()
    commands = {
        "assembly": assembly,
        "volume": volume,
        "analyze": analyze,
        "threemf": threemf,
        "stl": stl,
        "support": support,
    }
    result = commands[args.what](args.file)
    json.dump(result, sys.stdout)


if __name__ == "__main__":
    main()
