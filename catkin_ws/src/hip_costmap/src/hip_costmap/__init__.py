"""hip_costmap: the geometric cost of HIP (C++ core, exposed for in-process use)."""

# The compiled _core lives in the devel/install space's hip_costmap folder. catkin's
# devel relay puts this source folder first on sys.path, so a process that inherits
# that path (multiprocessing's spawn) finds this file directly: look further.
from pkgutil import extend_path

__path__ = extend_path(__path__, __name__)

from hip_costmap._core import (
    CELL_FEATURES,
    LETHAL_COST,
    NODE_KEYS,
    GrassClassifier,
    PlainOcTree,
    TraversabilityMap,
    default_params,
    node_defaults,
    obstacles_of,
    param_names,
)

__all__ = [
    "CELL_FEATURES",
    "GrassClassifier",
    "LETHAL_COST",
    "NODE_KEYS",
    "PlainOcTree",
    "TraversabilityMap",
    "default_params",
    "node_defaults",
    "obstacles_of",
    "param_names",
]
