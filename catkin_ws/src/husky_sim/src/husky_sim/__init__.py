"""husky_sim: an off-road Husky simulator (Bullet physics, Embree ray-cast sensors).

The simulation itself is the C++ core (``_core``); this package re-exports it
(the simulator and the read-only structs its methods return, typed in
``_core.pyi``) and adds the Python-only tools (pictures of worlds and sensor frames).
"""

# The compiled _core lives in the devel/install space's husky_sim folder. catkin's
# devel relay puts this source folder first on sys.path, so a process that inherits
# that path (multiprocessing's spawn) finds this file directly: look further.
from pkgutil import extend_path

__path__ = extend_path(__path__, __name__)

from husky_sim._core import (
    EVENT_CODES,
    HEURISTIC_EVENTS,
    CameraIntrinsics,
    CameraSpec,
    CollisionHeuristics,
    Event,
    FrameResult,
    ImuReading,
    LidarSpec,
    ObjectClass,
    Odometry,
    Primitive,
    RobotState,
    SimSpec,
    Simulator,
    SimulatorOptions,
    WorldFileError,
    WorldInfo,
)

__all__ = [
    "EVENT_CODES",
    "HEURISTIC_EVENTS",
    "CameraIntrinsics",
    "CameraSpec",
    "CollisionHeuristics",
    "Event",
    "FrameResult",
    "ImuReading",
    "LidarSpec",
    "ObjectClass",
    "Odometry",
    "Primitive",
    "RobotState",
    "SimSpec",
    "Simulator",
    "SimulatorOptions",
    "WorldFileError",
    "WorldInfo",
]
