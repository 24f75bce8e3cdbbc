"""A gear family as numpy meshes, checked and measured with trimesh.

    pip install ./python trimesh
    python python/examples/numpy_trimesh.py
"""

import trimesh

import bevelforge

rows = [dict(teeth=(z, 2 * z), module=2.0, face_width=4.0 * 2.0, name=f"z{z}") for z in (16, 20, 24)]
for pair in bevelforge.batch(rows):
    if isinstance(pair, bevelforge.InputError):
        print("refused:", pair)
        continue
    mesh = pair.gear.mesh(tolerance=0.02)
    tm = trimesh.Trimesh(mesh.vertices, mesh.faces)
    volume: float = tm.volume
    exact: float = pair.gear.mass_properties["volume"]
    print(f"{pair.name}: {len(mesh.faces)} triangles, watertight {tm.is_watertight}, "
          f"volume {volume:.1f} mm^3, exact {exact:.1f} mm^3")
