"""The Learning to Paint runner on small, randomly initialised models of the published
architecture: checkpoints load through the loaders, the exported actions repaint the
runner's canvas, and the reader places the exported strokes where the reference draws."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

torch = pytest.importorskip("torch")

from bristle.cli import main  # noqa: E402
from learn.l2p_model import (Actor, Renderer, load_actor,  # noqa: E402
                             load_renderer)
from learn.model_files import ModelFileError  # noqa: E402
from learn.l2p_runner import from_patches, replay, run_l2p, to_patches  # noqa: E402
from planner.strokes.raster import rasterize  # noqa: E402
from planner.strokes.readers.l2p import actions_to_strokes  # noqa: E402
from planner.strokes.stroke_file import read_stroke_file  # noqa: E402

CANVAS = (0.25, 0.25)
pytestmark = pytest.mark.usefixtures("torch_one_thread")


@pytest.fixture
def checkpoints(tmp_path):
    """Small random models saved as state dicts, the way the published .pkl files are."""
    torch.manual_seed(0)
    actor, renderer = Actor(width=8), Renderer(hidden=(32, 64, 64))
    with torch.no_grad():  # larger weights: opacities near 0 or 1 that depend on the stroke
        for p in renderer.parameters():
            p.mul_(3)
    for m in actor.modules():  # non-trivial batch-norm statistics
        if isinstance(m, torch.nn.BatchNorm2d):
            m.running_mean.uniform_(-0.1, 0.1)
            m.running_var.uniform_(0.5, 1.5)
    torch.save(actor.state_dict(), tmp_path / "actor.pkl")
    torch.save(renderer.state_dict(), tmp_path / "renderer.pkl")
    return tmp_path / "actor.pkl", tmp_path / "renderer.pkl", actor.eval(), renderer.eval()


def photo() -> np.ndarray:
    rng = np.random.default_rng(5)
    img = cv2.GaussianBlur(rng.uniform(0, 255, (90, 120, 3)).astype(np.uint8), (0, 0), 4)
    return cv2.normalize(img, None, 0, 255, cv2.NORM_MINMAX)


def test_published_layout_key_names_and_shapes():
    """Key names and shapes of the published actor.pkl / renderer.pkl state dicts."""
    actor = Actor().state_dict()
    assert actor["conv1.weight"].shape == (64, 9, 3, 3)
    assert actor["fc.weight"].shape == (65, 512)
    for n, c in enumerate((64, 128, 256, 512), start=1):
        assert actor[f"layer{n}.0.shortcut.0.weight"].shape[:2] == (c, c // 2 if n > 1 else 64)
        assert f"layer{n}.0.shortcut.1.running_var" in actor
        assert not any(k.startswith(f"layer{n}.1.shortcut") for k in actor)
        assert actor[f"layer{n}.1.bn2.weight"].shape == (c,)
    renderer = Renderer().state_dict()
    assert [tuple(renderer[f"fc{i}.weight"].shape) for i in (1, 2, 3, 4)] == \
        [(512, 10), (1024, 512), (2048, 1024), (4096, 2048)]
    assert [tuple(renderer[f"conv{i}.weight"].shape) for i in range(1, 7)] == \
        [(32, 16, 3, 3), (32, 32, 3, 3), (16, 8, 3, 3), (16, 16, 3, 3), (8, 4, 3, 3),
         (4, 8, 3, 3)]
    assert Renderer()(torch.rand(2, 10)).shape == (2, 128, 128)


def test_loaders_rebuild_the_saved_models(checkpoints, tmp_path):
    actor_path, renderer_path, actor, renderer = checkpoints
    x = torch.rand(2, 9, 128, 128)
    assert torch.equal(load_actor(actor_path)(x), actor(x))
    s = torch.rand(3, 10)
    assert torch.equal(load_renderer(renderer_path)(s), renderer(s))
    # DataParallel prefixes and pre-0.4.1 checkpoints without batch-norm counters load too.
    old = {"module." + k: v for k, v in actor.state_dict().items()
           if not k.endswith("num_batches_tracked")}
    torch.save(old, tmp_path / "old.pkl")
    assert torch.equal(load_actor(tmp_path / "old.pkl")(x), actor(x))


def test_loaders_name_the_wrong_file(checkpoints, tmp_path):
    actor_path, renderer_path, _, _ = checkpoints
    with pytest.raises(ModelFileError, match="renderer.pkl.*not a Learning to Paint actor"):
        load_actor(renderer_path)
    with pytest.raises(ModelFileError, match="actor.pkl.*not a Learning to Paint renderer"):
        load_renderer(actor_path)
    (tmp_path / "junk.pkl").write_bytes(b"not a checkpoint")
    with pytest.raises(ModelFileError, match="junk.pkl"):
        load_actor(tmp_path / "junk.pkl")
    state = torch.load(actor_path)
    del state["layer3.1.conv2.weight"]
    torch.save(state, tmp_path / "cut.pkl")
    with pytest.raises(ModelFileError, match="missing.*layer3.1.conv2.weight"):
        load_actor(tmp_path / "cut.pkl")


@pytest.mark.parametrize("divide", [1, 2])
def test_exported_actions_repaint_the_runners_canvas(checkpoints, divide):
    actor_path, renderer_path, _, _ = checkpoints
    actor, renderer = load_actor(actor_path), load_renderer(renderer_path)
    run = run_l2p(photo(), actor, renderer, max_step=4, divide=divide, progress=False)
    steps = 4 if divide == 1 else 2
    assert run.actions.shape == (steps * (1 + (divide ** 2 if divide > 1 else 0)), 65)
    assert run.canvas.shape == (128 * divide, 128 * divide, 3)
    assert run.canvas.std() > 1e-3  # something was painted
    # One stroke at a time, in the exported order: the same picture (float32 rounding;
    # measured max difference 1.4e-6).
    again = replay(run.actions, renderer, max_step=4, divide=divide)
    assert np.abs(again - run.canvas).max() < 1e-5
    # ... and a changed action changes it: the replay really reads the export.
    changed = run.actions.copy()
    changed[-1, :6] = 1 - changed[-1, :6]
    assert np.abs(replay(changed, renderer, 4, divide) - run.canvas).max() > 1e-3


def reference_drawing(action: np.ndarray) -> np.ndarray:
    """Coverage (128, 128) of one action as the reference drawing convention puts it
    (DESIGN.md): 256 px raster, x = row, relative middle point, 100 discs of integer
    radius 1 + floor(64 z) px along the curve, shrunk to 128 px."""
    x0, y0, x1, y1, x2, y2, z0, z2 = action[:8]
    x1, y1 = x0 + (x2 - x0) * x1, y0 + (y2 - y0) * y1
    px = [int(v * 255 + 0.5) for v in (x0, y0, x1, y1, x2, y2)]
    r0, r2 = int(1 + 64 * z0), int(1 + 64 * z2)
    big = np.zeros((256, 256), np.float32)
    for t in np.arange(100) / 100:
        row = int((1 - t) ** 2 * px[0] + 2 * t * (1 - t) * px[2] + t ** 2 * px[4])
        col = int((1 - t) ** 2 * px[1] + 2 * t * (1 - t) * px[3] + t ** 2 * px[5])
        cv2.circle(big, (col, row), int((1 - t) * r0 + t * r2), 1.0, -1)
    return cv2.resize(big, (128, 128))


def test_reader_places_exported_strokes_where_the_reference_draws_them(checkpoints):
    actor_path, renderer_path, _, _ = checkpoints
    run = run_l2p(photo(), load_actor(actor_path), load_renderer(renderer_path), max_step=4,
                  divide=2, progress=False)
    rng = np.random.default_rng(0)
    actions = run.actions.reshape(-1, 13)
    mixed = np.concatenate([actions[:10], rng.uniform(0, 1, (10, 13))])  # + varied shapes
    mismatch = union = 0
    for stroke, action in zip(actions_to_strokes(mixed, CANVAS), mixed):
        ours = rasterize([stroke.with_grey(0.0)], CANVAS, shape=(128, 128)) < 0.5
        ref = reference_drawing(action) > 0.5
        mismatch += np.sum(ours != ref)
        union += np.sum(ours | ref)
    assert mismatch / union < 0.08  # measured 0.03: integer radii and 256 px rounding
    # Patch strokes: the reader's global strokes land in their patch where drawn locally.
    strokes = actions_to_strokes(run.actions, CANVAS, divide=2, max_step=4)
    patch_strokes = [s for s in strokes if s.index >= 2 * 5]
    for s in patch_strokes[:8]:
        row = s.index // 5 - 2  # rows after the 2 whole-canvas steps: step x 4 + patch
        patch = row % 4
        local = reference_drawing(actions[s.index]) > 0.5
        full = rasterize([s.with_grey(0.0)], CANVAS, shape=(256, 256)) < 0.5
        r0, c0 = 128 * (patch // 2), 128 * (patch % 2)
        ours = full[r0:r0 + 128, c0:c0 + 128]
        assert np.sum(ours != local) / max(1, np.sum(ours | local)) < 0.12  # measured <= 0.07


def test_patch_cutting_round_trip():
    img = np.random.default_rng(1).uniform(size=(384, 384, 3))
    patches = to_patches(img, 3)
    assert np.array_equal(patches[5].transpose(1, 2, 0), img[128:256, 256:384])  # row 1, col 2
    assert np.array_equal(from_patches(patches, 3), img)


def test_render_command_with_learning_to_paint(checkpoints, tmp_path, capsys):
    actor_path, renderer_path, _, _ = checkpoints
    img = tmp_path / "photo.png"
    cv2.imwrite(str(img), photo())
    out, actions = tmp_path / "l2p.json", tmp_path / "actions.npy"
    assert main(["render", str(img), "-o", str(out), "--l2p-actor", str(actor_path),
                 "--l2p-renderer", str(renderer_path), "--max-step", "4", "--divide", "2",
                 "--actions", str(actions), "--preview", str(tmp_path / "p.png")]) == 0
    strokes, canvas, meta = read_stroke_file(out)
    saved = np.load(actions)
    assert saved.shape == (50, 13) and len(strokes) == 50 and meta["divide"] == 2
    # The saved actions read back through the planner's reader as the written strokes
    # (whose greys and widths were then quantised).
    again = actions_to_strokes(saved, canvas, divide=2, max_step=4)
    assert all(np.allclose(a.points, b.points) for a, b in zip(strokes, again))
    assert "neural renderer" in capsys.readouterr().out
