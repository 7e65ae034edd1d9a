"""hip_costmap: the geometric cost of HIP (C++ core, exposed for in-process use)."""

from hip_costmap._core import (
    PlainOcTree,
    TraversabilityMap,
    default_params,
    obstacles_of,
    param_names,
)

__all__ = ["PlainOcTree", "TraversabilityMap", "default_params", "obstacles_of", "param_names"]
