#!/usr/bin/env python3
"""make bench-train: training steps of the imitative model per second, by configuration.

Writes bench/results/train.json. Every configuration trains the same freshly
initialised RGB-D model (seed 0) on the same batches of 32 (two threads, as
`make train`), measured in one run so that the ratios hold on a noisy machine:

- fp32: the paper's network as first trained here (width 1, 100 px, NCHW, float32);
- channels_last: the image and the encoder in channels-last memory format;
- bf16: the forward pass under CPU bfloat16 autocast (the flow's log-likelihood
  stays float32);
- channels_last_bf16: both;
- encoder widths: MobileNetV2 with width_mult 0.5 and 0.35 (fp32), alone and
  with channels_last, and the narrowest in batches of 64 (the same examples);
- the narrowest channels-last encoder under torch.compile (inductor; the
  first steps, which compile, are left out as every configuration's are);
- the narrowest channels-last encoder on the image area-resized to 64 px, and
  `shipped`: that in batches of 64 (what `make train` runs).

With `--data FOLDER` (default data/train when it exists) the batches are real
examples and each configuration also reports the mean training NLL of its last
100 of `--steps` steps; otherwise the batches are random and only speed is
reported. `speedup` is examples_per_s of each configuration over fp32's.
"""

from __future__ import annotations

import argparse
import itertools
import json
import time
from pathlib import Path

import torch
from timing import measured_at

from hip_learner import dataset
from hip_learner.model import ImitativeModel, ModelConfig, image_tensor

ROOT = Path(__file__).resolve().parents[1]
CONFIGS = {
    "fp32": {},
    "channels_last": {"channels_last": True},
    "bf16": {"bf16": True},
    "channels_last_bf16": {"channels_last": True, "bf16": True},
    "width_0.5": {"width": 0.5},
    "width_0.35": {"width": 0.35},
    "channels_last_width_0.5": {"channels_last": True, "width": 0.5},
    "channels_last_width_0.35": {"channels_last": True, "width": 0.35},
    "channels_last_width_0.35_batch64": {"channels_last": True, "width": 0.35, "batch": 64},
    "channels_last_width_0.35_compiled": {"channels_last": True, "width": 0.35, "compiled": True},
    "channels_last_width_0.35_input_64": {"channels_last": True, "width": 0.35, "input": 64},
    "shipped": {"channels_last": True, "width": 0.35, "input": 64, "batch": 64},
}


def random_batches(n: int, batch: int):
    g = torch.Generator().manual_seed(0)
    for _ in range(n):
        yield {
            "rgb": torch.randint(0, 256, (batch, 100, 100, 3), dtype=torch.uint8, generator=g),
            "depth": 30 * torch.rand(batch, 100, 100, generator=g),
            "past": torch.randn(batch, 10, 2, generator=g),
            "future": torch.randn(batch, 10, 2, generator=g).cumsum(1) * 0.2,
        }


def run(name: str, batches: list[dict], channels_last=False, bf16=False, width=1.0,
        batch=32, compiled=False, input=100) -> dict:  # fmt: skip
    if batch != 32:  # the same examples in batches of `batch` (a multiple of 32)
        group = batch // 32
        batches = [{k: torch.cat([b[k] for b in batches[i : i + group]]) for k in batches[0]}
                   for i in range(0, len(batches) - group + 1, group)]  # fmt: skip
    torch.manual_seed(0)
    config = ModelConfig(encoder_width=width, encoder_input=input)
    model = ImitativeModel(config)
    if channels_last:
        model.encoder = model.encoder.to(memory_format=torch.channels_last)
    if compiled:  # torch.compile (inductor) of the encoder; its compile time is left out below
        model.encoder = torch.compile(model.encoder)
    optimiser = torch.optim.Adam(model.parameters(), lr=1e-3)
    losses, times = [], []
    for k, batch in enumerate(batches):
        start = time.perf_counter()
        image = image_tensor(batch["rgb"], batch["depth"], config)
        if channels_last:
            image = image.contiguous(memory_format=torch.channels_last)
        future = batch["future"].float() + 0.01 * torch.randn_like(batch["future"].float())
        with torch.autocast("cpu", dtype=torch.bfloat16, enabled=bf16):
            context = model.context(image, batch["past"].float())
        loss = -model.log_prob_given_context(future, context.float()).mean()
        optimiser.zero_grad()
        loss.backward()
        optimiser.step()
        if k >= 3:  # warm-up steps left out
            times.append(time.perf_counter() - start)
        losses.append(loss.item())
    n = len(batches[0]["past"])
    return {
        "examples_per_s": round(n * len(times) / sum(times), 1),
        "final_train_nll": round(sum(losses[-100:]) / len(losses[-100:]), 3),
        "parameters": sum(p.numel() for p in model.parameters()),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    default = ROOT / "data" / "train"
    parser.add_argument("--data", type=Path, default=default if default.exists() else None)
    parser.add_argument("--steps", type=int, default=None, help="per configuration")
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--out", type=Path, default=ROOT / "bench" / "results" / "train.json")
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    steps = args.steps or (400 if args.data else 23)
    if args.data:
        source = f"{args.data} ({steps} real batches of 32, the same for each configuration)"
        batches = list(itertools.islice(dataset.batches(args.data, 32, seed=0), steps))
    else:
        source = f"random batches ({steps} of 32): speed only"
        batches = list(random_batches(steps, 32))
    results = {name: run(name, batches, **options) for name, options in CONFIGS.items()}
    base = results["fp32"]["examples_per_s"]
    for r in results.values():
        r["speedup"] = round(r["examples_per_s"] / base, 2)
        if not args.data:
            r.pop("final_train_nll")
    result = {
        "examples_per_s_fp32": base,
        "examples_per_s_bf16": results["bf16"]["examples_per_s"],
        "speedup": results["shipped"]["speedup"],  # of what make train runs, over fp32
        "shipped": CONFIGS["shipped"],
        "configurations": results,
        "batches": source,
        "threads": args.threads,
        "cpu_bf16": "avx512_bf16" in Path("/proc/cpuinfo").read_text(),
        "cpu_amx": "amx_bf16" in Path("/proc/cpuinfo").read_text(),
        "commit": measured_at(),
        "command": "make bench-train",
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=2) + "\n")
    print(json.dumps(result, indent=1))


if __name__ == "__main__":
    main()
