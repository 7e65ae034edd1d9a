"""Self-supervised data collection (paper section IV, "Data collection and model learning").

The Husky drives with sticky random actions from random starts in the geofence;
a stuck / trapped / capsized event ends the episode, the samples of the seconds
before it (the sequence that led into it, `drop_before_*`) are removed, and the
robot respawns. Every 0.2 s (5 Hz) the collector keeps the odometry pose and one
RGB-D frame; an example at time t is the 10 past and 10 future positions in the
robot frame at t, the frame at t and the action held at t.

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

H = 10  # future positions (2 s at 5 Hz)
H_PAST = 10  # past positions
FRAMES_PER_STEP = 6  # 30 Hz simulator frames per 5 Hz example step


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


def chunk_path(out: Path, layout: int, chunk: int) -> Path:
    return out / f"layout{layout:04d}-chunk{chunk:04d}.npz"


def to_robot_frame(xy: np.ndarray, pose: tuple[float, float, float]) -> np.ndarray:
    """Positions (N, 2) in the odom frame -> the robot frame of pose (x, y, yaw)."""
    x, y, yaw = pose
    c, s = np.cos(yaw), np.sin(yaw)
    d = xy - np.array([x, y])
    return np.stack([c * d[:, 0] + s * d[:, 1], -s * d[:, 0] + c * d[:, 1]], axis=1)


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
    actions = space.actions()
    weights = np.tile(np.asarray(config.yaw_weights, dtype=float), len(space.speeds))
    if len(config.yaw_weights) != len(space.yaw_rates):
        raise ValueError(
            f"yaw_weights has {len(config.yaw_weights)} entries for "
            f"{len(space.yaw_rates)} yaw rates"
        )
    weights /= weights.sum()
    episode_seed = int(rng.integers(1 << 62))
    if start is None:
        sim.reset(episode_seed)
    else:
        sim.reset_at(*start, seed=episode_seed)
    samples: list[dict] = []
    hold, index, frame = 0, 0, 0
    end, drop_after = None, None
    while end is None:
        if hold == 0:
            index = int(rng.choice(len(actions), p=weights))
            hold = int(rng.integers(space.hold_frames[0], space.hold_frames[1] + 1))
        if frame % FRAMES_PER_STEP == 0:
            odom = sim.odometry()
            rgb, depth, _ = sim.camera()
            samples.append(
                {
                    "pose": (odom["x"], odom["y"], odom["yaw"]),
                    "rgb": rgb,
                    "depth": depth.astype(np.float16),
                    "action": actions[index],
                    "action_index": index,
                    "time": sim.time,
                }
            )
        result = sim.step(float(actions[index, 0]), float(actions[index, 1]))
        hold -= 1
        frame += 1
        for event in result["events"]:
            if event["type"] in ("stuck", "trapped", "capsized"):
                end = event["type"]
                drop_after = event["time"] - getattr(config, f"drop_before_{end}")
        state = sim.state()
        if end is None and not sim.inside_geofence(state["x"], state["y"]):
            end = "geofence"
        if end is None and sim.time >= config.max_episode_s:
            end = "timeout"
    keep = len(samples) if drop_after is None else sum(s["time"] <= drop_after for s in samples)
    return samples, keep, end


def collect_chunk(config: CollectorConfig, layout: int, chunk: int) -> int:
    """Collects one chunk (deterministic in layout and chunk) and writes it; returns its size."""
    import husky_sim  # the compiled core: imported in the worker process

    rng = np.random.default_rng(layout * 1_000_003 + chunk)
    space = ActionSpace.load(config.action_space)
    sim = husky_sim.Simulator(config.world, layout)
    examples: list[dict] = []
    events = {"stuck": 0, "trapped": 0, "capsized": 0, "geofence": 0, "timeout": 0}
    while len(examples) < config.examples_per_chunk:
        samples, keep, end = run_episode(sim, rng, space, config)
        events[end] += 1
        examples.extend(episode_examples(samples, keep))
    examples = examples[: config.examples_per_chunk]
    arrays = {k: np.stack([e[k] for e in examples]) for k in examples[0]}
    arrays["layout"] = np.full(len(examples), layout, dtype=np.int32)
    path = chunk_path(Path(config.out), layout, chunk)
    tmp = path.with_suffix(".tmp.npz")
    np.savez_compressed(
        tmp, **arrays, events=json.dumps({**events, "episodes": sum(events.values())})
    )
    os.replace(tmp, path)  # a chunk on disk is always complete
    return len(examples)


def _job(args):
    config, layout, chunk = args
    return collect_chunk(config, layout, chunk)


def collect(config: CollectorConfig) -> dict:
    """Collects every missing chunk with `config.workers` processes; resumable."""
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
            {"config": asdict(config), "H": H, "H_past": H_PAST, "step_s": FRAMES_PER_STEP / 30.0},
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
    with get_context("spawn").Pool(config.workers) as pool:
        for n in pool.imap_unordered(_job, jobs):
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
    }
