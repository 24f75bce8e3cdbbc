"""The pair as a placed build123d compound, then a keyway cut into the
placed gear's bore and a shaft fused on it, in the pair frame.

    pip install ./python build123d
    python python/examples/build123d_assembly.py     # writes into the current folder
"""

from build123d import Box, Compound, Cylinder, Location, Solid, export_step, Align

import bevelforge

pair = bevelforge.Pair(teeth=(14, 28), module=3.0, face_width=12, pinion_bore=12, gear_bore=20)
assembly: Compound = pair.to_build123d()  # children "pinion" and "gear", placed meshing
export_step(assembly, "pair_assembly.step")

gear = next(c for c in assembly.children if c.label == "gear")
placement = gear.location  # the gear's frame (axis +Z) in the pair frame
assert placement is not None
length = 2.0 * pair.gear.mesh().vertices[:, 2].max()
# A 6 mm keyway along the bore (radius 10), 3 mm deep into the hub ...
keyway = placement * Box(6.0, 13.0, length, align=(Align.CENTER, Align.MIN, Align.MIN))
cut = Solid(pair.gear.to_ocp(placed=True)) - keyway
# ... and a 30 mm shaft through the bore, fused on (it overlaps the hub).
shaft = placement * Cylinder(15.0, length, align=(Align.CENTER, Align.CENTER, Align.MIN))
gear_on_shaft = cut + shaft

print(f"gear {gear.volume:.1f} mm^3, keyway cut {cut.volume:.1f} mm^3, "
      f"on its shaft {gear_on_shaft.volume:.1f} mm^3, valid {gear_on_shaft.is_valid}")
assert gear_on_shaft.is_valid and len(gear_on_shaft.solids()) == 1
assert cut.volume < gear.volume < gear_on_shaft.volume
export_step(gear_on_shaft, "gear_on_shaft.step")
