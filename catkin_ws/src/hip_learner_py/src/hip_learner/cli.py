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
        labels=args.labels,
        facing_share=args.facing_share,
        **({"speed_weights": tuple(args.speed_weights)} if args.speed_weights else {}),
    )
    print(json.dumps(collect(config, args.ray_address)))


def _train(args: argparse.Namespace) -> None:
    from hip_learner.train import TrainConfig, train

    config = TrainConfig(
        train=str(args.train),
        val=str(args.val),
        out=str(args.out),
        kind=args.kind,
        modality=args.modality,
        epochs=args.epochs,
        batch_size=args.batch_size,
        lr=args.lr,
        lr_final=args.lr_final,
        grad_clip=args.grad_clip,
        sigma=args.sigma,
        seed=args.seed,
        threads=args.threads,
        encoder_width=args.encoder_width,
        encoder_input=args.encoder_input,
        channels_last=not args.no_channels_last,
        patience=args.patience,
        log_every=args.log_every,
        max_steps=args.max_steps,
        negatives=None if args.negatives is None else str(args.negatives),
        negatives_per_group=args.negatives_per_group,
        negatives_weight=args.negatives_weight,
        negatives_margin=args.negatives_margin,
        negatives_hardest=args.negatives_hardest,
        init=None if args.init is None else str(args.init),
    )
    print(json.dumps(train(config)))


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
    import csv

    import torch

    from hip_learner import dataset
    from hip_learner.data import ActionSpace
    from hip_learner.export import ETA, code_version, save_model
    from hip_learner.train import TrainConfig, build

    run = Path(args.run)
    config = TrainConfig(**json.loads((run / "config.json").read_text()))
    saved = torch.load(run / "checkpoint.pt", weights_only=False)
    model = build(config)
    best = run / "best.pt"  # the best epoch's weights; the last ones for a run cut short
    model.load_state_dict(torch.load(best) if best.exists() else saved["model"])
    rows = list(csv.DictReader(open(run / "log.csv")))
    epoch_val = saved["state"].get("epoch_val", [])
    mc = config.model_config()
    meta = {
        "kind": config.kind,
        "modality": config.modality,
        "H": mc.horizon,
        "H_past": mc.past,
        "input": {
            "rgb": "uint8 / 255",
            "depth": "m / depth_max, clamped to [0, 1]; non-finite -> 1",
            "size": [100, 100],
            "standardised_inside": {  # by the model itself, from these [0, 1] values
                "mean": model.encoder.mean.flatten().tolist(),
                "std": model.encoder.std.flatten().tolist(),
            },
        },
        "depth_max": mc.depth_max,
        "sigma": config.sigma,
        "eta": ETA,
        "dataset_size": dataset.count_examples(config.train),
        "train_data": config.train,
        "epochs": saved["state"]["epoch"],
        "steps": saved["state"]["step"],
        "train_seconds": saved["state"]["seconds"],
        "val_loss": min(epoch_val)
        if epoch_val
        else (float(rows[-1]["val_loss"]) if rows else None),
        "weights": "best epoch" if best.exists() else "last step",
        "stopped": saved["state"].get("stopped"),
        "model_config": mc.to_dict(),
        "code_version": (
            (run / "code_version.txt").read_text().strip()
            if (run / "code_version.txt").exists()
            else code_version()
        ),
    }
    if config.kind == "bc":
        meta["actions"] = ActionSpace.load(CONFIG / "action_space.yaml").actions().tolist()
    path = save_model(model, args.out, meta)
    card = Path(args.out).with_suffix(".md")
    card.write_text(model_card(path, meta, rows, config))
    print(path, card)


def model_card(path: Path, meta: dict, rows: list[dict], config) -> str:
    """The model card beside an exported model: how it was made, from its run's records."""
    import os
    import platform

    loss = "NLL (nats, perturbed futures)" if config.kind == "dim" else "cross-entropy (nats)"
    what = (
        "Deep Imitative Model q(tau | o)"
        if meta["kind"] == "dim"
        else "goal-conditioned behaviour cloning"
    )
    last = rows[-1] if rows else {}
    epochs = meta["steps"] * config.batch_size / max(meta["dataset_size"], 1)
    machine = f"{os.cpu_count()} CPU cores ({platform.processor() or platform.machine()})"
    lines = [
        f"# {path.name}",
        "",
        f"- kind: {meta['kind']} ({what}), modality {meta['modality']}",
        f"- data: {meta['dataset_size']} training examples in `{config.train}`, "
        f"validation `{config.val}`",
        f"- encoder: MobileNetV2, width {config.encoder_width}, "
        f"input {config.encoder_input} x {config.encoder_input} px"
        f"{', channels-last' if config.channels_last else ''}",
        f"- training: {meta['steps']} steps of batch {config.batch_size} ({epochs:.2f} epochs), "
        f"Adam lr {config.lr} with cosine decay to {config.lr * config.lr_final:.2g}, "
        f"gradient norm clipped to {config.grad_clip}, sigma {config.sigma}, seed {config.seed}; "
        f"stopped: {meta.get('stopped') or 'at the planned end or cut short'}; "
        f"shipped weights: {meta.get('weights', 'last step')}",
        *(
            [
                "- counterfactual negatives (hip_learner.negatives): library "
                f"`{config.negatives}`, {config.negatives_per_group} colliding and "
                f"{config.negatives_per_group} free per example, weight "
                f"{config.negatives_weight}, margin {config.negatives_margin} nats"
                + (
                    f", {config.negatives_hardest} of the colliding ones the most likely under "
                    "the model (hard negatives)"
                    if config.negatives_hardest
                    else ""
                )
                + " (the train loss includes the term; validation is NLL alone)"
            ]
            if config.negatives
            else []
        ),
        *([f"- started from the weights `{config.init}`"] if config.init else []),
        f"- {loss}: last train {last.get('train_loss', 'n/a')}, validation {meta['val_loss']}",
        f"- validation loss with another example's image at the last log point: "
        f"{last.get('val_shuffled_loss', 'n/a')} (its own image: {last.get('val_loss', 'n/a')})",
        f"- training time: {meta['train_seconds'] / 3600:.2f} h on {machine}, "
        f"{config.threads} torch threads",
        f"- code version: {meta['code_version']}",
        "",
        "Reproduce:",
        "",
        "```sh",
        "make collect",
        f"python -m hip_learner train --train {config.train} --val {config.val} --out <run> "
        f"--kind {config.kind} --modality {config.modality} --epochs {config.epochs} "
        f"--encoder-width {config.encoder_width} --encoder-input {config.encoder_input} "
        f"--batch-size {config.batch_size} --lr {config.lr} --lr-final {config.lr_final} "
        + (
            f"--negatives {config.negatives} --negatives-per-group {config.negatives_per_group} "
            f"--negatives-weight {config.negatives_weight} "
            f"--negatives-margin {config.negatives_margin} "
            + (
                f"--negatives-hardest {config.negatives_hardest} "
                if config.negatives_hardest
                else ""
            )
            if config.negatives
            else ""
        )
        + (f"--init {config.init} " if config.init else "")
        + f"--max-steps {meta['steps']}",
        f"python -m hip_learner export --run <run> --out models/{path.name}",
        "```",
        "",
    ]
    return "\n".join(lines)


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
    p.set_defaults(handler=_collect)

    p = sub.add_parser("train", help="train the imitative model (dim) or BC; resumable")
    p.add_argument("--train", type=Path, required=True, help="dataset folder of training layouts")
    p.add_argument("--val", type=Path, required=True, help="dataset folder of validation layouts")
    p.add_argument("--out", type=Path, required=True, help="run folder (checkpoint, log.csv)")
    p.add_argument("--kind", choices=["dim", "bc"], default="dim")
    p.add_argument("--modality", choices=["rgbd", "rgb", "depth"], default="rgbd")
    p.add_argument("--epochs", type=int, default=10, help="planned epochs (the lr schedule's)")
    p.add_argument("--batch-size", type=int, default=32)
    p.add_argument("--lr", type=float, default=1e-3)
    p.add_argument("--lr-final", type=float, default=0.02, help="last lr as a fraction of --lr")
    p.add_argument("--grad-clip", type=float, default=5.0, help="max gradient norm")
    p.add_argument(
        "--sigma", type=float, default=0.01, help="training perturbation of the futures (m)"
    )
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument(
        "--encoder-width", type=float, default=1.0, help="MobileNetV2 width (1.0: the paper's)"
    )
    p.add_argument(
        "--encoder-input", type=int, default=100, help="px the encoder sees (100: no resize)"
    )
    p.add_argument("--no-channels-last", action="store_true", help="NCHW images (slower)")
    p.add_argument(
        "--patience", type=int, default=2, help="stop after this many epochs without gain"
    )
    p.add_argument("--log-every", type=int, default=1000, help="steps between log points")
    p.add_argument("--max-steps", type=int, default=None)
    p.add_argument(
        "--negatives",
        type=Path,
        default=None,
        help="library CSV: add the counterfactual-negatives term (hip_learner.negatives)",
    )
    p.add_argument("--negatives-per-group", type=int, default=8, help="colliding and free, each")
    p.add_argument("--negatives-weight", type=float, default=1.0)
    p.add_argument("--negatives-margin", type=float, default=10.0, help="nats")
    p.add_argument(
        "--negatives-hardest",
        type=int,
        default=0,
        help="of each example's colliding picks, this many are those the model likes most",
    )
    p.add_argument("--init", type=Path, default=None, help="weights to start from (best.pt)")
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
