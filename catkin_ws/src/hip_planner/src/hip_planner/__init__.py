"""hip_planner: the hybrid planner and the baselines (C++ core, exposed for in-process use)."""

# The compiled _core lives in the devel/install space's hip_planner folder. catkin's
# devel relay puts this source folder first on sys.path, so a process that inherits
# that path (multiprocessing's spawn) finds this file directly: look further.
from pkgutil import extend_path

__path__ = extend_path(__path__, __name__)

from hip_planner._core import (
    DEFAULT_PHI,
    DEFAULT_PHI_UNFAMILIAR,
    FAILURE_CODES,
    METHODS,
    NAVIGATOR_KEYS,
    NODE_KEYS,
    STATE_CODES,
    Navigator,
    OccupancyGrid,
    TrajectoryLibrary,
    cost_to_go,
    lethal_cells,
)

__all__ = [
    "DEFAULT_PHI",
    "DEFAULT_PHI_UNFAMILIAR",
    "FAILURE_CODES",
    "METHODS",
    "NAVIGATOR_KEYS",
    "NODE_KEYS",
    "STATE_CODES",
    "Navigator",
    "OccupancyGrid",
    "TrajectoryLibrary",
    "cost_to_go",
    "lethal_cells",
]
