"""Entry points behind `make collect`, `make train`, `make library` and `make export`."""

from __future__ import annotations

import argparse
import json
from pathlib import Path


def _bringup() -> Path:
    """hip_bringup's folder (worlds, config), found the ROS way in devel and install spaces."""
    import rospkg

    try:
        return Path(rospkg.RosPack().get_path("hip_bringup"))
    except rospkg.ResourceNotFound as error:
        raise SystemExit("hip_bringup not found: source catkin_ws/devel/setup.bash") from error


BRINGUP = _bringup()
WORLDS, CONFIG = BRINGUP / "worlds", BRINGUP / "config"


def _collect(args: argparse.Namespace) -> None:
    from hip_learner.data import CollectorConfig, collect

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
    )
    print(json.dumps(collect(config)))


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
    p.set_defaults(run=_collect)

    args = parser.parse_args(argv)
    args.run(args)
