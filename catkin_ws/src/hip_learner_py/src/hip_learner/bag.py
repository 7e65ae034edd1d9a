"""Training chunks from a robot's own rosbags: `python -m hip_learner collect --bag FILE...`.

The paper's point is self-supervised learning from the robot's own driving. A real
robot records rosbags and has no ground-truth contacts, so a recorded drive becomes
examples as the simulator's collector makes them with `labels="heuristics"`:

1. **Samples at 5 Hz.** Every colour frame with a depth frame stamped within
   `pair_slop` of it and an odometry message within `pair_slop` is a candidate;
   candidates are kept at least STEP_S (0.2 s) apart, less `step_tolerance`. The
   frames are decoded and resampled to the model's 100 x 100 as the scoring
   service does (hip_learner.scoring.image_arrays). A gap of more than STEP_S +
   step_tolerance between kept samples (dropped frames) ends a segment.
2. **The collision heuristics** (husky_sim.CollisionHeuristics: stuck, trapped,
   capsized, the simulator's own) run over every message of `heuristics_topic`
   (odometry; default `odom_topic`) with roll and pitch from the latest IMU
   orientation. An event ends the segment and removes its samples of the
   `drop_before_*` seconds before the event (the sequence that led into it), as
   in the simulator; the heuristics restart at the event.
3. **Examples** are made from each segment by the collector's own function
   (hip_learner.data.episode_examples): 10 past and 10 future positions in the
   robot frame, the frame, and the command held (the latest `cmd_topic` message,
   as the nearest action of the action space: only Behaviour Cloning reads it).

What a bag cannot give: the map pose (`map_pose` is NaN) and ground-truth contacts
(`future_contact` is False), so the counterfactual negatives (which ask the
ground truth) cannot be trained on bag data; maximum likelihood, BC and the
library can. Chunks are written as `layout<i>-chunk<j>.npz`, `i` numbering the
bags in the order given.
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from hip_learner.data import (
    H_PAST,
    STEP_S,
    ActionSpace,
    H,
    chunk_path,
    episode_examples,
    write_chunk,
)

_HEURISTIC_DROPS = ("stuck", "trapped", "capsized")


@dataclass(frozen=True)
class BagConfig:
    bags: tuple[str, ...]
    out: str
    action_space: str
    rgb_topic: str = "/camera/rgb/image_raw"
    depth_topic: str = "/camera/depth/image_raw"
    odom_topic: str = "/odom"
    heuristics_topic: str | None = None  # odometry the heuristics read (None: odom_topic)
    imu_topic: str = "/imu/data"
    cmd_topic: str = "/cmd_vel"
    pair_slop: float = 0.02  # s between a colour frame and its depth frame and odometry
    step_tolerance: float = 0.02  # s: samples are STEP_S apart within it
    examples_per_chunk: int = 500
    capsize_angle: float = 0.6  # rad (husky_sim's)
    # As hip_learner.data.CollectorConfig: seconds of samples removed before each event.
    drop_before_stuck: float = 8.0
    drop_before_trapped: float = 12.0
    drop_before_capsized: float = 4.0

    def __post_init__(self) -> None:
        if not self.bags:
            raise ValueError("no bag files given")
        for name in ("pair_slop", "step_tolerance"):
            if not 0.0 <= getattr(self, name) < STEP_S / 2:
                raise ValueError(
                    f"{name} must be in [0, {STEP_S / 2}) s, got {getattr(self, name)}"
                )
        if self.examples_per_chunk < 1:
            raise ValueError("examples_per_chunk must be >= 1")


def _yaw(q) -> float:
    return math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))


def _roll_pitch(q) -> tuple[float, float]:
    roll = math.atan2(2 * (q.w * q.x + q.y * q.z), 1 - 2 * (q.x * q.x + q.y * q.y))
    pitch = math.asin(max(-1.0, min(1.0, 2 * (q.w * q.y - q.z * q.x))))
    return roll, pitch


def _stamp(msg, bag_time) -> float:
    """A message's header stamp (its bag time when it has none)."""
    header = getattr(msg, "header", None)
    if header is not None and not header.stamp.is_zero():
        return header.stamp.to_sec()
    return bag_time.to_sec()


def read_bag(path: str, config: BagConfig) -> dict:
    """The messages of one bag that the conversion reads, each topic's sorted by stamp:
    {"rgb", "depth": [(t, msg)], "odom", "heuristics": [(t, x, y, yaw)],
    "imu": [(t, roll, pitch)], "cmd": [(t, v, w)]}."""
    import rosbag

    heuristics_topic = config.heuristics_topic or config.odom_topic
    topics = {config.rgb_topic, config.depth_topic, config.odom_topic, heuristics_topic,
              config.imu_topic, config.cmd_topic}  # fmt: skip
    out: dict = {k: [] for k in ("rgb", "depth", "odom", "heuristics", "imu", "cmd")}
    with rosbag.Bag(path) as bag:
        present = set(bag.get_type_and_topic_info().topics)
        missing = sorted({config.rgb_topic, config.depth_topic, config.odom_topic} - present)
        if missing:
            raise ValueError(f"{path}: no messages on {missing} (topics there: {sorted(present)})")
        for topic, msg, bag_time in bag.read_messages(topics=sorted(topics)):
            t = _stamp(msg, bag_time)
            if topic == config.rgb_topic:
                out["rgb"].append((t, msg))
            if topic == config.depth_topic:
                out["depth"].append((t, msg))
            if topic in (config.odom_topic, heuristics_topic):
                p = msg.pose.pose
                row = (t, p.position.x, p.position.y, _yaw(p.orientation))
                if topic == config.odom_topic:
                    out["odom"].append(row)
                if topic == heuristics_topic:
                    out["heuristics"].append(row)
            if topic == config.imu_topic:
                out["imu"].append((t, *_roll_pitch(msg.orientation)))
            if topic == config.cmd_topic:
                out["cmd"].append((t, msg.linear.x, msg.angular.z))
    for rows in out.values():
        rows.sort(key=lambda r: r[0])
    return out


def _nearest(times: np.ndarray, t: float) -> int:
    i = int(np.searchsorted(times, t))
    if i == len(times) or (i > 0 and t - times[i - 1] <= times[i] - t):
        return i - 1
    return i


def _latest(times: np.ndarray, t: float) -> int:
    """The index of the last time at or before t (-1: none)."""
    return int(np.searchsorted(times, t + 1e-9)) - 1


def samples_of(recording: dict, config: BagConfig) -> list[dict]:
    """The 5 Hz samples (hip_learner.data's format) of a recording, each with the
    segment it belongs to ("segment": a new one after a gap)."""
    from hip_learner.scoring import ScoringError, image_arrays

    space = ActionSpace.load(config.action_space)
    actions = space.actions()
    depth_t = np.array([t for t, _ in recording["depth"]])
    odom = np.array(recording["odom"], dtype=float).reshape(-1, 4)
    cmd = np.array(recording["cmd"], dtype=float).reshape(-1, 3)
    samples: list[dict] = []
    if not len(depth_t) or not len(odom):
        return samples  # no colour frame can be paired
    segment = 0
    for t, rgb_msg in recording["rgb"]:
        if samples and t - samples[-1]["time"] < STEP_S - config.step_tolerance:
            continue
        d = _nearest(depth_t, t)
        o = _nearest(odom[:, 0], t)
        if abs(depth_t[d] - t) > config.pair_slop or abs(odom[o, 0] - t) > config.pair_slop:
            continue
        try:
            rgb, depth = image_arrays(rgb_msg, recording["depth"][d][1])
        except ScoringError:
            continue  # a frame the scoring service would refuse is no example either
        if samples and t - samples[-1]["time"] > STEP_S + config.step_tolerance:
            segment += 1
        c = _latest(cmd[:, 0], t) if len(cmd) else -1
        command = cmd[c, 1:] if c >= 0 else np.zeros(2)
        index = int(np.argmin(((actions - command[None, :]) ** 2).sum(axis=1)))
        samples.append(
            {
                "pose": tuple(odom[o, 1:]),
                "map_pose": (math.nan, math.nan, math.nan),  # a robot has no ground truth
                "rgb": rgb,
                "depth": depth.astype(np.float16),
                "action": actions[index],
                "action_index": index,
                "time": t,
                "contact": False,
                "segment": segment,
            }
        )
    return samples


def heuristic_events(recording: dict, config: BagConfig) -> list:
    """husky_sim.CollisionHeuristics over the recording's odometry and IMU: the events
    (type, time), the heuristics restarted at each one."""
    from husky_sim import CollisionHeuristics

    heuristics = CollisionHeuristics(config.capsize_angle)
    imu = np.array(recording["imu"], dtype=float).reshape(-1, 3)
    rows = recording["heuristics"]
    events = []
    if rows:
        heuristics.reset(rows[0][0], rows[0][1], rows[0][2])
    for t, x, y, _ in rows:
        i = _latest(imu[:, 0], t) if len(imu) else -1
        roll, pitch = (imu[i, 1], imu[i, 2]) if i >= 0 else (0.0, 0.0)
        for event in heuristics.update(t, x, y, roll, pitch):
            events.append((event.type, event.time))
            heuristics.reset(t, x, y)
    return events


def examples_of(recording: dict, config: BagConfig) -> tuple[list[dict], dict]:
    """The examples of one recording and what happened in it: events by type, samples,
    segments."""
    samples = samples_of(recording, config)
    events = heuristic_events(recording, config)
    # Segments end at gaps and at events; an event removes its drop_before_* seconds.
    ends = sorted(events, key=lambda e: e[1])
    pieces: list[list[dict]] = []
    keep: list[int] = []
    current: list[dict] = []

    def end_piece(event=None):
        nonlocal current
        if event is None:
            keep.append(len(current))
        else:
            drop_after = event[1] - getattr(config, f"drop_before_{event[0]}")
            keep.append(sum(c["time"] <= drop_after for c in current))
        pieces.append(current)
        current = []

    e = 0
    for s in samples:
        while e < len(ends) and ends[e][1] < s["time"]:  # an event before this sample
            end_piece(ends[e])
            e += 1
        if current and s["segment"] != current[-1]["segment"]:
            end_piece()
        current.append(s)
    end_piece(ends[e] if e < len(ends) else None)  # the last piece, ended by an event or not
    examples = []
    for piece, k in zip(pieces, keep, strict=True):
        for example in episode_examples(piece, k):
            example["future_contact"] = False  # unknown: no ground truth on a robot
            examples.append(example)
    counts = {kind: sum(1 for k, _ in events if k == kind) for kind in _HEURISTIC_DROPS}
    return examples, {
        **counts,
        "samples": len(samples),
        "segments": len([p for p in pieces if p]),
        "kept": len(examples),
    }


def convert(config: BagConfig) -> dict:
    """Writes every bag's examples into config.out as chunks (and dataset.json); returns
    per-bag summaries. Whatever `train`, `library` and `export` read is there."""
    out = Path(config.out)
    out.mkdir(parents=True, exist_ok=True)
    summaries = []
    total = 0
    for i, path in enumerate(config.bags):
        examples, summary = examples_of(read_bag(path, config), config)
        chunks = 0
        for j in range(0, len(examples), config.examples_per_chunk):
            part = examples[j : j + config.examples_per_chunk]
            arrays = {k: np.stack([e[k] for e in part]) for k in part[0]}
            arrays["layout"] = np.full(len(part), i, dtype=np.int32)
            write_chunk(chunk_path(out, i, chunks), arrays, {**summary, "bag": str(path)})
            chunks += 1
        total += len(examples)
        summaries.append({"bag": str(path), **summary, "chunks": chunks})
    manifest = {"config": asdict(config), "H": H, "H_past": H_PAST, "step_s": STEP_S,
                "labels": "heuristics", "source": "rosbag", "bags": summaries}  # fmt: skip
    (out / "dataset.json").write_text(json.dumps(manifest, indent=2))
    return {"examples": total, "bags": summaries}
