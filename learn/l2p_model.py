"""Learning to Paint's networks (Huang, Heng and Zhou, ICCV 2019), for its published weights.

Re-implemented from the paper's description, with module names laid out so that the
state dicts of the published checkpoints load as they are:

- Actor: a ResNet-18 on 128 x 128 inputs with 9 channels (canvas 3, target 3, step 1,
  coordinates 2) and 65 sigmoid outputs (5 strokes x 13 numbers). The stem is one 3 x 3
  convolution of stride 2 with batch norm; four stages of two basic blocks, every stage
  of stride 2 (so 128 px reach 4 x 4 before a 4 x 4 average pool); a block whose stride or
  width changes has a 1 x 1 convolution + batch norm shortcut. Keys: `conv1`, `bn1`,
  `layer1..4.{0,1}.{conv1,bn1,conv2,bn2,shortcut.0,shortcut.1}`, `fc`.
- Renderer (the neural stroke renderer, "FCN"): 10 stroke numbers -> four fully connected
  layers (512, 1024, 2048, 4096) -> a 16 x 16 x 16 map -> three rounds of two 3 x 3
  convolutions and a 2x pixel shuffle -> 128 x 128. It returns 1 - sigmoid, i.e. how much
  of the canvas is left showing; the stroke's opacity is one minus that. Keys: `fc1..4`,
  `conv1..6`.

`width` (actor) and `hidden` (renderer) scale the layer sizes for small test models; the
loaders read them off a checkpoint's tensor shapes.
"""

from __future__ import annotations

from pathlib import Path

import torch
from torch import nn
from torch.nn import functional as F

from learn.model_files import ModelFileError

ACTOR_INPUTS = 9
STROKE_NUMBERS = 13
STROKES_PER_STEP = 5
ACTOR_OUTPUTS = STROKES_PER_STEP * STROKE_NUMBERS  # 65
SIZE = 128  # px: the networks' canvas


class _Block(nn.Module):
    """Two 3 x 3 convolutions with batch norm and a residual connection."""

    def __init__(self, c_in: int, c_out: int, stride: int):
        super().__init__()
        self.conv1 = nn.Conv2d(c_in, c_out, 3, stride, 1, bias=False)
        self.bn1 = nn.BatchNorm2d(c_out)
        self.conv2 = nn.Conv2d(c_out, c_out, 3, 1, 1, bias=False)
        self.bn2 = nn.BatchNorm2d(c_out)
        self.shortcut = nn.Sequential()
        if stride != 1 or c_in != c_out:
            self.shortcut = nn.Sequential(nn.Conv2d(c_in, c_out, 1, stride, bias=False),
                                          nn.BatchNorm2d(c_out))

    def forward(self, x):
        y = self.bn2(self.conv2(F.relu(self.bn1(self.conv1(x)))))
        return F.relu(y + self.shortcut(x))


class Actor(nn.Module):
    """Canvas, target, step and coordinates (N, 9, 128, 128) -> actions (N, 65) in [0, 1]."""

    def __init__(self, width: int = 64, inputs: int = ACTOR_INPUTS,
                 outputs: int = ACTOR_OUTPUTS):
        super().__init__()
        self.conv1 = nn.Conv2d(inputs, width, 3, 2, 1, bias=False)
        self.bn1 = nn.BatchNorm2d(width)
        c = width
        for stage in range(4):
            c_out = width * 2 ** stage
            setattr(self, f"layer{stage + 1}", nn.Sequential(_Block(c, c_out, 2),
                                                              _Block(c_out, c_out, 1)))
            c = c_out
        self.fc = nn.Linear(c, outputs)

    def forward(self, x):
        x = F.relu(self.bn1(self.conv1(x)))
        x = self.layer4(self.layer3(self.layer2(self.layer1(x))))
        x = F.avg_pool2d(x, 4).flatten(1)
        return torch.sigmoid(self.fc(x))


class Renderer(nn.Module):
    """Stroke numbers (N, 10) -> (N, 128, 128): 1 - the stroke's opacity."""

    def __init__(self, hidden: tuple[int, int, int] = (512, 1024, 2048)):
        super().__init__()
        h1, h2, h3 = hidden
        self.fc1, self.fc2 = nn.Linear(10, h1), nn.Linear(h1, h2)
        self.fc3, self.fc4 = nn.Linear(h2, h3), nn.Linear(h3, 16 * 16 * 16)
        self.conv1, self.conv2 = nn.Conv2d(16, 32, 3, 1, 1), nn.Conv2d(32, 32, 3, 1, 1)
        self.conv3, self.conv4 = nn.Conv2d(8, 16, 3, 1, 1), nn.Conv2d(16, 16, 3, 1, 1)
        self.conv5, self.conv6 = nn.Conv2d(4, 8, 3, 1, 1), nn.Conv2d(8, 4, 3, 1, 1)

    def forward(self, x):
        for fc in (self.fc1, self.fc2, self.fc3, self.fc4):
            x = F.relu(fc(x))
        x = x.view(-1, 16, 16, 16)
        for a, b in ((self.conv1, self.conv2), (self.conv3, self.conv4),
                     (self.conv5, self.conv6)):
            x = F.pixel_shuffle(b(F.relu(a(x))), 2)  # 16 -> 32 -> 64 -> 128 px
        return 1.0 - torch.sigmoid(x).view(-1, SIZE, SIZE)



def _state_dict(path: Path, device) -> dict[str, torch.Tensor]:
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no such checkpoint file")
    try:
        obj = torch.load(path, map_location=device, weights_only=True)
    except Exception as exc:  # torch raises several kinds for a file that is not a checkpoint
        raise ModelFileError(f"{path}: not a PyTorch state dict ({exc})") from None
    if isinstance(obj, dict) and isinstance(obj.get("state_dict"), dict):
        obj = obj["state_dict"]
    if not isinstance(obj, dict) or not all(torch.is_tensor(v) for v in obj.values()):
        raise ModelFileError(f"{path}: expected a state dict of tensors")
    # Checkpoints saved from nn.DataParallel prefix every key with "module.".
    return {k.removeprefix("module."): v for k, v in obj.items()}


def _load(model: nn.Module, state: dict, path: Path, what: str) -> nn.Module:
    own = model.state_dict()
    # PyTorch before 0.4.1 saved no batch-norm step counters; they do not affect inference.
    for k in own:
        if k.endswith("num_batches_tracked") and k not in state:
            state[k] = torch.zeros_like(own[k])
    missing = sorted(set(own) - set(state))
    unexpected = sorted(set(state) - set(own))
    wrong = sorted(k for k in set(own) & set(state) if own[k].shape != state[k].shape)
    if missing or unexpected or wrong:
        parts = [f"missing {missing[:4]}" if missing else "",
                 f"unexpected {unexpected[:4]}" if unexpected else "",
                 "shape of " + ", ".join(f"{k} {tuple(state[k].shape)} (expected "
                                         f"{tuple(own[k].shape)})" for k in wrong[:3])
                 if wrong else ""]
        raise ModelFileError(f"{path}: not a Learning to Paint {what} checkpoint: "
                              + "; ".join(p for p in parts if p))
    model.load_state_dict(state)
    return model


def load_actor(path, device="cpu") -> Actor:
    """The actor from a checkpoint (the published `actor.pkl` layout), in eval mode."""
    path = Path(path)
    state = _state_dict(path, device)
    if "layer1.0.conv1.weight" not in state or "conv1.weight" not in state:
        raise ModelFileError(f"{path}: not a Learning to Paint actor checkpoint (no ResNet "
                              f"conv1 / layer1 weights)")
    width, inputs = state["conv1.weight"].shape[:2]
    if inputs != ACTOR_INPUTS:
        raise ModelFileError(f"{path}: the actor takes {inputs} input channels, expected "
                              f"{ACTOR_INPUTS} (canvas, target, step, coordinates)")
    outputs = state["fc.weight"].shape[0] if "fc.weight" in state else ACTOR_OUTPUTS
    if outputs != ACTOR_OUTPUTS:
        raise ModelFileError(f"{path}: the actor has {outputs} outputs, expected "
                              f"{ACTOR_OUTPUTS} (5 strokes x 13)")
    return _load(Actor(int(width)), state, path, "actor").to(device).eval()


def load_renderer(path, device="cpu") -> Renderer:
    """The neural renderer from a checkpoint (the published `renderer.pkl` layout)."""
    path = Path(path)
    state = _state_dict(path, device)
    try:
        hidden = tuple(int(state[f"fc{i}.weight"].shape[0]) for i in (1, 2, 3))
    except KeyError:
        raise ModelFileError(f"{path}: not a Learning to Paint renderer checkpoint (no "
                              f"fc1..fc3 weights)") from None
    return _load(Renderer(hidden), state, path, "renderer").to(device).eval()
