"""Training curves of runs as a PNG: `python -m hip_learner.curves RUN... --out X.png`."""

from __future__ import annotations

import argparse
import csv
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("runs", type=Path, nargs="+", help="run folders with log.csv")
    parser.add_argument("--out", type=Path, required=True)
    args = parser.parse_args(argv)
    fig, ax = plt.subplots(figsize=(6.5, 4), dpi=120)
    for run in args.runs:
        rows = list(csv.DictReader(open(run / "log.csv")))
        steps = [int(r["step"]) for r in rows]
        ax.plot(steps, [float(r["train_loss"]) for r in rows], label=f"{run.name} train")
        ax.plot(steps, [float(r["val_loss"]) for r in rows], "--", label=f"{run.name} validation")
    ax.set_xlabel("step (batch 32)")
    ax.set_ylabel("loss (nats)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    args.out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.out)
    print(args.out)


if __name__ == "__main__":
    main()
