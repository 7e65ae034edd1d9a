"""One seeded episode in-process and in lockstep: the ROS stack's loop without ROS.

The same parts as `sim.launch` run here, on the same parameter files: husky_sim
(30 Hz frames), hip_costmap's TraversabilityMap (a LiDAR scan at 10 Hz, the grid
updated at the node's publish rate), hip_planner's Navigator (the node's
decisions, at the 10 Hz control rate) and hip_learner's LoadedModel (the
services' code) on the latest camera frame and the 5 Hz pose history. Each
control step lets the simulator run 3 frames, as lockstep's cmd_vel does.

The start comes from the episode seed (the simulator's draw) and the goal from
the same seed (`pick_goal`): every method meets the same start/goal pairs.
"""

from __future__ import annotations

import copy
import math
import time
from dataclasses import asdict, dataclass, replace
from functools import lru_cache
from pathlib import Path

import numpy as np
import rospkg
import yaml

import husky_sim
from hip_costmap import (
    LETHAL_COST,
    GrassClassifier,
    TraversabilityMap,
    default_params,
    node_defaults,
    param_names,
)
from hip_costmap import NODE_KEYS as COSTMAP_NODE_KEYS
from hip_learner.data import ActionSpace
from hip_learner.frames import pose_of, to_robot_frame, to_world_frame
from hip_learner.inference import LoadedModel
from hip_learner.scoring import PoseHistory, ScoringError
from hip_planner import (
    DEFAULT_PHI,
    DEFAULT_PHI_UNFAMILIAR,
    FAILURE_CODES,
    NAVIGATOR_KEYS,
    NODE_KEYS,
    Navigator,
    TrajectoryLibrary,
    lethal_cells,
)

FRAMES_PER_CONTROL = 3  # 30 Hz frames per 10 Hz control step (husky_sim.yaml lockstep_frames)
GLOBAL_MAP_RESOLUTION = 0.25  # m, husky_sim_node's global_map_resolution
# The simulator's collision heuristics that end an episode (contact events do not:
# touching grass is driving); their event names are the planner's failure names.


@dataclass(frozen=True)
class EpisodeSpec:
    world: str  # a world of hip_bringup/worlds, without .yaml
    layout: int  # layout seed (evaluation layouts are >= 100)
    seed: int  # episode seed: start pose and goal
    method: str  # hip | costmap | learner | straight | random | bc | oracle
    # HIP's; None: hip_planner.yaml's with the planner variant's over it, as the node
    # takes it (records always state the phi that ran: with_phi)
    phi: float | None = None
    model: str = "dim_rgbd.pt"  # in the models folder
    bc_model: str = "bc_rgbd.pt"
    # '' | grass_lethal | grass_passable | alpha_per_cell | grass_classifier | ..., or
    # several joined by '+'
    costmap_variant: str = ""
    # hip_planner_<name>.yaml over hip_planner.yaml ('' none; several joined by '+')
    planner_variant: str = ""
    time_limit: float | None = None  # s; None: hip_planner.yaml's
    min_goal_distance: float = 10.0  # m
    # A diagnostic, never a method (hip_eval.privileged): hip or learner whose learned
    # term also knows every rigid part from the simulator.
    privileged: bool = False
    # A diagnostic too (hip_eval.privileged): hip or costmap whose cost grid tells grass
    # from rigid parts perfectly (every cost and lethal cell away from a rigid part cleared).
    privileged_grid: bool = False
    # The geometric look past the horizon (hip_planner/cost_to_go.hpp); None: the
    # value in hip_planner.yaml.
    cost_to_go_lookahead: float | None = None
    cost_to_go_weight: float | None = None
    # Adaptive phi from the learner's unfamiliarity (HybridPlannerParams); None: yaml's.
    adaptive_phi: bool | None = None
    phi_unfamiliar: float | None = None
    # The strong oracle (method oracle): its global map also blocks ground steeper than
    # this many degrees (husky_sim's globalMap); None: the paper's map.
    oracle_max_slope: float | None = None


@lru_cache(maxsize=1)
def bringup() -> Path:
    return Path(rospkg.RosPack().get_path("hip_bringup"))  # (a crawl of ROS_PACKAGE_PATH)


def models_dir() -> Path:
    """$HIP_MODELS_DIR (set by the workspace's setup.bash: the repository's models/)."""
    import os

    if "HIP_MODELS_DIR" not in os.environ:
        raise RuntimeError("HIP_MODELS_DIR is not set: source catkin_ws/devel/setup.bash")
    return Path(os.environ["HIP_MODELS_DIR"])


def world_file(world: str) -> Path:
    return bringup() / "worlds" / f"{world}.yaml"


@lru_cache(maxsize=16)
def world_sha256(world: str) -> str:
    """sha256 of a world file: records and docs name the world version by it."""
    import hashlib

    return hashlib.sha256(world_file(world).read_bytes()).hexdigest()


def _yaml(name: str) -> dict:
    """A config file of hip_bringup (a fresh copy: callers update it)."""
    path = bringup() / "config" / name
    return copy.deepcopy(_parsed(str(path), path.stat().st_mtime_ns))


@lru_cache(maxsize=64)
def _parsed(path: str, mtime_ns: int) -> dict:
    return yaml.safe_load(Path(path).read_text()) or {}


SIMULATORS_KEPT = 4  # a campaign's seed visits four worlds at one layout


@lru_cache(maxsize=SIMULATORS_KEPT)
def _simulator(path: str, mtime_ns: int, layout: int) -> husky_sim.Simulator:
    return husky_sim.Simulator(path, layout)


def simulator(world: str, layout: int) -> husky_sim.Simulator:
    """A simulator of the world's layout, kept for the next episode of the same layout
    (building a dense world and its ray scene costs more than a reset): a worker runs the
    campaign's episodes seed by seed, ten seeds to a layout. Not for two at once."""
    path = world_file(world)
    return _simulator(str(path), path.stat().st_mtime_ns, layout)


def planner_config() -> dict:
    """hip_planner.yaml as shipped: the Navigator's defaults, before a spec's overrides."""
    return _yaml("hip_planner.yaml")


def pick_goal(sim: husky_sim.Simulator, seed: int, min_distance: float) -> tuple[float, float]:
    """A goal (map frame) for the robot the simulator just reset with `seed`: inside the
    geofence (1 m margin), at least `min_distance` from the start and 1.5 m from rigid parts."""
    start = sim.state()
    rng = np.random.default_rng(seed)
    x0, x1, y0, y1 = sim.world_info().geofence
    for _ in range(10000):
        gx, gy = rng.uniform(x0 + 1, x1 - 1), rng.uniform(y0 + 1, y1 - 1)
        if (
            math.hypot(gx - start.x, gy - start.y) >= min_distance
            and sim.rigid_clearance(gx, gy) > 1.5
        ):
            return float(gx), float(gy)
    raise ValueError(f"no goal {min_distance} m from the start for seed {seed}")


def start_and_goal(spec: EpisodeSpec, sim: husky_sim.Simulator | None = None):
    """(simulator reset to the episode's start, start state, goal in the map frame, goal in
    the odom frame). The odom frame starts at the start pose (husky_sim.yaml has no
    odometry noise), x ahead: what sim.launch's goal_x/goal_y take. `sim`, if given, is a
    simulator of the spec's world and layout to reuse (a reset rebuilds its state)."""
    if sim is None:
        sim = husky_sim.Simulator(str(world_file(spec.world)), spec.layout)
    sim.reset(spec.seed)
    start = sim.state()
    goal = pick_goal(sim, spec.seed, spec.min_goal_distance)
    goal_odom = to_robot_frame(np.array(goal[:2]), (start.x, start.y, start.yaw))
    return sim, start, goal, (float(goal_odom[0]), float(goal_odom[1]))


def lethal_cell_centres(raw_grid, map_odom) -> np.ndarray:
    """(N, 2) map-frame centres of the lethal cells of `raw_grid` (C', its origin and
    resolution, in the odom frame placed at `map_odom`)."""
    raw, origin, resolution = raw_grid
    rows, cols = np.nonzero(raw == LETHAL_COST)
    return to_world_frame(origin + resolution * (np.stack([cols, rows], 1) + 0.5), map_odom)


def touched_part_was_lethal(info, part, raw_grid, map_odom) -> bool:
    """Whether the rigid part `part` (an index of info.primitives, as a contact event
    names it) had a lethal cell of `raw_grid` (lethal_cell_centres' arguments) within half
    a cell of its footprint."""
    from hip_eval.world_stats import footprint_distance

    cells = lethal_cell_centres(raw_grid, map_odom)
    if not len(cells):
        return False
    touched = info.primitives[part]
    return bool((footprint_distance(cells, [touched]) <= 0.5 * raw_grid[2]).any())


def model_path(spec: EpisodeSpec) -> Path | None:
    """The model file an episode's method needs, or None."""
    if spec.method == "bc":
        return models_dir() / spec.bc_model
    if spec.method in ("hip", "learner"):
        return models_dir() / spec.model
    return None


@lru_cache(maxsize=1)
def _code_version() -> str:
    from hip_learner.export import code_version

    return code_version()


@lru_cache(maxsize=8)
def _model(path: str, kind: str) -> LoadedModel:
    return LoadedModel(path, kind)


@lru_cache(maxsize=4)
def _library(path: str) -> TrajectoryLibrary:
    return TrajectoryLibrary.load(path)


def _costmap_yaml(variant: str) -> dict:
    """hip_costmap.yaml with a variant's files over it ("a+b": a's, then b's), every key;
    a key that neither the costmap nor hip_costmap_node reads is refused, as the node
    warns of it (a misspelt key would silently keep its default)."""
    files = ["hip_costmap.yaml"] + [
        f"hip_costmap_{v}.yaml" for v in filter(None, variant.split("+"))
    ]
    merged = {}
    for f in files:
        merged.update(_yaml(f))
    unknown = sorted(set(merged) - set(param_names()) - set(COSTMAP_NODE_KEYS))
    if unknown:
        raise ValueError(f"{' + '.join(files)}: unknown keys {unknown}: neither the costmap's "
                         "nor hip_costmap_node's")  # fmt: skip
    return merged


def costmap_params(variant: str) -> dict:
    """The costmap's parameters of hip_costmap.yaml with a variant's files over it."""
    return {k: float(v) for k, v in _costmap_yaml(variant).items() if k in param_names()}


def grass_classifier(variant: str) -> GrassClassifier | None:
    """The variant's grass classifier (hip_costmap_node's grass_model, relative to
    models/, and grass_threshold, < 0: the model's own), or None where it names none."""
    merged = _costmap_yaml(variant)
    node = node_defaults()
    name = str(merged.get("grass_model", node["grass_model"]))
    if not name:
        return None
    path = Path(name) if Path(name).is_absolute() else models_dir() / name
    if not path.is_file():
        raise FileNotFoundError(f"costmap variant {variant!r}: grass model {path} is missing")
    return _grass_classifier(
        str(path), float(merged.get("grass_threshold", node["grass_threshold"]))
    )


@lru_cache(maxsize=4)
def _grass_classifier(path: str, threshold: float) -> GrassClassifier:
    classifier = GrassClassifier(path)
    return classifier if threshold < 0 else classifier.with_threshold(threshold)


# EpisodeSpec fields that override hip_planner.yaml's key of the same name when set.
OVERRIDES = (
    "time_limit", "cost_to_go_lookahead", "cost_to_go_weight", "adaptive_phi", "phi_unfamiliar",
)  # fmt: skip


def _planner_yaml(variant: str) -> tuple[dict, list[str]]:
    """hip_planner.yaml with each hip_planner_<name>.yaml of the variant over it, and the
    files read."""
    planner = planner_config()
    files = ["hip_planner.yaml"]
    for name in filter(None, variant.split("+")):
        planner.update(_yaml(f"hip_planner_{name}.yaml"))
        files.append(f"hip_planner_{name}.yaml")
    return planner, files


def with_phi(spec: EpisodeSpec) -> EpisodeSpec:
    """The spec with its phi stated: a HIP spec without one takes the phi of
    hip_planner.yaml and its variant, as the node does. phi is HIP's alone (Costmap-only
    forces 1, the Learner 0); the other methods' specs state DEFAULT_PHI, as every record
    did before phi followed the YAML, so that their results files still resume.

    So too where adaptive phi rises to: a HIP spec with adaptive phi and no
    phi_unfamiliar takes the YAML's (records without one ran DEFAULT_PHI_UNFAMILIAR, or
    their variant's: campaign.spec_of)."""
    if spec.method != "hip":
        return spec if spec.phi is not None else replace(spec, phi=DEFAULT_PHI)
    planner = _planner_yaml(spec.planner_variant)[0]
    phi = spec.phi if spec.phi is not None else float(planner.get("phi", DEFAULT_PHI))
    adaptive = spec.adaptive_phi if spec.adaptive_phi is not None else planner.get("adaptive_phi")
    top = spec.phi_unfamiliar
    if top is None and adaptive:
        top = float(planner.get("phi_unfamiliar", DEFAULT_PHI_UNFAMILIAR))
    return replace(spec, phi=phi, phi_unfamiliar=top)


@lru_cache(maxsize=64)
def variant_phi_unfamiliar(variant: str) -> float:
    """Where adaptive phi rose to in a record that states none: its planner variant's
    phi_unfamiliar, else DEFAULT_PHI_UNFAMILIAR (hip_planner.yaml's until campaign v6)."""
    value = DEFAULT_PHI_UNFAMILIAR
    for name in filter(None, variant.split("+")):
        value = float(_yaml(f"hip_planner_{name}.yaml").get("phi_unfamiliar", value))
    return value


def navigator_params(spec: EpisodeSpec, frame_rate_hz: float = 30.0) -> dict:
    """hip_planner.yaml's and action_space.yaml's Navigator keys with the spec's method,
    phi, seed and time limit; hold_frames count frames of the world's frame_rate_hz."""
    spec = with_phi(spec)
    planner, files = _planner_yaml(spec.planner_variant)
    # As hip_planner_node warns of them: a misspelt key would silently keep its default.
    unknown = sorted(set(planner) - set(NAVIGATOR_KEYS) - set(NODE_KEYS))
    if unknown:
        raise ValueError(f"{' + '.join(files)}: unknown keys {unknown}: neither the Navigator's "
                         "nor hip_planner_node's")  # fmt: skip
    params = {k: v for k, v in planner.items() if k in NAVIGATOR_KEYS}
    space = ActionSpace.load(bringup() / "config" / "action_space.yaml")
    params.update(speeds=list(space.speeds), yaw_rates=list(space.yaw_rates),
                  hold_frames=list(space.hold_frames))  # fmt: skip
    params.update(method=spec.method, phi=spec.phi, seed=spec.seed, frame_rate_hz=frame_rate_hz)
    for key in OVERRIDES:
        if getattr(spec, key) is not None:
            params[key] = float(getattr(spec, key))
    return params


class _CostmapNeeded(Exception):
    """The Learner's scorer refused after the first frame: its planner falls back to the
    cost grid, which an episode without a costmap does not have."""


def run_episode(
    spec: EpisodeSpec, threads: int = 1, on_replan=None, trace: bool = False, on_event=None
) -> dict:
    """Runs one episode to its end and returns its record.

    on_replan(context), if given, is called after every replan with a dict: sim,
    navigator, library, costmap, pose (odom x, y, yaw) and map_from_odom (x, y, yaw); it may
    return True to end the episode there (figures take their snapshots so).
    on_event(context), if given, is called for every simulator event with a dict: event,
    sim, navigator, mapped (a contact with a part lethal at the last replan) and
    grid_at_replan (C', its origin and resolution, as that replan saw it; None before) and
    pose_at_replan (odom x, y, yaw there). With
    `trace`, the record gains "trace": the true map-frame (x, y) at every control step.

    The LiDAR feeds only the costmap, and only HIP and Costmap-only read the grid: the
    Learner only when its scorer refuses (then costmap-only), Straight, Random, BC and
    the Oracle never (the ROS stack runs the costmap node for them all the same). For
    the others the scans are neither rendered nor inserted, which changes no decision; a
    Learner episode whose scorer refuses after the first frame runs again with the
    costmap (episodes are deterministic). Of the grid's 2 Hz updates, those that no
    replan reads before the next are skipped, camera frames are rendered when a learner
    first reads them, and LiDAR scans are taken and inserted when the grid is next
    updated (none after its last update): none of this changes a decision. A caller's
    on_replan may look at the costmap, so it is always built and updated then."""
    wall = time.time()
    spec = with_phi(spec)  # the record states the phi that ran
    builds = spec.method in ("hip", "costmap") or on_replan is not None
    try:
        return _episode(spec, threads, on_replan, trace, builds, wall, on_event)
    except _CostmapNeeded:
        return _episode(spec, threads, on_replan, trace, True, wall, on_event)


def _episode(spec, threads, on_replan, trace, builds_costmap: bool, wall: float, on_event) -> dict:
    import torch

    torch.set_num_threads(threads)
    sim, start, goal, goal_odom = start_and_goal(spec, simulator(spec.world, spec.layout))

    library = _library(str(models_dir() / "trajectory_library.csv"))
    params = navigator_params(spec, 1.0 / sim.frame_dt)
    navigator = Navigator(params, library)
    navigator.set_goal(goal_odom[0], goal_odom[1], sim.time)
    costmap_config = costmap_params(spec.costmap_variant)
    costmap = TraversabilityMap(costmap_config)
    grass = grass_classifier(spec.costmap_variant)
    if grass is not None:
        costmap.set_grass_classifier(grass)
    # What the grid gives a lethal cell (its CostGrid's max_cost, as the node passes it).
    lethal_cost = costmap_config.get("alpha", default_params()["alpha"])
    publish_rate = _yaml("hip_costmap.yaml").get("publish_rate", node_defaults()["publish_rate"])
    grid_every = round(1.0 / publish_rate / sim.frame_dt)
    if spec.method == "oracle":
        navigator.set_global_map(
            *sim.global_map(GLOBAL_MAP_RESOLUTION, float(spec.oracle_max_slope or 0.0))
        )

    # A missing or wrong model raises ModelLoadError: an evaluation must not quietly
    # become costmap-only, as the ROS stack (rightly, for a robot) would.
    model = None
    if spec.method in ("hip", "learner", "bc"):
        model = _model(str(model_path(spec)), "bc" if spec.method == "bc" else "dim")
    eta = float(_yaml("scoring_service.yaml").get("eta", 64.0))
    goal_distance = float(_yaml("control_service.yaml").get("goal_distance", 2.0))
    history = PoseHistory()
    # The latest camera frame, rendered when first read: most frames are never scored,
    # and a frame is a function of the pose it was due at alone.
    frame_rgbd: tuple[np.ndarray, np.ndarray] | None = None
    frame_pose: np.ndarray | None = None

    def observation():
        nonlocal frame_rgbd
        if frame_rgbd is None:
            if frame_pose is None:
                raise ScoringError("no camera image yet")
            rgb, depth, _ = sim.camera(frame_pose)
            frame_rgbd = (rgb, depth)
        return frame_rgbd[0], frame_rgbd[1], history.past(model.config.past)

    unfamiliarity: list[float] = []  # per scoring call
    clearance = None
    if spec.privileged:
        if spec.method not in ("hip", "learner"):
            raise ValueError(f"privileged is a diagnostic of hip and learner, not {spec.method}")
        from hip_eval.privileged import privileged_scores
        from husky_sim.clearance import ClearanceMap

        clearance = ClearanceMap(sim)

    def score(lib):
        try:
            rgb, depth, past = observation()
            scores = model.score(rgb, depth, past, lib.positions(), eta)
        except ScoringError as error:
            # Before the first camera frame the navigator waits (nothing known); a refusal
            # of a frame it has is what makes the Learner fall back on the costmap.
            if not builds_costmap and frame_pose is not None:
                raise _CostmapNeeded from error
            return f"scoring service refused: {error}"
        if model.familiarity is not None:  # as the scoring service reports it
            unfamiliarity.append(model.unfamiliarity(rgb, depth))
        if clearance is None:
            return (scores, unfamiliarity[-1]) if model.familiarity is not None else scores
        # The library is placed at the robot's pose now (true pose: no odometry noise).
        s = sim.state()
        scores = privileged_scores(scores, clearance, lib.positions(), (s.x, s.y, s.yaw))
        return (scores, unfamiliarity[-1]) if model.familiarity is not None else scores

    def control(gx, gy):
        try:
            rgb, depth, past = observation()
            return model.control(rgb, depth, past, (gx, gy), goal_distance)[2]
        except ScoringError as error:
            return f"control service refused: {error}"

    grid_clearance = None
    if spec.privileged_grid:
        if spec.method not in ("hip", "costmap"):
            raise ValueError(
                f"privileged_grid is a diagnostic of hip and costmap, not {spec.method}"
            )
        from hip_eval.privileged import grass_free_costs, grass_free_raw
        from husky_sim.clearance import ClearanceMap

        # What the privileged grid keeps: rigid parts, the slope layer's steep ground and
        # what lies outside the geofence.
        grid_clearance = ClearanceMap(
            sim, max_slope_deg=float(costmap_config.get("max_slope", 0.0))
        )

    def costs(xy):
        if grid_clearance is None:
            return costmap.costs(xy)
        return grass_free_costs(costmap.costs(xy), xy, grid_clearance, pose_of(sim.map_to_odom()))

    # Which cells of the grid the robot cannot enter, for the cost-to-go of the
    # methods with a geometric term (as hip_planner_node reads raw_cost).
    lethal = None
    wants_lethal = spec.method in ("hip", "costmap")

    # The LiDAR scans due since the grid was last updated, (base pose, LiDAR -> odom,
    # odom -> base) each: taken and inserted, in order, when the grid is next read, so
    # that those after the last read of an episode are never taken (a scan is a
    # function of the pose it was due at alone, and only updates read the map).
    scans: list[tuple[np.ndarray, np.ndarray, np.ndarray]] = []

    def insert_scans(count: int | None = None) -> None:
        # The first `count` (all) of the scans due, in order.
        for base_pose, to_odom, odom_base in scans[:count]:
            points, _, _ = sim.lidar(base_pose)
            world = (points @ to_odom[:3, :3].T + to_odom[:3, 3]).astype(np.float32)
            costmap.insert_scan(world, to_odom[:3, 3], odom_base)
        del scans[:count]

    # The grid's C' at its last update and at the last replan (what that replan saw):
    # a contact with a rigid part that was lethal there is a mapped collision.
    grid_raw = raw_at_replan = pose_at_replan = None
    due_update = None  # the scans an update made at the last 2 Hz tick would insert

    def update_grid(count: int) -> None:
        nonlocal grid_raw, lethal, due_update
        insert_scans(count)
        costmap.update_grid()
        grid_raw = (costmap.raw(), np.asarray(costmap.origin), costmap.resolution)
        if wants_lethal:
            raw = costmap.raw()
            if grid_clearance is not None:
                raw = grass_free_raw(raw, costmap.origin, costmap.resolution, grid_clearance,
                                     pose_of(sim.map_to_odom()))  # fmt: skip
            lethal = lethal_cells(raw, costmap.origin, costmap.resolution)
        due_update = None

    contacts = mapped_collisions = 0
    last_touched = -1  # the part of the last contact event
    stuck_on_mapped = None  # a stuck failure: against a part lethal at the last replan?
    info = sim.world_info()
    command = (0.0, 0.0)
    frame = 0
    have_grid = False
    min_clearance = math.inf
    learner_missing = 0
    path = []
    while navigator.active:
        state, odom = sim.state(), sim.odometry()
        if trace and frame % FRAMES_PER_CONTROL == 0:
            path.append([round(state.x, 3), round(state.y, 3)])
        history.add(sim.time, odom.x, odom.y, odom.yaw)
        min_clearance = min(min_clearance, sim.rigid_clearance(state.x, state.y))
        if frame % FRAMES_PER_CONTROL == 0:
            if due_update is not None and navigator.may_replan_at(
                sim.time, (odom.x, odom.y, odom.yaw)
            ):
                update_grid(due_update)  # the last update's grid, which this replan reads
            map_odom = pose_of(sim.map_to_odom())
            plans_before = navigator.status.replans
            command = navigator.update(
                sim.time,
                (odom.x, odom.y, odom.yaw),
                FRAMES_PER_CONTROL * sim.frame_dt,
                costmap=costs if have_grid else None,
                score=score,
                control=control,
                map_from_odom=map_odom,
                lethal=lethal,
                lethal_cost=lethal_cost,
            )
            # A plan without the learner (a wait before the first frame is no plan).
            if navigator.status.replans > plans_before and not navigator.status.learner_available:
                learner_missing += 1
            if navigator.replanned:
                raw_at_replan, pose_at_replan = grid_raw, (odom.x, odom.y, odom.yaw)
            if navigator.replanned and on_replan is not None:
                insert_scans()
                context = {"sim": sim, "navigator": navigator, "library": library,
                           "costmap": costmap, "pose": (odom.x, odom.y, odom.yaw),
                           "map_from_odom": map_odom}  # fmt: skip
                if on_replan(context):
                    break
            if not navigator.active:
                break
        result = sim.step(command[0], command[1])
        frame += 1
        if result.camera_due and model is not None:
            frame_rgbd, frame_pose = None, sim.state().pose
        if result.lidar_due and builds_costmap:
            # Into the odom frame, as hip_costmap_node's tf lookup does.
            odom_base = sim.odom_to_base()
            to_odom = odom_base @ np.linalg.inv(sim.state().pose) @ sim.lidar_pose()
            scans.append((sim.state().pose, to_odom, odom_base))
        if builds_costmap and frame % grid_every == 0:
            # Only a replan reads the grid, and updating it changes nothing else: an
            # update is made when a replan may read it (most are not: 2 Hz against 1 Hz),
            # from the scans due by now.
            due_update = None
            if on_replan is not None:
                update_grid(len(scans))
            else:
                due_update = len(scans)
            have_grid = True
        for event in result.events:
            mapped = False
            if event.type == "contact":
                contacts += 1
                last_touched = event.part
                mapped = raw_at_replan is not None and touched_part_was_lethal(
                    info, event.part, raw_at_replan, pose_of(sim.map_to_odom())
                )
                mapped_collisions += mapped
            if on_event is not None:
                on_event({"event": event, "sim": sim, "navigator": navigator,
                          "mapped": mapped, "grid_at_replan": raw_at_replan,
                          "pose_at_replan": pose_at_replan})  # fmt: skip
            if event.type == "stuck" and navigator.active and builds_costmap:
                # Against the part last touched (none: not a rigid part).
                stuck_on_mapped = raw_at_replan is not None and last_touched >= 0
                if stuck_on_mapped:
                    stuck_on_mapped = touched_part_was_lethal(
                        info, last_touched, raw_at_replan, pose_of(sim.map_to_odom())
                    )
            if event.type in husky_sim.HEURISTIC_EVENTS:
                navigator.fail(FAILURE_CODES[event.type], "collision heuristic fired")
            if event.type == "sim_fault" and navigator.active:
                navigator.fail(FAILURE_CODES["sim_fault"], f"simulator fault: {event.label}")
    status = navigator.status
    extra = {"trace": path} if trace else {}
    return {
        **asdict(spec),
        "success": status.state == "succeeded",
        "outcome": status.state,
        "failure": status.failure,
        "message": status.message,
        "time": round(status.elapsed, 3),
        "path_length": round(status.path_length, 3),
        "distance_to_goal": round(status.distance_to_goal, 3),
        "goal_distance": round(math.hypot(goal[0] - start.x, goal[1] - start.y), 3),
        "min_clearance": round(float(min_clearance), 3),
        "replans": status.replans,
        "recoveries": status.recoveries,
        "learner_missing_replans": learner_missing,
        # rigid parts touched, and of them those lethal in the grid of the last replan
        # before the touch (None: the episode built no costmap)
        "contacts": contacts,
        "mapped_collisions": mapped_collisions if builds_costmap else None,
        "stuck_on_mapped": stuck_on_mapped,
        # the learner's unfamiliarity over the episode's replans (None: not measured)
        "unfamiliarity_mean": round(float(np.mean(unfamiliarity)), 3) if unfamiliarity else None,
        "unfamiliarity_max": round(float(np.max(unfamiliarity)), 3) if unfamiliarity else None,
        # whether phi followed the unfamiliarity (the spec's adaptive_phi, else the
        # YAML's); stats.condition_name names conditions by it
        "adaptive_phi_used": spec.method == "hip" and bool(params.get("adaptive_phi", 0)),
        "start": [round(start.x, 3), round(start.y, 3), round(start.yaw, 4)],
        "goal": [round(goal[0], 3), round(goal[1], 3)],
        "wall_s": round(time.time() - wall, 2),
        "code_version": _code_version(),
        "world_sha256": world_sha256(spec.world)[:12],
        **extra,
    }
