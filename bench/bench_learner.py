#!/usr/bin/env python3
"""make bench-learner: one scoring of K = 200 trajectories, batched against one at a time.

Writes bench/results/learner.json. The model is models/dim_rgbd.pt when it
exists, else a freshly initialised imitative model of the same architecture
exported the same way (the timing does not depend on the weights). One thread.

- score_k200_ms: TorchScript `score` of 200 trajectories for one observation,
  the image encoded once (what the scoring service does per request).
- naive_loop_ms: the same 200 trajectories scored one call each, same run.
"""

from __future__ import annotations

import json
import tempfile
from pathlib import Path

import torch
from timing import measured_at, median_ms

from hip_learner.export import load_model, save_model
from hip_learner.model import ImitativeModel, ModelConfig

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    torch.set_num_threads(1)
    shipped = ROOT / "models" / "dim_rgbd.pt"
    if shipped.exists():
        path, source = shipped, str(shipped.relative_to(ROOT))
    else:
        path = Path(tempfile.mkdtemp()) / "dim_rgbd_untrained.pt"
        save_model(
            ImitativeModel(ModelConfig()),
            path,
            {"kind": "dim", "modality": "rgbd", "H": 10, "H_past": 10},
        )
        source = "untrained model of the shipped architecture (no models/dim_rgbd.pt yet)"
    model, meta = load_model(path, kind="dim")
    image = torch.rand(1, 4, 100, 100)
    past = torch.randn(1, meta["H_past"], 2)
    trajectories = torch.randn(200, meta["H"], 2)
    with torch.no_grad():
        batched = median_ms(lambda: model.score(image, past, trajectories), 30)
        naive = median_ms(lambda: [model.score(image, past, t[None]) for t in trajectories], 3)
    result = {
        "score_k200_ms": round(batched, 2),
        "naive_loop_ms": round(naive, 1),
        "speedup": round(naive / batched, 1),
        "target": {"score_k200_ms": "<= 20"},
        "model": source,
        "threads": 1,
        "commit": measured_at(),
        "command": "make bench-learner",
    }
    out = ROOT / "bench" / "results" / "learner.json"
    out.write_text(json.dumps(result, indent=2) + "\n")
    print(json.dumps(result))


if __name__ == "__main__":
    main()
