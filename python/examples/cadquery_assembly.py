"""The pair as a placed CadQuery assembly, then a keyway cut into the placed
gear's bore and a shaft fused on it, in the pair frame.

    pip install ./python cadquery
    python python/examples/cadquery_assembly.py      # writes into the current folder
"""

import cadquery as cq

import bevelforge

pair = bevelforge.Pair(teeth=(14, 28), module=3.0, face_width=12, pinion_bore=12, gear_bore=20)
assembly = pair.to_cadquery()  # "pinion" at the origin, "gear" placed meshing with it
assembly.save("pair_assembly.step")

# The gear's own frame has its axis on +Z; the assembly holds its placement.
gear_location = assembly.objects["gear"].loc
gear = cq.Solid(pair.gear.to_ocp()).moved(gear_location)
length = 2.0 * pair.gear.mesh().vertices[:, 2].max()
# A 6 mm keyway along the bore (radius 10), 3 mm deep into the hub ...
keyway = cq.Solid.makeBox(6.0, 13.0, length).moved(cq.Location(cq.Vector(-3.0, 0.0, 0.0)))
cut = gear.cut(keyway.moved(gear_location))
# ... and a 30 mm shaft through the bore, fused on (it overlaps the hub).
shaft = cq.Solid.makeCylinder(15.0, length)
gear_on_shaft = cut.fuse(shaft.moved(gear_location)).clean()

print(f"gear {gear.Volume():.1f} mm^3, keyway cut {cut.Volume():.1f} mm^3, "
      f"on its shaft {gear_on_shaft.Volume():.1f} mm^3, valid {gear_on_shaft.isValid()}")
assert gear_on_shaft.isValid() and len(gear_on_shaft.Solids()) == 1
assert cut.Volume() < gear.Volume() < gear_on_shaft.Volume()
cq.exporters.export(cq.Workplane().add(gear_on_shaft), "gear_on_shaft.step")
