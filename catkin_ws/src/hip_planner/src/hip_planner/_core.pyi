# Type stubs of the compiled hip_planner._core (python/bindings.cpp): the Navigator of
# hip_planner_node for in-process evaluation. Keep in step with the bindings.
from collections.abc import Callable, Sequence

import numpy as np
import numpy.typing as npt

FAILURE_CODES: dict[str, int]  # hip_msgs/EpisodeStatus failure codes by name
NAVIGATOR_KEYS: list[str]  # the keys Navigator(params) takes (navigator_params.hpp)

class NavigatorStatus:
    """What hip_msgs/EpisodeStatus carries; read-only."""

    @property
    def state(self) -> str: ...  # idle, active, succeeded, failed
    @property
    def failure(self) -> str: ...  # a key of FAILURE_CODES
    @property
    def message(self) -> str: ...
    @property
    def learner_available(self) -> bool: ...
    @property
    def replans(self) -> int: ...
    @property
    def elapsed(self) -> float: ...  # s since the goal
    @property
    def path_length(self) -> float: ...  # m
    @property
    def distance_to_goal(self) -> float: ...  # m
    @property
    def plan_cycle_ms(self) -> float: ...
    @property
    def learner_call_ms(self) -> float: ...
    @property
    def phi(self) -> float: ...

class TrajectoryLibrary:
    @staticmethod
    def load(path: str) -> TrajectoryLibrary: ...
    def __len__(self) -> int: ...
    @property
    def horizon(self) -> int: ...
    def positions(self) -> npt.NDArray[np.float64]: ...  # (K, H, 2), robot frame

class Navigator:
    def __init__(self, params: dict[str, object], library: TrajectoryLibrary) -> None: ...
    def set_goal(self, x: float, y: float, time: float) -> None: ...
    def set_global_map(
        self, grid: npt.NDArray[np.uint8], origin: Sequence[float], resolution: float
    ) -> None: ...
    def update(
        self,
        time: float,
        pose: Sequence[float],
        dt: float,
        costmap: Callable[[npt.NDArray[np.float64]], npt.NDArray[np.floating]] | None = None,
        score: Callable[[npt.NDArray[np.float64]], npt.NDArray[np.floating] | str] | None = None,
        control: Callable[[float, float], tuple[float, float] | str] | None = None,
        map_from_odom: Sequence[float] | None = None,
    ) -> tuple[float, float]: ...
    def fail(self, failure: int, why: str) -> None: ...
    @property
    def active(self) -> bool: ...
    @property
    def replanned(self) -> bool: ...
    @property
    def status(self) -> NavigatorStatus: ...
    def last_costs(self) -> tuple[npt.NDArray[np.float64], int]: ...
    def plan(self) -> npt.NDArray[np.float64]: ...
