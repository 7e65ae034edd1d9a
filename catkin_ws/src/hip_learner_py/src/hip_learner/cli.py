"""Entry points behind `make collect`, `make train`, `make library` and `make export`."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from hip_learner.config_args import add_config_arguments, config_of


def _bringup() -> Path:
    """hip_bringup's folder (worlds, config), found the ROS way in devel and install spaces."""
    import rospkg

    try:
        return Path(rospkg.RosPack().get_path("hip_bringup"))
    except rospkg.ResourceNotFound as error:
        raise SystemExit("hip_bringup not found: source catkin_ws/devel/setup.bash") from error


BRINGUP = _bringup()
WORLDS, CONFIG = BRINGUP / "worlds", BRINGUP / "config"


# --bag's topics (hip_learner.bag.BagConfig), each a flag: what a bag records them as.
BAG_TOPICS = {
    "rgb_topic": "colour images (default /camera/rgb/image_raw)",
    "depth_topic": "depth images, 32FC1 m or 16UC1 mm (default /camera/depth/image_raw)",
    "odom_topic": "nav_msgs/Odometry for the examples' positions (default /odom)",
    "heuristics_topic": "nav_msgs/Odometry the heuristics read (default: --odom-topic)",
    "imu_topic": "sensor_msgs/Imu: roll and pitch for capsized (default /imu/data)",
    "cmd_topic": "geometry_msgs/Twist commands (default /cmd_vel)",
}

TRAIN_HELP = {
    "train": "dataset folder of training layouts",
    "val": "dataset folder of validation layouts",
    "out": "run folder (config.json, log.csv, checkpoint.pt, best.pt)",
    "kind": "dim (the imitative model) or bc",
    "modality": "rgbd, rgb or depth",
    "epochs": "planned epochs (the lr schedule's)",
    "lr_final": "last lr as a fraction of --lr",
    "grad_clip": "max gradient norm",
    "sigma": "training perturbation of the futures (m)",
    "encoder_width": "MobileNetV2 width (1.0: the paper's)",
    "encoder_input": "px the encoder sees (100: no resize)",
    "channels_last": "NCHW images (slower)",
    "mix_chunks": "chunks shuffled together into batches",
    "val_examples": "validation examples evaluated at each log point",
    "log_every": "steps between log points",
    "patience": "stop after this many epochs without gain",
    "min_improvement": "nats an epoch must gain to count (the plateau rule)",
    "actions": "BC: size of the discretised action space",
    "negatives": "library CSV: add the counterfactual-negatives term (hip_learner.negatives)",
    "negatives_per_group": "colliding and free, each",
    "negatives_margin": "nats",
    "negatives_hardest": "of each example's colliding picks, this many are those the model "
    "likes most",
    "init": "weights to start from (a run's best.pt or an exported .pt)",
    "photometric": "share of training images recoloured (hip_learner.augment; 0: none)",
}


def _collect(args: argparse.Namespace) -> None:
    from hip_learner.data import CollectorConfig, collect

    if args.bag:
        from hip_learner.bag import BagConfig, convert

        topics = {k: getattr(args, k) for k in BAG_TOPICS if getattr(args, k) is not None}
        config = BagConfig(
            bags=tuple(str(b) for b in args.bag),
            out=str(args.out),
            action_space=str(args.action_space),
            examples_per_chunk=args.examples_per_chunk,
            **topics,
        )
        print(json.dumps(convert(config)))
        return
    if "out_of_distribution" in Path(args.world).stem:
        raise SystemExit("never collect on the out-of-distribution world: it is for evaluation")
    config = CollectorConfig(
        world=str(args.world),
        action_space=str(args.action_space),
        out=str(args.out),
        layouts=tuple(args.layouts),
        chunks_per_layout=args.chunks_per_layout,
        examples_per_chunk=args.examples_per_chunk,
        workers=args.workers,
        labels=args.labels,
        facing_share=args.facing_share,
        **({"speed_weights": tuple(args.speed_weights)} if args.speed_weights else {}),
    )
    print(json.dumps(collect(config, args.ray_address)))


def _train(args: argparse.Namespace) -> None:
    from hip_learner.train import TrainConfig, train

    print(json.dumps(train(config_of(args, TrainConfig))))


def _library(args: argparse.Namespace) -> None:
    import numpy as np

    from hip_learner import dataset
    from hip_learner.library import fit_library, forward_futures, save_library

    futures = np.concatenate(
        [dataset.load_chunk(f)["future"] for f in dataset.chunk_files(args.data)]
    )
    forward = forward_futures(futures)
    library = fit_library(forward, k=args.k, seed=args.seed)
    provenance = (
        f"k-means (scikit-learn, n_init=4, seed {args.seed}) over the {len(forward)} "
        f"of {len(futures)} training futures of {args.data} that end ahead (x >= 0.1 m)"
    )
    save_library(args.out, library, [provenance])
    print(f"{args.out}: K={len(library)} from {len(forward)} of {len(futures)} futures")


def _export(args: argparse.Namespace) -> None:
    from hip_learner.release import export_run

    print(*export_run(args.run, args.out, CONFIG / "action_space.yaml"))


def _familiarity(args: argparse.Namespace) -> None:
    from hip_learner.familiarity import FamiliarityConfig, fit
    from hip_learner.inference import LoadedModel

    config = FamiliarityConfig(
        model=str(args.model), data=str(args.data), out=str(args.out), frames=args.frames,
        seed=args.seed, layer=args.layer,
    )  # fmt: skip
    print(json.dumps(fit(config, LoadedModel(config.model, "dim")), indent=2))


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(prog="python -m hip_learner", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser("collect", help="self-supervised random driving data (resumable)")
    p.add_argument("--world", type=Path, default=WORLDS / "in_distribution.yaml")
    p.add_argument("--action-space", type=Path, default=CONFIG / "action_space.yaml")
    p.add_argument("--out", type=Path, required=True, help="dataset folder (chunks + dataset.json)")
    p.add_argument(
        "--layouts",
        type=int,
        nargs="+",
        default=list(range(8)),
        help="layout seeds (training: 0-7, validation: 8-9; evaluation uses >= 100)",
    )
    p.add_argument("--chunks-per-layout", type=int, default=50)
    p.add_argument("--examples-per-chunk", type=int, default=500)
    p.add_argument("--workers", type=int, default=2)
    p.add_argument(
        "--ray-address", help="collect the chunks on this Ray cluster (docs/EVALUATION.md)"
    )
    p.add_argument(
        "--labels",
        choices=["ground_truth", "heuristics"],
        default="ground_truth",
        help="what removes colliding futures: the simulator's contacts, or the paper's "
        "stuck/trapped/capsized heuristics (what a real robot has)",
    )
    p.add_argument(
        "--facing-share",
        type=float,
        default=0.5,
        help="share of episodes starting 1-4 m from an obstacle or grass, facing it",
    )
    p.add_argument(
        "--speed-weights",
        type=float,
        nargs="+",
        help="how often each speed of the action space is drawn (default: data.py's)",
    )
    p.add_argument(
        "--bag",
        type=Path,
        nargs="+",
        help="build the chunks from these rosbags of the robot's own driving instead "
        "(hip_learner.bag: the paper's heuristics label them; no simulator)",
    )
    for key, default in BAG_TOPICS.items():
        p.add_argument("--" + key.replace("_", "-"), help=f"--bag: {default}")
    p.set_defaults(handler=_collect)

    p = sub.add_parser("train", help="train the imitative model (dim) or BC; resumable")
    from hip_learner.train import TrainConfig

    add_config_arguments(p, TrainConfig, TRAIN_HELP)
    p.set_defaults(handler=_train)

    p = sub.add_parser("library", help="K-means trajectory library from training futures")
    p.add_argument("--data", type=Path, required=True)
    p.add_argument("--out", type=Path, required=True)
    p.add_argument("--k", type=int, default=200)
    p.add_argument("--seed", type=int, default=0)
    p.set_defaults(handler=_library)

    p = sub.add_parser("export", help="TorchScript file with metadata from a training run")
    p.add_argument("--run", type=Path, required=True)
    p.add_argument("--out", type=Path, required=True)
    p.set_defaults(handler=_export)

    p = sub.add_parser(
        "familiarity", help="fit how familiar frames are to a model (hip_learner.familiarity)"
    )
    p.add_argument("--model", type=Path, required=True, help="TorchScript DIM")
    p.add_argument("--data", type=Path, required=True, help="its training data folder")
    p.add_argument("--out", type=Path, required=True, help=".npz (a .json card goes beside it)")
    p.add_argument("--frames", type=int, default=6000)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--layer", choices=["pooled", "projection"], default="pooled")
    p.set_defaults(handler=_familiarity)

    args = parser.parse_args(argv)
    args.handler(args)
