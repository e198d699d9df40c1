"""A trained VAE on disk: MODEL_DIR/model.pt (state dict) + MODEL_DIR/config.json.

model.pt holds {"format", "model" (the network description), "state_dict"}, so a weights
file swapped in from another model is caught even where tensor shapes agree (the input
size changes no weight shape).

config.json says what the weights are (format, architecture, input size, latent, channels),
how they were trained (training arguments, sha256 of the data, the split) and how well
(held-out metrics). Loading checks all of it before any weight is used, and refuses a file
that is not a bristle VAE, one whose weights do not fit its config, or one that does not fit
what the caller needs (input size, latent), naming the mismatch.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
import torch

from common.atomic import atomic_path, write_text
from learn import vae_data
from learn.model_files import ModelFileError
from learn.vae import ARCHITECTURE, BrushVAE, VAEConfig

FORMAT = "bristle-vae"
VERSION = 1
WEIGHTS = "model.pt"
CONFIG = "config.json"



@dataclass
class TrainedVAE:
    """A trained model with what it needs to speak in stroke images (N, h, w; 1 = white)."""

    model: BrushVAE
    data_size: tuple[int, int]  # size of the images it was trained on (unpadded)
    white: float = vae_data.WHITE  # paper threshold it was trained with
    info: dict = field(default_factory=dict)  # the whole config.json

    @property
    def latent(self) -> int:
        return self.model.config.latent

    def encode(self, images: np.ndarray) -> np.ndarray:
        """Posterior means (N, latent) of stroke images (N, h, w)."""
        x = torch.from_numpy(vae_data.to_ink(images, self.model.config.input_size, self.white))
        self.model.eval()
        with torch.no_grad():
            return self.model.encode(x)[0].numpy().astype(np.float64)

    def decode(self, z: np.ndarray) -> np.ndarray:
        """Mean stroke images (N, h, w), 1 = white, of latents (N, latent)."""
        z = torch.as_tensor(np.atleast_2d(z), dtype=torch.float32)
        if z.shape[1] != self.latent:
            raise ValueError(f"latents must have {self.latent} columns, got {z.shape[1]}")
        self.model.eval()
        with torch.no_grad():
            ink = torch.sigmoid(self.model.decode(z))[:, 0].numpy().astype(np.float64)
        return 1.0 - vae_data.unpad(ink, self.data_size)

    def sample(self, n: int, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
        """n latents from the prior N(0, I) (numpy, seeded) and their decoded images."""
        z = np.random.default_rng(seed).standard_normal((n, self.latent))
        return z, self.decode(z)


def save_checkpoint(model_dir, model: BrushVAE, data_size, training, data: dict,
                    metrics: dict) -> Path:
    """Write model.pt and config.json into `model_dir` (each atomically). `training` is a
    TrainConfig (or dict), `data` describes the data (sha256, count, split)."""
    model_dir = Path(model_dir)
    model_dir.mkdir(parents=True, exist_ok=True)
    info = {
        "format": FORMAT, "version": VERSION,
        "model": model.config.to_dict(),
        "data_size": list(data_size),
        "training": training if isinstance(training, dict) else asdict(training),
        "data": data, "metrics": metrics,
    }
    state = {k: v.detach().cpu() for k, v in model.state_dict().items()}
    with atomic_path(model_dir / WEIGHTS) as tmp:  # the weights carry their own description
        torch.save({"format": FORMAT, "model": info["model"], "state_dict": state}, tmp)
    write_text(model_dir / CONFIG, json.dumps(info, indent=2) + "\n")
    return model_dir


def load_checkpoint(path, input_size=None, latent=None) -> TrainedVAE:
    """Load a checkpoint folder (or its config.json / model.pt); with `input_size` or
    `latent` given, refuse a model of another size."""
    path = Path(path)
    model_dir = path.parent if path.name in (WEIGHTS, CONFIG) else path
    cfg_path, w_path = model_dir / CONFIG, model_dir / WEIGHTS
    if not model_dir.is_dir():
        raise ModelFileError(f"{model_dir}: no such model folder")
    if not cfg_path.is_file() or not w_path.is_file():
        raise ModelFileError(f"{model_dir} is not a bristle VAE checkpoint: it needs both "
                              f"{CONFIG} and {WEIGHTS} (written by `bristle vae train`)")
    try:
        info = json.loads(cfg_path.read_text())
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise ModelFileError(f"{cfg_path} is not a bristle VAE config: {exc}") from None
    if not isinstance(info, dict) or info.get("format") != FORMAT:
        raise ModelFileError(f"{cfg_path} is not a bristle VAE config (field 'format' "
                              f"must be {FORMAT!r})")
    if info.get("version") != VERSION:
        raise ModelFileError(f"{cfg_path}: checkpoint version {info.get('version')!r}, "
                              f"this bristle reads version {VERSION}")
    try:
        config = VAEConfig.from_dict(info["model"])
        data_size = tuple(int(v) for v in info["data_size"])
    except (KeyError, TypeError, ValueError) as exc:
        raise ModelFileError(f"{cfg_path}: bad model description: {exc}") from None
    if config.architecture != ARCHITECTURE:
        raise ModelFileError(f"{cfg_path}: architecture {config.architecture!r}, this "
                              f"bristle builds {ARCHITECTURE!r}")
    if input_size is not None and tuple(input_size) != config.input_size:
        raise ModelFileError(f"{model_dir}: model input is {_size(config.input_size)}, "
                              f"expected {_size(input_size)}")
    if latent is not None and int(latent) != config.latent:
        raise ModelFileError(f"{model_dir}: model latent size is {config.latent}, "
                              f"expected {latent}")
    try:
        saved = torch.load(w_path, map_location="cpu", weights_only=True)
    except Exception as exc:  # torch raises many types for a foreign or corrupt file
        raise ModelFileError(f"{w_path} is not a bristle VAE state dict: {exc}") from None
    if not isinstance(saved, dict) or saved.get("format") != FORMAT or "state_dict" not in saved:
        raise ModelFileError(f"{w_path} is not a bristle VAE state dict (no {FORMAT!r} header)")
    try:
        weights_for = VAEConfig.from_dict(saved.get("model", {})).to_dict()
    except (TypeError, ValueError) as exc:
        raise ModelFileError(f"{w_path}: bad model description in the weights: {exc}") from None
    differ = [f"{k} {weights_for[k]} vs {v}" for k, v in config.to_dict().items()
              if weights_for[k] != v]
    if differ:
        raise ModelFileError(f"{w_path} does not fit {CONFIG}: weights vs config: "
                              f"{'; '.join(differ)}")
    model = BrushVAE(config)
    try:
        model.load_state_dict(saved["state_dict"], strict=True)
    except (RuntimeError, TypeError, AttributeError) as exc:
        first = " ".join(str(exc).strip().splitlines()[:3])
        raise ModelFileError(f"{w_path} does not fit {CONFIG}: {first}") from None
    model.eval()
    white = float(info.get("training", {}).get("white", vae_data.WHITE))
    return TrainedVAE(model=model, data_size=data_size, white=white, info=info)


def _size(hw) -> str:
    return f"{hw[0]}x{hw[1]}"
