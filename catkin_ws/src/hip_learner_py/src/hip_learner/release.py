"""A training run released as a model file: its metadata, the TorchScript export and the
model card beside it (`python -m hip_learner export --run RUN --out models/NAME.pt`)."""

from __future__ import annotations

import csv
import dataclasses
import json
from pathlib import Path

import torch

from hip_learner import dataset
from hip_learner.config_args import flags_of
from hip_learner.data import ActionSpace
from hip_learner.export import ETA, code_version, save_model
from hip_learner.train import RunFolder, TrainConfig, build


def export_run(
    run_path: str | Path, out: str | Path, action_space: str | Path
) -> tuple[Path, Path]:
    """Exports a run's best weights (its last ones for a run cut short) to `out` with
    their metadata, and writes the model card (`out` with .md). `action_space`: the
    file whose (v, w) a BC model's logits are."""
    run = RunFolder(Path(run_path))
    config = TrainConfig(**json.loads(run.config.read_text()))
    saved = torch.load(run.checkpoint, weights_only=False)
    model = build(config)
    model.load_state_dict(torch.load(run.best) if run.best.exists() else saved["model"])
    with open(run.log) as f:
        rows = list(csv.DictReader(f))
    meta = run_metadata(run, config, model, saved["state"], rows)
    if config.kind == "bc":
        meta["actions"] = ActionSpace.load(action_space).actions().tolist()
    path = save_model(model, out, meta)
    card = Path(out).with_suffix(".md")
    card.write_text(model_card(path, meta, rows, config))
    return path, card


def run_metadata(run: RunFolder, config: TrainConfig, model, state: dict, rows: list[dict]) -> dict:
    """hip_learner.export's metadata of a run's model: what it reads and how it was made."""
    epoch_val = state.get("epoch_val", [])
    mc = config.model_config()
    return {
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
        "epochs": state["epoch"],
        "steps": state["step"],
        "train_seconds": state["seconds"],
        "val_loss": min(epoch_val)
        if epoch_val
        else (float(rows[-1]["val_loss"]) if rows else None),
        "weights": "best epoch" if run.best.exists() else "last step",
        "stopped": state.get("stopped"),
        "model_config": mc.to_dict(),
        "code_version": (
            run.code_version.read_text().strip() if run.code_version.exists() else code_version()
        ),
    }


def _run_of(init: str) -> Path | None:
    """The run folder whose best.pt `init` is, if it is one (runs stay out of the
    repository, so a card names them in words)."""
    path = Path(init)
    return (
        path.parent if path.name == "best.pt" and (path.parent / "config.json").exists() else None
    )


def _init_words(init: str) -> str:
    run = _run_of(init)
    if run is None:
        return f"the weights `{init}`"
    return f"the best weights of the training run `{run.name}` (not in the repository)"


def _shown(config: TrainConfig) -> TrainConfig:
    """The config as a card's command shows it: a run's weights by the run's name."""
    run = _run_of(config.init) if config.init else None
    if run is None:
        return config
    return dataclasses.replace(config, init=f"'<run {run.name}>/best.pt'")


def model_card(path: Path, meta: dict, rows: list[dict], config: TrainConfig) -> str:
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
        *(
            [
                f"- photometric augmentation (hip_learner.augment): {config.photometric:.0%} of "
                "the training images recoloured (hue, saturation, white balance, brightness, "
                "contrast, shading, noise; depth untouched)"
            ]
            if config.photometric > 0.0
            else []
        ),
        *([f"- started from {_init_words(config.init)}"] if config.init else []),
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
        " ".join(
            [
                "python -m hip_learner train",
                *flags_of(_shown(config), always=("kind", "modality"), skip=("out", "max_steps")),
                "--out <run> --max-steps",
                str(meta["steps"]),
            ]
        ),
        f"python -m hip_learner export --run <run> --out models/{path.name}",
        "```",
        "",
    ]
    return "\n".join(lines)
