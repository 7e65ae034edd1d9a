"""Self-supervised data collection (paper section IV, "Data collection and model learning").

The Husky drives with sticky random actions from random starts in the geofence
(a share of them facing an obstacle or tall grass 1-4 m ahead, so that the data
holds the moments a planner decides in). What counts as a collision, and what is
removed before it, is `labels`:

- "ground_truth" (the simulator's default): the simulator's contact with a rigid
  part ends the episode, and every example whose future, or the `contact_margin`
  seconds after it, holds a contact is removed: the kept futures touch nothing.
  A "trapped" event (a random-walk loop, < 3 m in 10 s) ends the episode and
  removes nothing; stuck and capsized (a stall or a tip on a slope, no contact)
  remove `drop_before_*` seconds as below.
- "heuristics" (the paper's, what a real robot has): a stuck / trapped / capsized
  event ends the episode and the samples of the `drop_before_*` seconds before it
  (the sequence that led into it) are removed.

Then the robot respawns. Every 0.2 s (5 Hz) the collector keeps the odometry pose
and one RGB-D frame; an example at time t is the 10 past and 10 future positions
in the robot frame at t, the frame at t and the action held at t, with the
simulator's true map pose at t (never a model input: it lets training ask the
ground truth which other futures would have touched a rigid part, see
hip_learner.negatives). Each chunk also
counts how many of its kept futures (+ margin) touch a rigid part by the
simulator's ground truth, whichever labels removed them.

Examples are written in chunks (`<layout>-<chunk>.npz`, compressed), each chunk
drawn from its own seed, so a run that stops resumes by skipping the chunks on
disk and produces the same data as an uninterrupted one.
"""

from __future__ import annotations

import json
import os
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
import yaml

from hip_learner.frames import to_robot_frame

H = 10  # future positions (2 s at 5 Hz)
H_PAST = 10  # past positions
STEP_S = 0.2  # s between samples: 5 Hz, so H futures span the 2 s horizon
SIM_FAULT_DROP = 1.0  # s dropped before a simulator fault (a 1 m fall takes 0.45 s)


@dataclass(frozen=True)
class ActionSpace:
    speeds: tuple[float, ...]
    yaw_rates: tuple[float, ...]
    hold_frames: tuple[int, int]

    @staticmethod
    def load(path: str | Path) -> ActionSpace:
        raw = yaml.safe_load(Path(path).read_text())
        unknown = set(raw) - {"speeds", "yaw_rates", "hold_frames"}
        if unknown:
            raise ValueError(f"{path}: unknown keys {sorted(unknown)}")
        hold = tuple(int(h) for h in raw["hold_frames"])
        if len(hold) != 2 or not 0 < hold[0] <= hold[1]:
            raise ValueError(f"{path}: hold_frames must be [min, max] with 0 < min <= max")
        return ActionSpace(
            tuple(map(float, raw["speeds"])), tuple(map(float, raw["yaw_rates"])), hold
        )

    def actions(self) -> np.ndarray:
        """All (v, w) pairs, shape (A, 2), in a fixed order (speed-major)."""
        return np.array([(v, w) for v in self.speeds for w in self.yaw_rates], dtype=np.float32)


@dataclass(frozen=True)
class CollectorConfig:
    world: str
    action_space: str
    out: str
    layouts: tuple[int, ...] = tuple(range(8))
    chunks_per_layout: int = 10
    examples_per_chunk: int = 500
    max_episode_s: float = 60.0
    labels: str = "ground_truth"  # or "heuristics" (see the module doc)
    # s after a future that must hold no contact either: the robot's 1 m/s covers its
    # 0.5 m front overhang and a bush's radius in it, and a future that ends 1 s before a
    # touch is one whose next second a planner would also have to price as a collision.
    contact_margin: float = 1.0
    # Share of episodes that start facing an object (rigid part or tall grass) this far
    # (m, to its footprint) ahead; the others start at a random free pose.
    facing_share: float = 0.5
    facing_distance: tuple[float, float] = (1.0, 4.0)
    # How often each speed of the action space (0.25, 0.5, 0.75, 1 m/s) is drawn (None:
    # uniform). The directive region takes futures that end 1.5-4.5 m ahead, 0.75-1 m/s
    # over 2 s; turns, grass (70% speed) and acceleration make driven futures slower than
    # their commands: uniform speeds gave 6.5% of futures at 0.75-1.0 m/s (median 0.52),
    # these weights 26% (median 0.66), on 1,000 examples each of layouts 0-1.
    speed_weights: tuple[float, ...] | None = (0.1, 0.15, 0.25, 0.5)
    # How often each yaw rate of the action space is drawn (uniform over speeds).
    # Uniform turning makes a random walk that the trapped heuristic (3 m in 10 s)
    # ends within seconds; favouring straighter driving keeps more of the data.
    yaw_weights: tuple[float, ...] = (0.1, 0.2, 0.4, 0.2, 0.1)
    # Seconds of samples removed before each event: the event fires after its own
    # window (stuck: 4 s still, trapped: 10 s), and a future reaches 2 s ahead.
    drop_before_stuck: float = 8.0
    drop_before_trapped: float = 12.0
    drop_before_capsized: float = 4.0
    workers: int = field(default_factory=lambda: max(1, len(os.sched_getaffinity(0))))


CHUNK_GLOB = "layout*-chunk*.npz"  # a dataset folder's chunks (and chunk_path's names)


def chunk_path(out: Path, layout: int, chunk: int) -> Path:
    """Where a dataset folder keeps a layout's chunk (hip_learner.dataset reads them)."""
    return Path(out) / f"layout{layout:04d}-chunk{chunk:04d}.npz"


def chunk_files(folder: str | Path) -> list[Path]:
    """A dataset folder's finished chunks, in name order (a .tmp.npz is being written)."""
    files = sorted(Path(folder).glob(CHUNK_GLOB))
    files = [f for f in files if not f.name.endswith(".tmp.npz")]
    if not files:
        raise FileNotFoundError(f"no chunks ({CHUNK_GLOB}) in {folder}: run `make collect`")
    return files


def episode_examples(samples: list[dict], keep: int) -> list[dict]:
    """Examples from the first `keep` 5 Hz samples of an episode (past and future complete)."""
    out = []
    poses = np.array([s["pose"] for s in samples[:keep]])
    for k in range(H_PAST, keep - H):
        pose = tuple(poses[k])
        out.append(
            {
                "past": to_robot_frame(poses[k - H_PAST : k, :2], pose).astype(np.float32),
                "future": to_robot_frame(poses[k + 1 : k + 1 + H, :2], pose).astype(np.float32),
                "rgb": samples[k]["rgb"],
                "depth": samples[k]["depth"],
                "action": samples[k]["action"],
                "action_index": samples[k]["action_index"],
                "time": samples[k]["time"],
                "map_pose": np.asarray(samples[k]["map_pose"], dtype=np.float64),
            }
        )
    return out


def run_episode(
    sim,
    rng: np.random.Generator,
    space: ActionSpace,
    config: CollectorConfig,
    start: tuple[float, float, float] | None = None,
):
    """One episode of sticky random driving from a seeded (or given) start.

    Returns (samples, keep, end): the 5 Hz samples, how many of them survive the
    removal of the sequence that led into an event, and why the episode ended.
    """
    from husky_sim import HEURISTIC_EVENTS

    frames_per_step = round(STEP_S / sim.frame_dt)  # the world's frames (30 Hz: 6)
    if abs(frames_per_step * sim.frame_dt - STEP_S) > 1e-9:
        raise ValueError(f"the world's frame rate {1 / sim.frame_dt:g} Hz has no frame every "
                         f"{STEP_S} s")  # fmt: skip
    actions = space.actions()
    weights = action_weights(space, config)
    episode_seed = int(rng.integers(1 << 62))
    if start is None:
        sim.reset(episode_seed)
    else:
        sim.reset_at(*start, seed=episode_seed)
    samples: list[dict] = []
    hold, index, frame = 0, 0, 0
    end, drop_after = None, None
    ground_truth = config.labels == "ground_truth"
    while end is None:
        if hold == 0:
            index = int(rng.choice(len(actions), p=weights))
            hold = int(rng.integers(space.hold_frames[0], space.hold_frames[1] + 1))
        if frame % frames_per_step == 0:
            odom, state = sim.odometry(), sim.state()
            rgb, depth, _ = sim.camera()
            samples.append(
                {
                    "pose": (odom.x, odom.y, odom.yaw),
                    "map_pose": (state.x, state.y, state.yaw),  # ground truth
                    "rgb": rgb,
                    "depth": depth.astype(np.float16),
                    "action": actions[index],
                    "action_index": index,
                    "time": sim.time,
                    "contact": False,  # a rigid part touched before the next sample
                }
            )
        result = sim.step(float(actions[index, 0]), float(actions[index, 1]))
        hold -= 1
        frame += 1
        if result.rigid_contacts > 0:
            samples[-1]["contact"] = True
            if ground_truth:
                end = "contact"
                # Keep the samples up to `margin` before this one: the last example they
                # make (its future within them) then ends a margin before the touch.
                drop_after = samples[-1]["time"] - config.contact_margin + 1e-6
        for event in result.events:
            if end is None and event.type in HEURISTIC_EVENTS:
                end = event.type
                if not (ground_truth and end == "trapped"):
                    drop_after = event.time - getattr(config, f"drop_before_{end}")
            if end is None and event.type == "sim_fault":
                # Physics lost the body (husky_sim's bodyFault): it fell for the last
                # fraction of a second, which is no driving to learn from.
                end, drop_after = "sim_fault", event.time - SIM_FAULT_DROP
        state = sim.state()
        if end is None and not sim.inside_geofence(state.x, state.y):
            end = "geofence"
        if end is None and sim.time >= config.max_episode_s:
            end = "timeout"
    keep = len(samples) if drop_after is None else sum(s["time"] <= drop_after for s in samples)
    return samples, keep, end


def action_weights(space: ActionSpace, config: CollectorConfig) -> np.ndarray:
    """Probabilities of space.actions() (speed-major): speed weight x yaw-rate weight."""
    if len(config.yaw_weights) != len(space.yaw_rates):
        raise ValueError(
            f"yaw_weights has {len(config.yaw_weights)} entries for "
            f"{len(space.yaw_rates)} yaw rates"
        )
    speed = config.speed_weights or (1.0,) * len(space.speeds)
    if len(speed) != len(space.speeds):
        raise ValueError(f"speed_weights has {len(speed)} entries for {len(space.speeds)} speeds")
    weights = np.outer(speed, config.yaw_weights).ravel().astype(float)
    return weights / weights.sum()


def future_contacts(samples: list[dict], margin: float) -> np.ndarray:
    """Per sample k: whether a rigid part is touched within its future (the H steps after
    it) or `margin` seconds beyond: the ground truth of a collision-free future."""
    contact = np.array([s["contact"] for s in samples], dtype=bool)
    reach = H + int(round(margin / STEP_S))
    # contact[j] covers (t_j, t_j+1]: sample k's future and margin are contact[k : k + reach].
    padded = np.concatenate([contact, np.zeros(reach, dtype=bool)])
    return np.array([padded[k : k + reach].any() for k in range(len(samples))], dtype=bool)


def facing_start(sim, objects: np.ndarray, rng: np.random.Generator,
                 config: CollectorConfig, tries: int = 50):  # fmt: skip
    """A start pose (x, y, yaw) facing one of `objects` (rows x, y, footprint radius) from
    config.facing_distance away, free and inside the geofence; None if none is found."""
    for _ in range(tries):
        x, y, r = objects[rng.integers(len(objects))]
        bearing = rng.uniform(-np.pi, np.pi)
        d = r + rng.uniform(*config.facing_distance)
        sx, sy = x - d * np.cos(bearing), y - d * np.sin(bearing)
        if not sim.inside_geofence(sx, sy) or sim.rigid_clearance(sx, sy) < 0.7:
            continue
        return float(sx), float(sy), float(bearing + rng.uniform(-0.3, 0.3))
    return None


def facing_objects(sim) -> np.ndarray:
    """(N, 3) x, y, footprint radius of every rigid part and grass tuft near the ground."""
    info = sim.world_info()
    classes = info.classes
    rows = []
    for p in info.primitives:
        if p.rigid or not classes[p.class_index].rigid:  # not a canopy
            radius = p.radius if p.shape != "box" else 0.5 * min(p.length, p.width)
            base = p.base
            rows.append((base[0], base[1], radius))
    return np.array(rows, dtype=float).reshape(-1, 3)


def episode_ends() -> tuple[str, ...]:
    """How a collection episode can end, in the order chunks count them: a rigid contact,
    one of the simulator's collision heuristics, a simulator fault, leaving the geofence,
    or the time limit."""
    from husky_sim import HEURISTIC_EVENTS

    return ("contact", *HEURISTIC_EVENTS, "sim_fault", "geofence", "timeout")


def chunk_arrays(config: CollectorConfig, layout: int, chunk: int) -> tuple[dict, dict]:
    """One chunk's examples (arrays by field) and what it says of itself (events and
    statistics), deterministic in layout and chunk; nothing is written."""
    import husky_sim  # the compiled core: imported in the worker process

    rng = np.random.default_rng(layout * 1_000_003 + chunk)
    space = ActionSpace.load(config.action_space)
    wall = time.time()
    sim = husky_sim.Simulator(config.world, layout)
    objects = facing_objects(sim)
    examples: list[dict] = []
    events = {k: 0 for k in episode_ends()}
    stats = {"candidates": 0, "kept_touching": 0, "sim_s": 0.0, "facing_starts": 0}
    while len(examples) < config.examples_per_chunk:
        start = None
        if len(objects) and rng.uniform() < config.facing_share:
            start = facing_start(sim, objects, rng, config)
            stats["facing_starts"] += start is not None
        samples, keep, end = run_episode(sim, rng, space, config, start=start)
        events[end] += 1
        stats["sim_s"] += sim.time
        stats["candidates"] += max(0, len(samples) - H_PAST - H)
        new = episode_examples(samples, keep)
        touching = future_contacts(samples, config.contact_margin)
        for k, example in enumerate(new):
            example["future_contact"] = bool(touching[H_PAST + k])
        examples.extend(new)
    examples = examples[: config.examples_per_chunk]
    stats["kept_touching"] = sum(e["future_contact"] for e in examples)
    arrays = {k: np.stack([e[k] for e in examples]) for k in examples[0]}
    arrays["layout"] = np.full(len(examples), layout, dtype=np.int32)
    stats.update(kept=len(examples), wall_s=round(time.time() - wall, 2))
    stats["sim_s"] = round(stats["sim_s"], 1)
    return arrays, {**events, "episodes": sum(events.values()), **stats}


def write_chunk(path: Path, arrays: dict, summary: dict) -> int:
    """Writes a chunk atomically (a chunk on disk is always complete); returns its size."""
    tmp = path.with_suffix(".tmp.npz")
    np.savez_compressed(tmp, **arrays, events=json.dumps(summary))
    os.replace(tmp, path)
    return len(arrays["layout"])


def collect_chunk(config: CollectorConfig, layout: int, chunk: int) -> int:
    """Collects one chunk and writes it into config.out; returns its size."""
    return write_chunk(chunk_path(Path(config.out), layout, chunk),
                       *chunk_arrays(config, layout, chunk))  # fmt: skip


def _job(args):
    config, layout, chunk = args
    return collect_chunk(config, layout, chunk)


def _remote_job(args):
    """On a Ray node: the chunk's contents, for the driver to write (the node's disk is
    not the dataset's)."""
    config, layout, chunk = args
    return layout, chunk, chunk_arrays(config, layout, chunk)


def node_check(world: str, action_space: str, expected: dict[str, str]) -> None:
    """Run on each Ray node before a collection: the simulator imports and the world and
    action-space files are at the driver's paths with the driver's contents."""
    import hashlib

    import husky_sim  # noqa: F401 - the compiled core must load there

    for path in (world, action_space):
        if not Path(path).is_file():
            raise FileNotFoundError(f"no {path} (the workspace must be at the driver's path)")
        if hashlib.sha256(Path(path).read_bytes()).hexdigest() != expected[path]:
            raise ValueError(f"{path} differs from the driver's")


def collect(config: CollectorConfig, ray_address: str | None = None) -> dict:
    """Collects every missing chunk with `config.workers` processes, or on the Ray cluster
    at `ray_address` (the driver writes what the nodes collect); resumable either way."""
    from multiprocessing import get_context

    from tqdm import tqdm

    out = Path(config.out)
    out.mkdir(parents=True, exist_ok=True)
    manifest = out / "dataset.json"
    settings = {k: v for k, v in json.loads(json.dumps(asdict(config))).items() if k != "workers"}
    if manifest.exists():
        previous = json.loads(manifest.read_text())["config"]
        previous.pop("workers", None)
        if previous != settings:
            raise ValueError(
                f"{manifest}: the dataset there was collected with another "
                "configuration; resume with the same settings or use a new --out"
            )
    manifest.write_text(
        json.dumps(
            {"config": asdict(config), "H": H, "H_past": H_PAST, "step_s": STEP_S},
            indent=2,
        )
    )
    jobs = [
        (config, layout, chunk)
        for layout in config.layouts
        for chunk in range(config.chunks_per_layout)
        if not chunk_path(out, layout, chunk).exists()
    ]
    done = (len(config.layouts) * config.chunks_per_layout - len(jobs)) * config.examples_per_chunk
    start, collected = time.time(), 0
    bar = tqdm(
        total=len(config.layouts) * config.chunks_per_layout * config.examples_per_chunk,
        initial=done,
        unit="ex",
        desc="collect",
        smoothing=0.1,
    )

    def finished():
        if ray_address is None:
            with get_context("spawn").Pool(config.workers) as pool:
                yield from pool.imap_unordered(_job, jobs)
            return
        import hashlib
        from functools import partial

        from hip_learner.cluster import ray_map

        files = (config.world, config.action_space)
        expected = {f: hashlib.sha256(Path(f).read_bytes()).hexdigest() for f in files}
        check = partial(node_check, config.world, config.action_space, expected)
        for layout, chunk, contents in ray_map(_remote_job, jobs, ray_address, check):
            yield write_chunk(chunk_path(out, layout, chunk), *contents)

    for n in finished():
        collected += n
        bar.update(n)
        bar.set_postfix(rate=f"{collected / (time.time() - start):.0f} ex/s")
    bar.close()
    elapsed = time.time() - start
    return {
        "collected": collected,
        "seconds": elapsed,
        "examples_per_s": collected / elapsed if elapsed > 0 else 0.0,
        "total": done + collected,
        **dataset_stats(out),
    }


def dataset_stats(folder: str | Path) -> dict:
    """What a dataset's chunks say of themselves: episode ends, the share of kept futures
    that touch a rigid part (ground truth), how many candidate examples survive, and the
    kept examples per hour of one worker's collection."""
    totals: dict[str, float] = {}
    for path in chunk_files(folder):
        with np.load(path) as data:
            for key, value in json.loads(str(data["events"])).items():
                totals[key] = totals.get(key, 0) + value
    kept = totals.get("kept", 0)
    if not kept:  # chunks from before these counts were kept
        return {"ends": {k: v for k, v in totals.items() if k != "episodes"}}
    return {
        "ends": {k: int(totals.get(k, 0)) for k in episode_ends()},
        "episodes": int(totals["episodes"]),
        "facing_starts": int(totals["facing_starts"]),
        "kept_touching_fraction": round(totals["kept_touching"] / kept, 4),
        "kept_of_candidates": round(kept / max(1, totals["candidates"]), 3),
        "kept_per_worker_hour": round(3600 * kept / max(1e-9, totals["wall_s"])),
        "kept_per_sim_hour": round(3600 * kept / max(1e-9, totals["sim_s"])),
    }
