"""A run released as a model: the CLI builds the run's TrainConfig from flags whose
defaults are the dataclass's, and the export writes a model that loads, with a card
whose command gives the run's config back."""

import argparse
import shlex
from pathlib import Path

import numpy as np
import torch

from hip_learner.cli import TRAIN_HELP
from hip_learner.config_args import add_config_arguments, config_of, flags_of
from hip_learner.export import load_model
from hip_learner.release import export_run
from hip_learner.train import RunFolder, TrainConfig, train

ACTIONS = Path(__file__).resolve().parents[2] / "hip_bringup" / "config" / "action_space.yaml"


def parse(argv):
    parser = argparse.ArgumentParser()
    add_config_arguments(parser, TrainConfig, TRAIN_HELP)
    return config_of(parser.parse_args(argv), TrainConfig)


def test_flags_default_to_the_dataclass_and_give_a_config_back():
    assert parse(["--train", "a", "--val", "b", "--out", "c"]) == TrainConfig("a", "b", "c")
    config = TrainConfig("a", "b", "c", kind="bc", lr=3e-4, channels_last=False,
                         negatives="lib.csv", max_steps=7)  # fmt: skip
    assert parse(flags_of(config)) == config  # the required fields always come
    assert flags_of(TrainConfig("a", "b", "c"), skip=("out",)) == ["--train", "a", "--val", "b"]


def test_an_exported_run_loads_and_its_card_reproduces_the_config(tmp_path, write_chunks):
    write_chunks(tmp_path / "train", 64, seed=0)
    write_chunks(tmp_path / "val", 32, seed=1)
    config = TrainConfig(train=str(tmp_path / "train"), val=str(tmp_path / "val"),
                         out=str(tmp_path / "run"), modality="rgb", batch_size=16, threads=1,
                         val_examples=32, max_steps=3, lr=2e-3)  # fmt: skip
    torch.manual_seed(0)
    train(config)
    run = RunFolder(tmp_path / "run")
    assert run.checkpoint.exists() and run.config.exists() and run.log.exists()
    path, card = export_run(run.path, tmp_path / "dim_rgb.pt", ACTIONS)
    module, meta = load_model(str(path), kind="dim")
    assert meta["modality"] == "rgb" and meta["steps"] == 3
    assert meta["dataset_size"] == 64 and meta["weights"] == "last step"  # no epoch ended
    image = torch.rand(1, 3, 100, 100)
    with torch.no_grad():
        scores = module.score(image, torch.zeros(1, 10, 2), torch.zeros(4, 10, 2))
    assert np.isfinite(scores.numpy()).all()
    text = card.read_text()
    command = next(
        line for line in text.splitlines() if line.startswith("python -m hip_learner train")
    )
    argv = shlex.split(command)[4:]  # after "python -m hip_learner train"
    argv[argv.index("<run>")] = config.out
    assert parse(argv) == config


def test_a_card_names_the_run_it_started_from_in_words(tmp_path, write_chunks):
    write_chunks(tmp_path / "train", 64, seed=0)
    write_chunks(tmp_path / "val", 32, seed=1)
    common = dict(train=str(tmp_path / "train"), val=str(tmp_path / "val"), modality="rgb",
                  batch_size=16, threads=1, val_examples=32, max_steps=2)  # fmt: skip
    torch.manual_seed(0)
    train(TrainConfig(out=str(tmp_path / "first"), **common))
    first = RunFolder(tmp_path / "first")
    torch.save(torch.load(first.checkpoint, weights_only=False)["model"], first.best)
    train(TrainConfig(out=str(tmp_path / "second"), init=str(first.best), **common))
    _, card = export_run(tmp_path / "second", tmp_path / "dim_rgb.pt", ACTIONS)
    text = card.read_text()
    assert str(tmp_path) not in text.replace(common["train"], "").replace(common["val"], "")
    assert "training run `first` (not in the repository)" in text
    assert "--init '<run first>/best.pt'" in text
