"""husky_sim: an off-road Husky simulator (Bullet physics, Embree ray-cast sensors).

The simulation itself is the C++ core (``_core``); this package re-exports it
and adds the Python-only tools (pictures of worlds and sensor frames).
"""

from husky_sim._core import Simulator, SimulatorOptions, WorldFileError

__all__ = ["Simulator", "SimulatorOptions", "WorldFileError"]
