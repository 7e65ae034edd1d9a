"""Maximum-likelihood training of the imitative model and training of the BC baseline.

`python -m hip_learner train --help`. A run folder holds `config.json`,
`log.csv` (step, epoch, train loss, validation loss, seconds) and
`checkpoint.pt` (model, optimiser, progress); a run that stops resumes from
its checkpoint. Futures are perturbed by N(0, sigma^2) (paper Table I), which
bounds log q from above by about eta = 64.
"""

from __future__ import annotations

import csv
import json
import math
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
import torch
from torch import nn

from hip_learner import dataset
from hip_learner.model import BehaviourCloning, ImitativeModel, ModelConfig, image_tensor


@dataclass(frozen=True)
class TrainConfig:
    train: str  # dataset folder (training layouts)
    val: str  # dataset folder (validation layouts)
    out: str  # run folder
    kind: str = "dim"  # dim | bc
    modality: str = "rgbd"
    epochs: int = 4
    batch_size: int = 32
    lr: float = 1e-3
    sigma: float = 0.01  # training perturbation of the futures
    seed: int = 0
    threads: int = 2
    val_examples: int = 2000  # validation subset evaluated at each log point
    log_every: int = 500  # steps
    max_steps: int | None = None  # stop early (tests, smoke runs)
    actions: int = 20  # BC: size of the discretised action space


def build(config: TrainConfig) -> nn.Module:
    model_config = ModelConfig(modality=config.modality)
    if config.kind == "dim":
        return ImitativeModel(model_config)
    if config.kind == "bc":
        return BehaviourCloning(model_config, config.actions)
    raise ValueError(f"kind must be dim or bc, got {config.kind!r}")


def loss_of(model: nn.Module, batch: dict, config: TrainConfig, perturb: bool) -> torch.Tensor:
    mc = ModelConfig(modality=config.modality)
    image = image_tensor(batch["rgb"], batch["depth"], mc)
    past = batch["past"].float()
    future = batch["future"].float()
    if config.kind == "dim":
        if perturb:
            future = future + config.sigma * torch.randn_like(future)
        return -model(image, past, future).mean()  # NLL in nats
    goal = future[:, -1]  # goal: where this sequence went, 2 s ahead
    return nn.functional.cross_entropy(model(image, past, goal), batch["action_index"].long())


@torch.no_grad()
def validate(model: nn.Module, config: TrainConfig) -> float:
    model.eval()
    total, count = 0.0, 0
    for b in dataset.batches(
        config.val, 100, seed=12345, limit=config.val_examples, drop_last=False
    ):
        n = len(b["past"])
        total += n * loss_of(model, b, config, perturb=True).item()
        count += n
    model.train()
    if count == 0:
        raise ValueError(f"no validation examples in {config.val}")
    return total / count


def save_checkpoint(path: Path, model: nn.Module, optimiser, state: dict) -> None:
    torch.save(
        {
            "model": model.state_dict(),
            "optimiser": optimiser.state_dict(),
            "state": state,
            "torch_rng": torch.get_rng_state(),
        },
        path,
    )


def train(config: TrainConfig) -> dict:
    from tqdm import tqdm

    torch.set_num_threads(config.threads)
    out = Path(config.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "config.json").write_text(json.dumps(asdict(config), indent=2))
    version = out / "code_version.txt"  # of the code that trained it (kept on resume)
    if not version.exists():
        from hip_learner.export import code_version

        version.write_text(code_version() + "\n")
    torch.manual_seed(config.seed)
    model = build(config)
    optimiser = torch.optim.Adam(model.parameters(), lr=config.lr)
    state = {"epoch": 0, "step": 0, "seconds": 0.0}
    checkpoint = out / "checkpoint.pt"
    if checkpoint.exists():
        saved = torch.load(checkpoint, weights_only=False)
        model.load_state_dict(saved["model"])
        optimiser.load_state_dict(saved["optimiser"])
        state = saved["state"]
        torch.set_rng_state(saved["torch_rng"])
        print(f"resuming {out} at epoch {state['epoch']}, step {state['step']}")
    log_path = out / "log.csv"
    new_log = not log_path.exists()
    examples = dataset.count_examples(config.train)
    steps_per_epoch = examples // config.batch_size
    bar = tqdm(
        total=config.epochs * steps_per_epoch,
        initial=state["step"],
        unit="step",
        desc=f"train {config.kind} {config.modality}",
    )
    with open(log_path, "a", newline="") as f:
        log = csv.writer(f)
        if new_log:
            log.writerow(["step", "epoch", "train_loss", "val_loss", "seconds"])
        running = []
        start = time.time() - state["seconds"]
        done = False
        while state["epoch"] < config.epochs and not done:
            skip = state["step"] - state["epoch"] * steps_per_epoch  # resume inside an epoch
            for k, batch in enumerate(
                dataset.batches(
                    config.train, config.batch_size, seed=config.seed * 1000 + state["epoch"]
                )
            ):
                if k < skip:
                    continue
                loss = loss_of(model, batch, config, perturb=True)
                if not math.isfinite(loss.item()):
                    raise FloatingPointError(f"loss is {loss.item()} at step {state['step']}")
                optimiser.zero_grad()
                loss.backward()
                optimiser.step()
                running.append(loss.item())
                state["step"] += 1
                bar.update(1)
                if state["step"] % config.log_every == 0:
                    val = validate(model, config)
                    state["seconds"] = time.time() - start
                    log.writerow(
                        [
                            state["step"],
                            state["epoch"],
                            f"{np.mean(running):.4f}",
                            f"{val:.4f}",
                            f"{state['seconds']:.1f}",
                        ]
                    )
                    f.flush()
                    bar.set_postfix(train=f"{np.mean(running):.2f}", val=f"{val:.2f}")
                    running = []
                    save_checkpoint(checkpoint, model, optimiser, state)
                if config.max_steps is not None and state["step"] >= config.max_steps:
                    done = True
                    break
            else:
                state["epoch"] += 1
    bar.close()
    val = validate(model, config)
    state["seconds"] = time.time() - start
    save_checkpoint(checkpoint, model, optimiser, state)
    return {
        "steps": state["step"],
        "epochs": state["epoch"],
        "val_loss": val,
        "train_examples": examples,
        "seconds": state["seconds"],
    }
