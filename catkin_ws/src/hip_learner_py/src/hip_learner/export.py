"""TorchScript export of trained models, with metadata, and validated loading.

A model file (models/*.pt) is a TorchScript module with one extra file,
`hip_metadata.json`:

    format        "hip-model-v1"
    kind          "dim" (the imitative model: score / sample) or "bc" (logits)
    modality      rgbd | rgb | depth (the image channels it reads)
    H, H_past     future and past positions (5 Hz, robot frame, metres)
    input         how images are normalised (see hip_learner.model.image_tensor)
    sigma, eta    the training perturbation and the bound log q is clamped to
    dataset_size, epochs, steps, val_loss, train_seconds
    code_version  `git describe` of the code that trained it
    actions       (bc) the (v, w) of each logit

`load_model` refuses a missing file, a file without metadata, another format,
or metadata that does not match what the caller needs, naming the problem.
"""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import torch

FORMAT = "hip-model-v1"
METADATA = "hip_metadata.json"
ETA = 64.0  # paper Table I: k/2 (1 + log 2 pi sigma^2) for k = 2H = 20, sigma = 0.01: 63.7


class ModelLoadError(RuntimeError):
    """A model file that cannot be used; the message names the file and the field."""


def code_version() -> str:
    """The commit, '-dirty' when the code or the models differ from it (results files and
    documents appended to while a campaign runs do not count)."""
    here = Path(__file__).parent
    try:
        commit = subprocess.run(
            ["git", "describe", "--always"], capture_output=True, text=True, cwd=here, check=True
        ).stdout.strip()
        root = subprocess.run(
            ["git", "rev-parse", "--show-toplevel"], capture_output=True, text=True, cwd=here
        ).stdout.strip()
        changed = subprocess.run(
            ["git", "diff", "--quiet", "HEAD", "--", "catkin_ws", "models", "tools"], cwd=root
        ).returncode
    except (OSError, subprocess.CalledProcessError):
        return "unknown"
    return commit + ("-dirty" if changed else "")


def save_model(module: torch.nn.Module, path: str | Path, metadata: dict) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    scripted = torch.jit.script(module.eval())
    meta = {"format": FORMAT, "code_version": code_version(), **metadata}
    torch.jit.save(scripted, str(path), _extra_files={METADATA: json.dumps(meta, indent=2)})
    return path


def load_model(
    path: str | Path, kind: str | None = None, horizon: int | None = None, past: int | None = None
):
    """Returns (TorchScript module, metadata); raises ModelLoadError naming the problem."""
    path = Path(path)
    if not path.is_file():
        raise ModelLoadError(f"model file {path} does not exist")
    extra = {METADATA: ""}
    try:
        module = torch.jit.load(str(path), map_location="cpu", _extra_files=extra)
    except (RuntimeError, ValueError) as error:
        raise ModelLoadError(f"{path}: not a TorchScript model ({error})") from error
    if not extra[METADATA]:
        raise ModelLoadError(f"{path}: no {METADATA}: not exported by hip_learner")
    meta = json.loads(extra[METADATA])
    if meta.get("format") != FORMAT:
        raise ModelLoadError(f"{path}: format is {meta.get('format')!r}, expected {FORMAT!r}")
    for field, want in (("kind", kind), ("H", horizon), ("H_past", past)):
        if field not in meta:
            raise ModelLoadError(f"{path}: metadata lacks {field!r}")
        if want is not None and meta[field] != want:
            raise ModelLoadError(f"{path}: {field} is {meta[field]!r}, expected {want!r}")
    if meta.get("modality") not in ("rgbd", "rgb", "depth"):
        raise ModelLoadError(f"{path}: unknown modality {meta.get('modality')!r}")
    module.eval()
    return module, meta


def model_id(path: str | Path, meta: dict) -> str:
    """Identity for responses and logs: file name, content hash prefix, modality."""
    import hashlib

    digest = hashlib.sha256(Path(path).read_bytes()).hexdigest()[:8]
    return f"{Path(path).name}@{digest} {meta['modality']}"
