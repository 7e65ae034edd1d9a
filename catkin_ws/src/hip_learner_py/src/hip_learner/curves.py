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
        for column, style, what in [
            ("train_loss", "-", "train"),
            ("val_loss", "--", "validation"),
            ("val_shuffled_loss", ":", "validation, another example's image"),
        ]:
            # (a log point may lack a column: an epoch's end has no train loss)
            points = [(int(r["step"]), float(r[column])) for r in rows if r.get(column)]
            if points:
                ax.plot(*zip(*points, strict=True), style, label=f"{run.name} {what}")
    ax.set_xlabel("step")
    ax.set_ylabel("loss (nats)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    args.out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.out)
    print(args.out)


if __name__ == "__main__":
    main()
