#!/usr/bin/env python3
"""make bench-learner-quality: does the imitative model see? The gates a model must pass.

Writes bench/results/learner_quality.json for one model (default models/dim_rgbd.pt):

- image_nll_gain: validation NLL with each example's image replaced by another
  example's, minus the NLL with its own (nats; gate >= 2). On `--val` (default
  data/val), `--val-examples` of them.
- collision_auc: at `--poses` simulator poses of development layouts 50-59 of the
  in-distribution world (or `--world`'s; only the in-distribution one's figures go
  into the model card) (sticky random driving, the collector's, one pose every
  2 s), the library placed at the robot; a trajectory "collides" when it passes
  within 0.45 m of a rigid part (ground truth, husky_sim.clearance). The AUC of
  -log q at telling colliding from free trajectories, pooled over the poses (gate
  >= 0.75); collision_auc_shuffled the same with another pose's image;
  collision_auc_per_pose the mean of each pose's own AUC.
- chosen_collision_rate: how often the model's most likely in-region trajectory
  collides (the directive region with the goal straight ahead: ends 1.5-4.5 m
  ahead, within 1 m of the heading line); random_collision_rate: a random
  in-region pick's (gate: chosen <= random / 2).
- the speed prior (the density's preference for slow futures), among the in-region
  trajectories that do not collide: logq_per_metre_free, the mean over poses of the
  least-squares slope of log q against the trajectory's length (nats per metre; negative: the model
  prefers slow futures among equally safe ones), and chosen_speed / region_speed
  (m/s, the model's pick against the median in-region trajectory); with the
  length weight that undoes the slope (length_weight = -logq_per_metre_free, the
  planner's learned_length_weight), chosen_speed_weighted and
  chosen_collision_rate_weighted.
- privileged_fraction: with `--records` (development-layout episodes of
  `learner` and `learner,privileged=1`), the Learner's closed-loop success over
  the privileged diagnostic's; null without.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import numpy as np
import torch
from sklearn.metrics import roc_auc_score
from timing import measured_at

ROOT = Path(__file__).resolve().parents[1]
REGION = {"x": (1.5, 4.5), "y": 1.0}  # the directive region for a goal straight ahead


def image_nll_gain(model, folder: Path, examples: int) -> dict:
    from hip_learner import dataset
    from hip_learner.model import image_tensor

    real, shuffled, n = 0.0, 0.0, 0
    with torch.no_grad():
        for batch in dataset.batches(folder, 100, seed=7, limit=examples, drop_last=False):
            image = image_tensor(batch["rgb"], batch["depth"], model.config)
            past, future = batch["past"].float(), batch["future"].float()
            other = torch.roll(image, 1, dims=0)  # another example's image, same batch
            real -= model.module(image, past, future).sum().item()
            shuffled -= model.module(other, past, future).sum().item()
            n += len(future)
    return {
        "val_nll": round(real / n, 3),
        "val_nll_shuffled_image": round(shuffled / n, 3),
        "image_nll_gain": round((shuffled - real) / n, 3),
        "val_examples": n,
    }


def development_poses(world: str, count: int, seed: int = 0) -> list[dict]:
    """`count` observations (rgb, depth, past, map pose) of sticky random driving on
    development layouts 50-59, one every 2 s of driving."""
    import husky_sim
    from hip_eval.episode import world_file
    from hip_learner.data import H_PAST, ActionSpace, CollectorConfig, run_episode
    from hip_learner.frames import compose, pose_of, to_robot_frame

    space_file = ROOT / "catkin_ws/src/hip_bringup/config/action_space.yaml"
    config = CollectorConfig(world=str(world_file(world)), action_space=str(space_file), out="")
    space = ActionSpace.load(space_file)
    rng = np.random.default_rng(seed)
    poses: list[dict] = []
    layout = 50
    while len(poses) < count:
        sim = husky_sim.Simulator(config.world, layout)
        for _ in range(3):  # episodes per layout visit
            samples, keep, _ = run_episode(sim, rng, space, config)
            map_odom = pose_of(sim.map_to_odom())  # noise-free odometry: one for the episode
            odom_xy = np.array([smp["pose"][:2] for smp in samples])
            for k in range(H_PAST, len(samples), 10):
                x, y, yaw = samples[k]["pose"]
                poses.append({
                    "rgb": samples[k]["rgb"],
                    "depth": samples[k]["depth"].astype(np.float32),
                    "past": to_robot_frame(odom_xy[k - H_PAST : k], (x, y, yaw)),
                    "pose": compose(map_odom, (x, y, yaw)),
                    "layout": layout,
                    "sim": sim,
                })  # fmt: skip
        layout = 50 + (layout - 49) % 10
    return poses[:count]


def collision_figures(model, library: np.ndarray, poses: list[dict]) -> dict:
    from hip_learner.frames import to_world_frame
    from husky_sim.clearance import ClearanceMap, colliding

    maps: dict[int, ClearanceMap] = {}
    scores, shuffled, labels, per_pose, chosen, random_rate = [], [], [], [], [], []
    slopes, chosen_speed, picks = [], [], []
    end = library[:, -1]
    steps = np.diff(np.concatenate([np.zeros_like(library[:, :1]), library], axis=1), axis=1)
    length = np.linalg.norm(steps, axis=2).sum(axis=1)  # m in the 2-s horizon
    region = (end[:, 0] >= REGION["x"][0]) & (end[:, 0] <= REGION["x"][1])
    region &= np.abs(end[:, 1]) <= REGION["y"]
    for k, p in enumerate(poses):
        if p["layout"] not in maps:
            maps[p["layout"]] = ClearanceMap(p["sim"])
        hit = colliding(maps[p["layout"]], to_world_frame(library, p["pose"]))
        other = poses[(k + 1) % len(poses)]
        log_q = model.score(p["rgb"], p["depth"], p["past"], library)
        log_q_other = model.score(other["rgb"], other["depth"], p["past"], library)
        scores.append(-log_q)
        shuffled.append(-log_q_other)
        labels.append(hit)
        if 0 < hit.sum() < len(hit):
            per_pose.append(roc_auc_score(hit, -log_q))
        if region.any():
            best = np.flatnonzero(region)[np.argmax(log_q[region])]
            chosen.append(hit[best])
            random_rate.append(hit[region].mean())
            chosen_speed.append(length[best] / 2.0)
            picks.append((log_q, hit))
            free = region & ~hit
            if free.sum() >= 3 and np.ptp(length[free]) > 0:
                slopes.append(np.polyfit(length[free], log_q[free], 1)[0])
    y = np.concatenate(labels)
    # The pick with the length weight that undoes the measured slope (planner
    # learned_length_weight): is it faster, and as safe?
    weight = max(0.0, -float(np.mean(slopes))) if slopes else 0.0
    tilted = [np.flatnonzero(region)[np.argmax((lq + weight * length)[region])] for lq, _ in picks]
    return {
        "poses": len(poses),
        "colliding_share": round(float(y.mean()), 3),
        "collision_auc": round(float(roc_auc_score(y, np.concatenate(scores))), 3),
        "collision_auc_shuffled": round(float(roc_auc_score(y, np.concatenate(shuffled))), 3),
        "collision_auc_per_pose": round(float(np.mean(per_pose)), 3) if per_pose else None,
        "chosen_collision_rate": round(float(np.mean(chosen)), 3),
        "random_collision_rate": round(float(np.mean(random_rate)), 3),
        "in_region_trajectories": int(region.sum()),
        "logq_per_metre_free": round(float(np.mean(slopes)), 3) if slopes else None,
        "chosen_speed": round(float(np.mean(chosen_speed)), 3),
        "region_speed": round(float(np.median(length[region]) / 2.0), 3),
        "length_weight": round(weight, 3),
        "chosen_speed_weighted": round(float(np.mean([length[b] / 2.0 for b in tilted])), 3),
        "chosen_collision_rate_weighted": round(
            float(np.mean([hit[b] for b, (_, hit) in zip(tilted, picks, strict=True)])), 3
        ),
    }


def privileged_fraction(records_file: Path | None) -> float | None:
    if records_file is None or not records_file.exists():
        return None
    from hip_eval.campaign import read_records
    from hip_eval.stats import condition_name

    rates: dict[str, list[bool]] = {}
    for r in read_records(records_file):
        if 50 <= r["layout"] <= 59:
            rates.setdefault(condition_name(r), []).append(bool(r["success"]))
    learner, privileged = rates.get("learner"), rates.get("learner,privileged=1")
    if not learner or not privileged or not any(privileged):
        return None
    return round(float(np.mean(learner) / np.mean(privileged)), 3)


GATES_HEADING = "## Quality gates"


def write_gates(card: Path, result: dict, out: Path) -> None:
    """Puts (or replaces) the gate figures in the model's card."""
    text = card.read_text()
    text = text.split("\n" + GATES_HEADING)[0].rstrip("\n") + "\n"
    keys = (
        "image_nll_gain val_nll val_nll_shuffled_image collision_auc collision_auc_shuffled "
        "collision_auc_per_pose chosen_collision_rate random_collision_rate "
        "logq_per_metre_free chosen_speed region_speed length_weight chosen_speed_weighted "
        "chosen_collision_rate_weighted privileged_fraction"
    ).split()
    shown = out.relative_to(ROOT) if out.is_relative_to(ROOT) else out
    lines = ["", GATES_HEADING, "", f"`make bench-learner-quality` ({shown}; "
             f"{result['poses']} poses of development layouts 50-59, "
             f"{result.get('val_examples', 0)} validation examples):", ""]  # fmt: skip
    lines += [f"- {k}: {result[k]}" for k in keys if result.get(k) is not None]
    lines += [
        f"- gate {name}: {'passed' if ok else 'FAILED'}" for name, ok in result["gates"].items()
    ]
    card.write_text(text + "\n".join(lines) + "\n")


def repository_path(path: Path) -> str:
    """A path as the result file records it: relative to the repository when inside it."""
    path = path.resolve()
    return str(path.relative_to(ROOT)) if path.is_relative_to(ROOT) else str(path)


def main() -> None:
    from hip_learner.inference import LoadedModel
    from hip_planner import TrajectoryLibrary

    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--model", type=Path, default=ROOT / "models" / "dim_rgbd.pt")
    parser.add_argument("--library", type=Path, default=ROOT / "models/trajectory_library.csv")
    parser.add_argument("--val", type=Path, default=ROOT / "data" / "val")
    parser.add_argument("--val-examples", type=int, default=2000)
    parser.add_argument("--world", default="in_distribution")
    parser.add_argument("--poses", type=int, default=300)
    parser.add_argument("--records", type=Path, help="development episodes (privileged_fraction)")
    parser.add_argument("--out", type=Path, default=ROOT / "bench/results/learner_quality.json")
    args = parser.parse_args()
    torch.set_num_threads(2)
    model = LoadedModel(str(args.model), "dim")
    library = np.asarray(TrajectoryLibrary.load(str(args.library)).positions(), dtype=np.float32)
    result = {"model": repository_path(args.model), "world": args.world}
    if args.val.exists():
        result.update(image_nll_gain(model, args.val, args.val_examples),
                      val=repository_path(args.val))  # fmt: skip
    result.update(collision_figures(model, library, development_poses(args.world, args.poses)))
    result["privileged_fraction"] = privileged_fraction(args.records)
    result["gates"] = {
        "image_nll_gain >= 2": result.get("image_nll_gain", -math.inf) >= 2.0,
        "collision_auc >= 0.75": result["collision_auc"] >= 0.75,
        "chosen <= random / 2": result["chosen_collision_rate"]
        <= 0.5 * result["random_collision_rate"],
    }
    result["commit"] = measured_at()
    result["command"] = "tools/run.sh python bench/bench_learner_quality.py " + " ".join(
        repository_path(Path(a)) if Path(a).exists() else a for a in sys.argv[1:]
    )
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=2) + "\n")
    card = args.model.with_suffix(".md")
    if card.exists() and args.world == "in_distribution":  # the gates are the training world's
        write_gates(card, result, args.out)
    print(json.dumps(result, indent=1))


if __name__ == "__main__":
    main()
