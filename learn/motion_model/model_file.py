"""A trained motion model on disk: one versioned file (written by `bristle motion train`).

The file is a torch archive (`torch.save`, read back with `weights_only=True`, so loading
runs no code) of one dictionary: the format name and version, the network's description
and weights, the normaliser, the decoder variance, the latent mixture samples are drawn
from, the training settings and seed, the split (training and held-out indices into the
motion file), the data's size and sha256, the held-out figures and the loss per epoch.
Loading checks the format, version and architecture before any weight
is used and names the file and what was expected; a file from another model or version is
refused, never half-read.
"""

from __future__ import annotations

from dataclasses import asdict
from pathlib import Path

import numpy as np
import torch

from common.atomic import atomic_path
from learn.model_files import ModelFileError
from learn.motion_model.latent_mixture import LatentMixture
from learn.motion_model.network import ARCHITECTURE, MotionVAE, MotionVAEConfig
from learn.motion_model.representation import Normaliser
from learn.motion_model.trained import TrainedMotionModel
from learn.vae_data import data_hash

FORMAT = "bristle-motion-model"
VERSION = 2  # 2: samples come from a latent mixture (version 1: one Gaussian)
EXPECTED = f"a {FORMAT} file, version {VERSION}, written by `bristle motion train`"



def motions_hash(motions) -> str:
    """sha256 of the motions' frame counts, tip positions and orientations (float64)."""
    parts = [np.concatenate([[m.frames], m.p.ravel(), m.R.ravel()]) for m in motions]
    return data_hash(np.concatenate(parts))


def save_model(path, model: TrainedMotionModel, training, split, data: dict,
               figures: dict, history=()) -> Path:
    """Write the model file atomically. `training` is a TrainConfig (or dict), `split` =
    (train_idx, test_idx), `data` describes the motions (path, count, sha256)."""
    train_idx, test_idx = split
    contents = {
        "format": FORMAT, "version": VERSION,
        "model": model.network.config.to_dict(),
        "state_dict": {k: v.detach().cpu() for k, v in model.network.state_dict().items()},
        "normaliser": model.normaliser.to_dict(),
        "variance": float(model.variance),
        "latent_mixture": model.latents.to_dict(),
        "training": training if isinstance(training, dict) else asdict(training),
        "split": {"train": [int(i) for i in train_idx], "test": [int(i) for i in test_idx]},
        "data": dict(data),
        "figures": figures,
        "history": list(history),
    }
    path = Path(path)
    with atomic_path(path) as tmp:
        torch.save(contents, tmp)
    return path


def load_model(path) -> TrainedMotionModel:
    """The model in `path`; its `record` holds everything but the weights, and `path`."""
    path = Path(path)
    if not path.is_file():
        raise ModelFileError(f"{path}: no such model file (expected {EXPECTED})")
    try:
        contents = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:  # torch raises many types for a foreign or corrupt file
        raise ModelFileError(f"{path} is not a motion model: it cannot be read as one "
                             f"({type(exc).__name__}); expected {EXPECTED}") from None
    if not isinstance(contents, dict) or contents.get("format") != FORMAT:
        found = contents.get("format") if isinstance(contents, dict) else type(contents).__name__
        raise ModelFileError(f"{path} is not a motion model (format {found!r}); "
                             f"expected {EXPECTED}")
    if contents.get("version") != VERSION:
        raise ModelFileError(f"{path}: motion model version {contents.get('version')!r}; "
                             f"this bristle reads version {VERSION} (retrain with "
                             f"`bristle motion train`)")
    try:
        config = MotionVAEConfig.from_dict(contents["model"])
        normaliser = Normaliser.from_dict(contents["normaliser"])
        variance = float(contents["variance"])
        latents = LatentMixture.from_dict(contents["latent_mixture"], config.latent)
        split = contents["split"]
    except (KeyError, TypeError, ValueError) as exc:
        raise ModelFileError(f"{path}: bad model description: {exc!r}") from None
    if config.architecture != ARCHITECTURE:
        raise ModelFileError(f"{path}: architecture {config.architecture!r}; this bristle "
                             f"builds {ARCHITECTURE!r}")
    if normaliser.frames != config.frames:
        raise ModelFileError(f"{path}: the normaliser is for {normaliser.frames} frames, "
                             f"the network for {config.frames}")
    network = MotionVAE(config)
    try:
        network.load_state_dict(contents["state_dict"], strict=True)
    except (KeyError, RuntimeError) as exc:
        raise ModelFileError(f"{path}: weights do not fit the model description: "
                             f"{str(exc).splitlines()[0]}") from None
    network.eval()
    record = {k: v for k, v in contents.items() if k != "state_dict"}
    record["split"] = {k: np.asarray(v, dtype=int) for k, v in split.items()}
    record["path"] = str(path)
    return TrainedMotionModel(network=network, normaliser=normaliser, variance=variance,
                              latents=latents, record=record)
