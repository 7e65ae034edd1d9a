# Type stubs of the compiled husky_sim._core (python/bindings.cpp): the simulator of
# husky_sim_node for in-process use. Keep in step with the bindings.
import numpy as np
import numpy.typing as npt

EVENT_CODES: dict[str, int]  # hip_msgs/CollisionEvent types by name
HEURISTIC_EVENTS: tuple[str, ...]  # the collision heuristics (a real robot's): not contact

class WorldFileError(ValueError): ...

class SimulatorOptions:
    def __init__(self) -> None: ...
    odometry_noise: float  # relative std of wheel odometry's v and w (0: exact)
    start_clearance: float  # m from rigid parts for random starts
    start_max_slope: float  # rad, for random starts
    capsize_angle: float  # rad of |roll| or |pitch| that counts as capsized

class RobotState:
    """The robot's true state: base_link in the world (map) frame; read-only."""

    @property
    def x(self) -> float: ...
    @property
    def y(self) -> float: ...
    @property
    def z(self) -> float: ...
    @property
    def roll(self) -> float: ...
    @property
    def pitch(self) -> float: ...
    @property
    def yaw(self) -> float: ...
    @property
    def forward_speed(self) -> float: ...  # m/s along base_link x
    @property
    def yaw_rate(self) -> float: ...  # rad/s about base_link z
    @property
    def on_ground(self) -> bool: ...
    @property
    def pose(self) -> npt.NDArray[np.float64]: ...  # 4x4, a new array at each read

class Odometry:
    """Wheel odometry in the odom frame (starts at the origin at reset); read-only."""

    @property
    def x(self) -> float: ...
    @property
    def y(self) -> float: ...
    @property
    def yaw(self) -> float: ...
    @property
    def v(self) -> float: ...  # measured forward speed, m/s
    @property
    def w(self) -> float: ...  # measured yaw rate, rad/s

class ImuReading:
    """The IMU of base_link at this frame; read-only."""

    @property
    def orientation_xyzw(self) -> npt.NDArray[np.float64]: ...  # (4,), in the world
    @property
    def angular_velocity(self) -> npt.NDArray[np.float64]: ...  # (3,) rad/s, base_link
    @property
    def linear_acceleration(self) -> npt.NDArray[np.float64]: ...  # (3,) incl. gravity

class CollisionHeuristics:
    """The stuck / trapped / capsized heuristics alone (odometry and IMU, e.g. a rosbag)."""

    def __init__(self, capsize_angle: float = 0.6) -> None: ...
    def reset(self, time: float, x: float, y: float) -> None: ...
    def update(self, time: float, x: float, y: float, roll: float, pitch: float) -> list[Event]: ...
    @property
    def params(self) -> dict[str, float]: ...

class Event:
    """A collision heuristic that fired or a rigid part first touched; read-only."""

    @property
    def type(self) -> str: ...  # stuck, trapped, capsized, contact
    @property
    def time(self) -> float: ...  # s, simulation time
    @property
    def x(self) -> float: ...
    @property
    def y(self) -> float: ...
    @property
    def value(self) -> float: ...  # the quantity that crossed its threshold (contact: 0)
    @property
    def label(self) -> str: ...  # contact: the touched part's class label; else ''
    @property
    def part(self) -> int: ...  # contact: its index in world_info().primitives; else -1

class FrameResult:
    """What one step() produced; read-only."""

    @property
    def events(self) -> list[Event]: ...
    @property
    def rigid_contacts(self) -> int: ...  # rigid parts touched this frame (ground truth)
    @property
    def camera_due(self) -> bool: ...
    @property
    def lidar_due(self) -> bool: ...

class CameraIntrinsics:
    """Pinhole intrinsics of the camera's optical frame, pixels; read-only."""

    @property
    def fx(self) -> float: ...
    @property
    def fy(self) -> float: ...
    @property
    def cx(self) -> float: ...
    @property
    def cy(self) -> float: ...
    @property
    def width(self) -> int: ...
    @property
    def height(self) -> int: ...

class CameraSpec:
    """The world's RGB-D camera; read-only."""

    @property
    def width(self) -> int: ...
    @property
    def height(self) -> int: ...
    @property
    def hfov_deg(self) -> float: ...
    @property
    def rate_hz(self) -> float: ...
    @property
    def max_range(self) -> float: ...
    @property
    def pitch_deg(self) -> float: ...
    @property
    def mount(self) -> npt.NDArray[np.float64]: ...  # (3,) m in base_link

class LidarSpec:
    """The world's LiDAR; read-only."""

    @property
    def beams(self) -> int: ...
    @property
    def vfov_deg(self) -> tuple[float, float]: ...  # lowest, highest beam elevation
    @property
    def horizontal_samples(self) -> int: ...
    @property
    def rate_hz(self) -> float: ...
    @property
    def max_range(self) -> float: ...
    @property
    def mount(self) -> npt.NDArray[np.float64]: ...  # (3,) m in base_link

class SimSpec:
    """The world's frame and physics rates and sensors; read-only."""

    @property
    def frame_rate_hz(self) -> float: ...
    @property
    def physics_rate_hz(self) -> float: ...
    @property
    def camera(self) -> CameraSpec: ...
    @property
    def lidar(self) -> LidarSpec: ...
    def to_dict(self) -> dict[str, object]: ...  # nested dicts, for a JSON report

class ObjectClass:
    """An object class of the world file: what pictures need of it; read-only."""

    @property
    def name(self) -> str: ...
    @property
    def label(self) -> str: ...
    @property
    def rigid(self) -> bool: ...
    @property
    def part_colors(self) -> list[npt.NDArray[np.float32]]: ...  # (3,) RGB by part index

class Primitive:
    """One placed part of an object, sizes in m; read-only."""

    @property
    def shape(self) -> str: ...  # box, cylinder, sphere, cone
    @property
    def base(self) -> npt.NDArray[np.float64]: ...  # (3,) centre of its bottom, world
    @property
    def yaw(self) -> float: ...
    @property
    def radius(self) -> float: ...
    @property
    def length(self) -> float: ...
    @property
    def width(self) -> float: ...
    @property
    def height(self) -> float: ...
    @property
    def class_index(self) -> int: ...
    @property
    def part_index(self) -> int: ...
    @property
    def object_index(self) -> int: ...
    @property
    def rigid(self) -> bool: ...  # it stops the robot

class WorldInfo:
    """Terrain, geofence, classes and primitives of a world layout; read-only."""

    @property
    def name(self) -> str: ...
    @property
    def source(self) -> str: ...
    @property
    def layout_seed(self) -> int: ...
    @property
    def heights(self) -> npt.NDArray[np.float32]: ...  # (samples y, samples x), m
    @property
    def terrain_origin(self) -> npt.NDArray[np.float64]: ...  # (x, y) of heights[0, 0]
    @property
    def terrain_resolution(self) -> float: ...
    @property
    def terrain_color(self) -> npt.NDArray[np.float32]: ...
    @property
    def geofence(self) -> tuple[float, float, float, float]: ...  # x0, x1, y0, y1
    @property
    def classes(self) -> list[ObjectClass]: ...  # by class index
    @property
    def primitives(self) -> list[Primitive]: ...  # by the sensors' primitive ids

class Simulator:
    def __init__(
        self, world_file: str, layout_seed: int = 0, options: SimulatorOptions = ...
    ) -> None: ...
    def reset(self, seed: int) -> None: ...
    def reset_at(self, x: float, y: float, yaw: float, seed: int = 0) -> None: ...
    def step(self, v: float, w: float) -> FrameResult: ...
    @property
    def time(self) -> float: ...
    @property
    def frame(self) -> int: ...
    @property
    def frame_dt(self) -> float: ...
    def state(self) -> RobotState: ...
    def odometry(self) -> Odometry: ...
    def imu(self) -> ImuReading: ...
    def camera(
        self,
        base_pose: npt.NDArray[np.float64] | None = None,  # 4x4; default: now
    ) -> tuple[npt.NDArray[np.uint8], npt.NDArray[np.float32], npt.NDArray[np.int32]]: ...
    def lidar(
        self,
        base_pose: npt.NDArray[np.float64] | None = None,  # 4x4; default: now
    ) -> tuple[npt.NDArray[np.float32], npt.NDArray[np.int32], npt.NDArray[np.uint16]]: ...
    def obstacle_map(
        self, resolution: float = 0.1
    ) -> tuple[npt.NDArray[np.uint8], npt.NDArray[np.float64], float]: ...
    def global_map(
        self, resolution: float = 0.25, max_slope_deg: float = 0.0
    ) -> tuple[npt.NDArray[np.uint8], npt.NDArray[np.float64], float]: ...
    def odom_to_base(self) -> npt.NDArray[np.float64]: ...  # 4x4
    def map_to_odom(self) -> npt.NDArray[np.float64]: ...  # 4x4
    def camera_pose(self) -> npt.NDArray[np.float64]: ...  # 4x4, optical frame in the world
    def lidar_pose(self) -> npt.NDArray[np.float64]: ...  # 4x4
    def camera_intrinsics(self) -> CameraIntrinsics: ...
    def sensor_config(self) -> SimSpec: ...
    def rigid_clearance(self, x: float, y: float) -> float: ...
    def inside_geofence(self, x: float, y: float, margin: float = 0.0) -> bool: ...
    def terrain_height(self, x: float, y: float) -> float: ...
    def world_info(self) -> WorldInfo: ...
