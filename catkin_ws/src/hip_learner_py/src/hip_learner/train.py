"""Maximum-likelihood training of the imitative model and training of the BC baseline.

`python -m hip_learner train --help`. A run folder holds `config.json`,
`log.csv` (step, epoch, learning rate, train loss, validation loss, validation
loss with shuffled images, seconds), `checkpoint.pt` (model, optimiser,
progress; written at every log point) and `best.pt` (the weights of the best
epoch by validation loss, what `export` ships); a run that stops resumes from
its checkpoint. Futures are perturbed by N(0, sigma^2) (paper Table I), which
bounds log q from above by about eta = 64.

The schedule: Adam with a cosine decay of the learning rate from `lr` to
`lr * lr_final` over the planned epochs, gradients clipped to a norm of
`grad_clip`, images standardised with the training data's per-channel
statistics, batches drawn from `mix_chunks` chunks at once (of several
layouts). Training stops after `epochs`, or earlier when the validation loss
on the whole validation set has improved by less than `min_improvement` nats
for `patience` epochs in a row (a plateau).
"""

from __future__ import annotations

import csv
import json
import math
import time
import warnings
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
import torch
from torch import nn

from hip_learner import dataset
from hip_learner.augment import PhotometricConfig, photometric
from hip_learner.model import BehaviourCloning, ImitativeModel, ModelConfig, image_tensor


@dataclass(frozen=True)
class TrainConfig:
    train: str  # dataset folder (training layouts)
    val: str  # dataset folder (validation layouts)
    out: str  # run folder
    kind: str = "dim"  # dim | bc
    modality: str = "rgbd"
    epochs: int = 10
    batch_size: int = 32
    lr: float = 1e-3
    lr_final: float = 0.02  # the learning rate at the last planned step, a fraction of lr
    grad_clip: float = 5.0  # max gradient norm
    sigma: float = 0.01  # training perturbation of the futures
    seed: int = 0
    threads: int = 2
    encoder_width: float = 1.0  # MobileNetV2 width multiplier (see bench/results/train.json)
    encoder_input: int = 100  # px the encoder sees (the image is area-resized to it)
    channels_last: bool = True  # 1.35x faster on this CPU, same numbers
    mix_chunks: int = 16  # chunks shuffled together into batches
    val_examples: int = 2000  # validation subset evaluated at each log point
    log_every: int = 1000  # steps
    patience: int = 2  # epochs without improvement before stopping
    min_improvement: float = 0.02  # nats
    max_steps: int | None = None  # stop early (tests, smoke runs)
    actions: int = 20  # BC: size of the discretised action space
    # Counterfactual negatives (hip_learner.negatives; None: the paper's NLL alone): the
    # library whose trajectories are ranked, how many colliding and free ones per
    # example, the term's weight and margin (nats).
    negatives: str | None = None
    negatives_per_group: int = 8
    negatives_weight: float = 1.0
    negatives_margin: float = 10.0
    negatives_hardest: int = 0  # of the colliding picks, the most likely ones (hard negatives)
    init: str | None = None  # weights to start from instead of random: a run's best.pt or an export
    # Photometric augmentation (hip_learner.augment): the share of training images given
    # other colours, brightness and shading; 0: none (the paper's training).
    photometric: float = 0.0

    def model_config(self) -> ModelConfig:
        return ModelConfig(
            modality=self.modality,
            encoder_width=self.encoder_width,
            encoder_input=self.encoder_input,
        )


def build(config: TrainConfig) -> nn.Module:
    model_config = config.model_config()
    if config.kind == "dim":
        return ImitativeModel(model_config)
    if config.kind == "bc":
        return BehaviourCloning(model_config, config.actions)
    raise ValueError(f"kind must be dim or bc, got {config.kind!r}")


def image_statistics(folder: str, config: TrainConfig, chunks: int = 8) -> tuple[list, list]:
    """Per-channel mean and std of image_tensor's values over a few training chunks."""
    mc = config.model_config()
    files = dataset.chunk_files(folder)
    step = max(1, len(files) // chunks)
    total = torch.zeros(mc.channels, dtype=torch.float64)
    square = torch.zeros(mc.channels, dtype=torch.float64)
    count = 0
    for f in files[::step][:chunks]:
        c = dataset.load_chunk(f)
        image = image_tensor(torch.from_numpy(c["rgb"]), torch.from_numpy(c["depth"]), mc)
        image = image.double()
        total += image.sum(dim=(0, 2, 3))
        square += (image * image).sum(dim=(0, 2, 3))
        count += image[:, 0].numel()
    mean = total / count
    std = (square / count - mean * mean).clamp_min(1e-8).sqrt().clamp_min(1e-3)
    return mean.tolist(), std.tolist()


# Which of an RGB-D image's channels (R, G, B, depth) each modality keeps.
CHANNELS_OF = {"rgbd": slice(0, 4), "rgb": slice(0, 3), "depth": slice(3, 4)}
CHANNEL_KEYS = ("encoder.mean", "encoder.std", "encoder.features.0.0.weight")


def load_initial_weights(model: nn.Module, path: str, modality: str) -> None:
    """Starts from a run's weights (best.pt) or from an exported model (what models/
    ships: a TorchScript file of the same module, so its state dict has the same keys).
    Weights of an RGB-D model may start an RGB or a depth one: the input-channel tensors
    keep that modality's channels."""
    try:
        with warnings.catch_warnings():  # torch warns that an export is a TorchScript file
            warnings.simplefilter("ignore", UserWarning)
            state = torch.load(path, weights_only=True)
    except RuntimeError as error:
        if "TorchScript" not in str(error):
            raise
        state = torch.jit.load(path, map_location="cpu").state_dict()
    own = model.state_dict()
    for key in CHANNEL_KEYS:
        if key in state and state[key].shape[1] == 4 and own[key].shape[1] != 4:
            state[key] = state[key][:, CHANNELS_OF[modality]].clone()
    try:
        model.load_state_dict(state)
    except RuntimeError as error:
        raise ValueError(f"{path}: its weights do not fit this {modality} model: {error}") from None


def learning_rate(config: TrainConfig, step: int, total_steps: int) -> float:
    """Cosine decay from lr to lr * lr_final over the planned steps."""
    progress = min(1.0, step / max(total_steps, 1))
    final = config.lr * config.lr_final
    return final + 0.5 * (config.lr - final) * (1.0 + math.cos(math.pi * progress))


def loss_of(
    model: nn.Module,
    batch: dict,
    config: TrainConfig,
    perturb: bool,
    shuffle_images=False,
    negatives=None,
    step: int = 0,
) -> torch.Tensor:
    """Mean NLL (dim) or cross-entropy (bc) of a batch; with shuffle_images each example is
    given its neighbour's image (the image's worth: that loss minus the real one); in
    training (perturb) with `config.photometric`'s share of the images recoloured; with
    `negatives` (a hip_learner.negatives.CounterfactualTerm) plus its weighted term."""
    image = image_tensor(batch["rgb"], batch["depth"], config.model_config())
    if perturb and config.photometric > 0.0 and config.modality != "depth":
        augmented = photometric(image[:, :3], PhotometricConfig(probability=config.photometric))
        image = torch.cat([augmented, image[:, 3:]], dim=1)
    if shuffle_images:
        image = image.roll(1, dims=0)
    if config.channels_last:
        image = image.contiguous(memory_format=torch.channels_last)
    past = batch["past"].float()
    future = batch["future"].float()
    if config.kind == "dim":
        if perturb:
            future = future + config.sigma * torch.randn_like(future)
        if negatives is None:
            return -model(image, past, future).mean()  # NLL in nats
        context = model.context(image, past)
        log_q = model.log_prob_given_context(future, context)
        ranking = negatives.loss(model, context, log_q, batch, step)
        return -log_q.mean() + config.negatives_weight * ranking
    goal = future[:, -1]  # goal: where this sequence went, 2 s ahead
    return nn.functional.cross_entropy(model(image, past, goal), batch["action_index"].long())


@torch.no_grad()
def validate(model: nn.Module, config: TrainConfig, limit: int | None) -> tuple[float, float]:
    """(loss, loss with shuffled images) on the first `limit` validation examples (all: None)
    in a fixed order and with fixed perturbations, so that log points compare."""
    model.eval()
    rng = torch.get_rng_state()
    torch.manual_seed(12345)
    total, shuffled, count = 0.0, 0.0, 0
    for b in dataset.batches(config.val, 100, seed=12345, limit=limit, drop_last=False):
        n = len(b["past"])
        if config.kind == "dim":  # one perturbation for both, so only the image differs
            b["future"] = b["future"].float() + config.sigma * torch.randn_like(b["future"].float())
        total += n * loss_of(model, b, config, perturb=False).item()
        shuffled += n * loss_of(model, b, config, perturb=False, shuffle_images=True).item()
        count += n
    torch.set_rng_state(rng)
    model.train()
    if count == 0:
        raise ValueError(f"no validation examples in {config.val}")
    return total / count, shuffled / count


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


@dataclass(frozen=True)
class RunFolder:
    """A training run's folder: what `train` writes and `release.export_run` reads."""

    path: Path

    @property
    def config(self) -> Path:  # the TrainConfig, as JSON
        return self.path / "config.json"

    @property
    def log(self) -> Path:  # one row per log point
        return self.path / "log.csv"

    @property
    def checkpoint(self) -> Path:  # model, optimiser and progress: where a resume starts
        return self.path / "checkpoint.pt"

    @property
    def best(self) -> Path:  # the best epoch's weights
        return self.path / "best.pt"

    @property
    def code_version(self) -> Path:  # of the code that trained it (kept on resume)
        return self.path / "code_version.txt"


def train(config: TrainConfig) -> dict:
    from tqdm import tqdm

    torch.set_num_threads(config.threads)
    out = Path(config.out)
    run = RunFolder(out)
    out.mkdir(parents=True, exist_ok=True)
    run.config.write_text(json.dumps(asdict(config), indent=2))
    version = run.code_version
    if not version.exists():
        from hip_learner.export import code_version

        version.write_text(code_version() + "\n")
    torch.manual_seed(config.seed)
    model = build(config)
    model.encoder.set_statistics(*image_statistics(config.train, config))
    if config.init is not None:
        load_initial_weights(model, config.init, config.modality)
    negatives, keys = None, dataset.KEYS
    if config.negatives is not None:
        if config.kind != "dim":
            raise ValueError("counterfactual negatives rank log q: only for kind dim")
        from hip_learner.library import load_library
        from hip_learner.negatives import CounterfactualTerm

        negatives = CounterfactualTerm(
            config.train,
            load_library(config.negatives),
            config.negatives_per_group,
            config.negatives_margin,
            config.seed,
            config.negatives_hardest,
        )
        keys = dataset.KEYS + dataset.LABEL_KEYS
    if config.channels_last:
        model.encoder.to(memory_format=torch.channels_last)
    optimiser = torch.optim.Adam(model.parameters(), lr=config.lr)
    state = {"epoch": 0, "step": 0, "seconds": 0.0, "epoch_val": [], "stopped": None}
    checkpoint = run.checkpoint
    if checkpoint.exists():
        saved = torch.load(checkpoint, weights_only=False)
        model.load_state_dict(saved["model"])
        optimiser.load_state_dict(saved["optimiser"])
        state = {**state, **saved["state"]}
        torch.set_rng_state(saved["torch_rng"])
        print(f"resuming {out} at epoch {state['epoch']}, step {state['step']}")
    log_path = run.log
    new_log = not log_path.exists()
    examples = dataset.count_examples(config.train)
    steps_per_epoch = examples // config.batch_size
    total_steps = config.epochs * steps_per_epoch
    bar = tqdm(
        total=total_steps,
        initial=state["step"],
        unit="step",
        desc=f"train {config.kind} {config.modality}",
    )
    with open(log_path, "a", newline="") as f:
        log = csv.writer(f)
        if new_log:
            log.writerow(
                ["step", "epoch", "lr", "train_loss", "val_loss", "val_shuffled_loss", "seconds"]
            )
        running = []
        start = time.time() - state["seconds"]

        def log_point(val_limit: int | None) -> tuple[float, float]:
            val, val_shuffled = validate(model, config, val_limit)
            state["seconds"] = time.time() - start
            log.writerow(
                [
                    state["step"],
                    state["epoch"],
                    f"{optimiser.param_groups[0]['lr']:.3g}",
                    f"{np.mean(running):.4f}" if running else "",
                    f"{val:.4f}",
                    f"{val_shuffled:.4f}",
                    f"{state['seconds']:.1f}",
                ]
            )
            f.flush()
            bar.set_postfix(val=f"{val:.2f}", image=f"{val_shuffled - val:.2f}")
            running.clear()
            return val, val_shuffled

        done = state["stopped"] is not None
        while state["epoch"] < config.epochs and not done:
            skip = state["step"] - state["epoch"] * steps_per_epoch  # resume inside an epoch
            batches = dataset.batches(
                config.train,
                config.batch_size,
                seed=config.seed * 1000 + state["epoch"],
                chunks_at_once=config.mix_chunks,
                skip=skip,
                keys=keys,
            )
            for batch in batches:
                for group in optimiser.param_groups:
                    group["lr"] = learning_rate(config, state["step"], total_steps)
                loss = loss_of(
                    model, batch, config, perturb=True, negatives=negatives, step=state["step"]
                )
                if not math.isfinite(loss.item()):
                    raise FloatingPointError(f"loss is {loss.item()} at step {state['step']}")
                optimiser.zero_grad()
                loss.backward()
                nn.utils.clip_grad_norm_(model.parameters(), config.grad_clip)
                optimiser.step()
                running.append(loss.item())
                state["step"] += 1
                bar.update(1)
                if state["step"] % config.log_every == 0:
                    log_point(config.val_examples)
                    save_checkpoint(checkpoint, model, optimiser, state)
                if config.max_steps is not None and state["step"] >= config.max_steps:
                    done = True
                    break
            else:
                state["epoch"] += 1
                val, _ = log_point(None)  # the whole validation set, for the plateau rule
                history = state["epoch_val"]
                if not history or val < min(history):
                    torch.save(model.state_dict(), run.best)
                history.append(val)
                if plateaued(history, config):
                    state["stopped"] = f"plateau after epoch {state['epoch']}"
                    done = True
                save_checkpoint(checkpoint, model, optimiser, state)
    bar.close()
    val, val_shuffled = validate(model, config, config.val_examples)
    state["seconds"] = time.time() - start
    save_checkpoint(checkpoint, model, optimiser, state)
    return {
        "steps": state["step"],
        "epochs": state["epoch"],
        "val_loss": val,
        "val_shuffled_loss": val_shuffled,
        "stopped": state["stopped"],
        "train_examples": examples,
        "seconds": state["seconds"],
    }


def plateaued(epoch_val: list[float], config: TrainConfig) -> bool:
    """True when none of the last `patience` epochs beat the best before them by
    `min_improvement` nats."""
    if len(epoch_val) <= config.patience:
        return False
    before = min(epoch_val[: -config.patience])
    return min(epoch_val[-config.patience :]) > before - config.min_improvement
