"""Shared test fixtures."""

from __future__ import annotations

from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
SHARED_DATA = REPO.parent / "shared" / "data"


@pytest.fixture
def shared_data() -> Path:
    """../shared/data (the artist study's real data); skips the test when it is absent."""
    if not SHARED_DATA.is_dir():
        pytest.skip(f"real data folder {SHARED_DATA} is absent (optional: see shared/data/README.md)")
    return SHARED_DATA


@pytest.fixture(scope="session")
def cell():
    """The embedded default cell (modules may override it with their own fixture)."""
    from cell.cellfile import load_cell

    return load_cell(None)


@pytest.fixture(scope="session")
def scene(cell):
    """The Drake scene of `cell`, built once per session (about 1 s)."""
    from cell.scene import build_scene

    return build_scene(cell)


@pytest.fixture
def torch_one_thread():
    """Torch on one thread for the test (the shared 2-core machine: small tensors run far
    faster so); modules that use torch mark themselves with it."""
    import torch

    before = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(before)
