"""bevelforge: exact straight bevel gear pairs from Python.

The same library the ``bevelforge`` command line runs, called in process:

>>> import bevelforge
>>> pair = bevelforge.Pair(teeth=(17, 35), module=3.0, pressure_angle=25,
...                        face_width=12, pinion_bore=12, gear_bore=25)
>>> round(pair.design["pinion"]["pitch_angle_rad"], 6)
0.452154
>>> step_text = pair.pinion.step()                  # AP214 STEP, mm
>>> mesh = pair.gear.mesh()                         # numpy vertices / faces
>>> pair.gear_placement.shape                       # the gear in mesh position
(4, 4)

Units are those of the parameter file: lengths in mm, angles in degrees (or
DMS strings), torques in N*m, speeds in rpm. Every parameter-file key is a
keyword argument (see :func:`keys`): the keys of ``[pair]`` by their own
name (``module=3``), the others as ``section_key`` (``pinion_bore=12``,
``load_torque_pinion=100``) or as a nested dict (``pinion={"bore": 12}``).
Bad input raises :class:`InputError` (a ``ValueError``) with the message the
command line gives. ``Pair.to_cadquery()`` / ``Pair.to_build123d()`` give
the placed assembly in CadQuery or build123d; a ``Pair`` pickles (as its
parameter text), so it goes to process pools and clusters.
"""

from ._core import FORMATS, Member, Mesh, Pair, batch
from ._errors import InputError, SimulationStopped
from ._keywords import keys
from ._native import version as _version

__all__ = [
    "FORMATS", "InputError", "Member", "Mesh", "Pair", "SimulationStopped", "__version__",
    "batch", "keys",
]

__version__: str = _version()
