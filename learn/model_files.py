"""The one error of every learned model's file: the brushstroke VAE's folder, the motion
model's file and Learning to Paint's checkpoints. A file that is not the model expected
(another model, another version, weights that do not fit) is the user's to fix: the message
names the file and what was expected."""

from __future__ import annotations

from common.errors import UserError


class ModelFileError(UserError, ValueError):
    """A model file that cannot be used: the message names the file and the reason."""
