# Type stubs of the compiled hip_planner._core (python/bindings.cpp): the Navigator of
# hip_planner_node for in-process evaluation. Keep in step with the bindings.
from collections.abc import Callable, Sequence

import numpy as np
import numpy.typing as npt

FAILURE_CODES: dict[str, int]  # hip_msgs/EpisodeStatus failure codes by name
STATE_CODES: dict[str, int]  # hip_msgs/EpisodeStatus state codes by name
NAVIGATOR_KEYS: list[str]  # the keys Navigator(params) takes (navigator_params.hpp)
NODE_KEYS: list[str]  # hip_planner_node's own keys (node_params.hpp)
DEFAULT_PHI: float  # HybridPlannerParams' phi: the paper's phi*, HIP's
DEFAULT_PHI_UNFAMILIAR: float  # HybridPlannerParams' phi_unfamiliar: where older ramps rose to
METHODS: list[str]  # the `method` parameter's values (methods.hpp)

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
    def recoveries(self) -> int: ...  # recovery attempts begun for this goal
    @property
    def recovering(self) -> bool: ...  # an attempt is backing up now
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
    @property
    def unfamiliarity(self) -> float: ...  # the learner's, at the last replan (nan: none)
    @property
    def image_age(self) -> float: ...  # s, of the image scored at the last replan (nan: none)
    @property
    def goal_refused(self) -> str: ...  # why the last goal offered was refused ('': none)

class TrajectoryLibrary:
    @staticmethod
    def load(path: str) -> TrajectoryLibrary: ...
    def __len__(self) -> int: ...
    @property
    def horizon(self) -> int: ...
    def positions(self) -> npt.NDArray[np.float64]: ...  # (K, H, 2), robot frame

class OccupancyGrid:
    """A 2D obstacle grid (cost_to_go.hpp); read-only."""

    @property
    def origin(self) -> npt.NDArray[np.float64]: ...
    @property
    def resolution(self) -> float: ...
    @property
    def width(self) -> int: ...
    @property
    def height(self) -> int: ...
    def blocked(self) -> npt.NDArray[np.uint8]: ...  # (height, width), rows along y

def lethal_cells(
    raw: npt.NDArray[np.uint8], origin: Sequence[float], resolution: float
) -> OccupancyGrid: ...
def cost_to_go(
    grid: OccupancyGrid,
    goal: Sequence[float],
    start: Sequence[float],
    lookahead: float,
    blocked_cost: float = ...,
) -> tuple[npt.NDArray[np.float32], npt.NDArray[np.float64]]: ...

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
        score: Callable[
            [TrajectoryLibrary],
            npt.NDArray[np.floating] | tuple[npt.NDArray[np.floating], float] | str,
        ]
        | None = None,
        control: Callable[[float, float], tuple[float, float] | str] | None = None,
        map_from_odom: Sequence[float] | None = None,
        lethal: OccupancyGrid | None = None,
        lethal_cost: float = ...,  # what costmap gives a lethal cell (nan: unknown)
    ) -> tuple[float, float]: ...
    def fail(self, failure: int, why: str) -> None: ...
    @property
    def active(self) -> bool: ...
    @property
    def replanned(self) -> bool: ...
    def replan_due(self, time: float) -> bool: ...
    def may_replan_at(self, time: float, pose: tuple[float, float, float]) -> bool: ...
    @property
    def status(self) -> NavigatorStatus: ...
    def last_costs(self) -> tuple[npt.NDArray[np.float64], int]: ...  # (K, 7): see the binding
    def last_aim(self) -> npt.NDArray[np.float64]: ...
    def plan(self) -> npt.NDArray[np.float64]: ...
    def blocked(self) -> npt.NDArray[np.float64]: ...  # (N, 3) x, y, radius; odom
