"""The motion model file (versioned, refused with a clear message when foreign) and the
`bristle motion` commands, on synthetic motions and a tiny model."""

from __future__ import annotations

import numpy as np
import pytest

torch = pytest.importorskip("torch")

from bristle.cli import main  # noqa: E402
from learn.motion_model.generate import sample  # noqa: E402
from learn.motion_model.model_file import (FORMAT, VERSION,  # noqa: E402
                                           load_model, motions_hash, save_model)
from learn.model_files import ModelFileError  # noqa: E402
from learn.motion_model.network import MotionVAEConfig  # noqa: E402
from learn.motion_model.synthetic import synthetic_motions  # noqa: E402
from learn.motion_model.training import TrainConfig, train  # noqa: E402
from planner.brush_motions.motion_file import read_motion_file  # noqa: E402
from planner.brush_motions.paper_layout import read_paper_motions, write_paper_motions  # noqa: E402

pytestmark = pytest.mark.usefixtures("torch_one_thread")

TINY = MotionVAEConfig(frames=20, latent=3, hidden=16)
SHORT = TrainConfig(epochs=3, batch=16, eval_samples=1)


@pytest.fixture(scope="module")
def motions():
    return synthetic_motions(30, seed=7)


@pytest.fixture(scope="module")
def trained(motions):
    torch.set_num_threads(1)
    return train(motions, TINY, SHORT, progress=False)


def _save(path, trained, motions):
    data = {"path": "synthetic", "count": len(motions), "sha256": motions_hash(motions)}
    return save_model(path, trained.model, SHORT, (trained.train_idx, trained.test_idx), data,
                      {"note": "figures"}, trained.history)


def _rewrite(src, dst, **changes):
    contents = torch.load(src, weights_only=True)
    contents.update(changes)
    torch.save(contents, dst)
    return dst


def test_model_file_round_trip_keeps_weights_split_seed_and_figures(tmp_path, trained, motions):
    path = _save(tmp_path / "m.pt", trained, motions)
    model = load_model(path)
    np.testing.assert_array_equal(model.record["split"]["test"], trained.test_idx)
    np.testing.assert_array_equal(model.record["split"]["train"], trained.train_idx)
    assert model.record["training"]["seed"] == SHORT.seed
    assert model.record["figures"] == {"note": "figures"}
    assert model.record["data"]["sha256"] == motions_hash(motions)
    assert model.record["format"] == FORMAT and model.record["version"] == VERSION
    assert len(model.record["history"]) == SHORT.epochs
    a, b = sample(trained.model, 4, seed=1), sample(model, 4, seed=1)
    for x, y in zip(a, b):
        np.testing.assert_array_equal(x.p, y.p)
    assert model.variance == trained.model.variance
    np.testing.assert_array_equal(model.normaliser.mean, trained.model.normaliser.mean)


def test_same_seed_gives_the_same_weights_in_the_file(tmp_path, motions, trained):
    again = train(motions, TINY, SHORT, progress=False)
    first = load_model(_save(tmp_path / "a.pt", trained, motions)).network.state_dict()
    second = load_model(_save(tmp_path / "b.pt", again, motions)).network.state_dict()
    assert all(torch.equal(first[k], second[k]) for k in first)


def test_foreign_and_other_version_files_are_refused_by_name(tmp_path, trained, motions):
    good = _save(tmp_path / "good.pt", trained, motions)
    text = tmp_path / "notes.pt"
    text.write_text("not a model")
    with pytest.raises(ModelFileError, match=r"notes.pt is not a motion model.*"
                                             rf"bristle-motion-model file, version {VERSION}"):
        load_model(text)
    array = tmp_path / "motions.npy"
    np.save(array, np.zeros((2, 60, 6)))
    with pytest.raises(ModelFileError, match="motions.npy is not a motion model"):
        load_model(array)
    other = _rewrite(good, tmp_path / "vae.pt", format="bristle-vae")
    with pytest.raises(ModelFileError, match="format 'bristle-vae'.*expected a "
                                             "bristle-motion-model"):
        load_model(other)
    newer = _rewrite(good, tmp_path / "v2.pt", version=VERSION + 1)
    with pytest.raises(ModelFileError, match=f"v2.pt: motion model version {VERSION + 1}; this "
                                             f"bristle reads version {VERSION}"):
        load_model(newer)
    older = _rewrite(good, tmp_path / "v1.pt", version=1)  # one latent Gaussian: retrain
    with pytest.raises(ModelFileError, match="v1.pt: motion model version 1; .*retrain"):
        load_model(older)
    mixture = trained.model.latents.to_dict()
    broken = _rewrite(good, tmp_path / "weights.pt",
                      latent_mixture={**mixture, "weights": [0.7] * len(mixture["weights"])})
    with pytest.raises(ModelFileError, match="weights.pt: bad model description.*sum to 1"):
        load_model(broken)
    arch = _rewrite(good, tmp_path / "arch.pt",
                    model={**TINY.to_dict(), "architecture": "something-else"})
    with pytest.raises(ModelFileError, match="architecture 'something-else'"):
        load_model(arch)
    wider = _rewrite(good, tmp_path / "wide.pt", model={**TINY.to_dict(), "hidden": 17})
    with pytest.raises(ModelFileError, match="weights do not fit"):
        load_model(wider)
    with pytest.raises(ModelFileError, match="no such model file"):
        load_model(tmp_path / "absent.pt")


def test_training_without_scikit_learn_says_how_to_get_it(tmp_path, capsys, monkeypatch):
    import sys

    data, model = tmp_path / "motions.npy", tmp_path / "model.pt"
    write_paper_motions(data, synthetic_motions(12, seed=1))
    monkeypatch.setitem(sys.modules, "sklearn", None)  # import sklearn -> ModuleNotFoundError
    monkeypatch.setitem(sys.modules, "sklearn.mixture", None)
    assert main(["motion", "train", str(data), "--out", str(model), "--epochs", "2",
                 "--latent", "2", "--hidden", "8", "--threads", "1"]) == 1
    err = capsys.readouterr().err
    assert "needs scikit-learn" in err and "pip install -e '.[learn]'" in err
    assert not model.exists()


def test_commands_train_sample_reconstruct_interpolate(tmp_path, capsys):
    data, model = tmp_path / "motions.npy", tmp_path / "model.pt"
    write_paper_motions(data, synthetic_motions(30, seed=8))
    assert main(["motion", "train", str(data), "--out", str(model), "--epochs", "2",
                 "--latent", "3", "--hidden", "16", "--threads", "1"]) == 0
    out = capsys.readouterr().out
    assert "PCA, same latent size" in out and "mean motion" in out and "chance" in out
    assert (tmp_path / "model_samples.png").stat().st_size > 0
    trained = load_model(model)
    assert trained.record["figures"]["test_count"] == 6
    assert trained.record["training"]["epochs"] == 2

    assert main(["motion", "sample", "--model", str(model), "-n", "5", "--seed", "2",
                 "--out", str(tmp_path / "s.npy")]) == 0
    samples = read_paper_motions(tmp_path / "s.npy")
    assert len(samples) == 5 and (tmp_path / "s.png").stat().st_size > 0
    np.testing.assert_allclose(samples[1].p, sample(trained, 5, seed=2)[1].p, atol=1e-12)

    assert main(["motion", "reconstruct", "--model", str(model), str(data),
                 "--out", str(tmp_path / "r.npy")]) == 0
    out = capsys.readouterr().out
    assert "all 30 motions" in out and "the model's 6 held-out motions" in out
    assert len(read_paper_motions(tmp_path / "r.npy")) == 30

    assert main(["motion", "interpolate", "--model", str(model), f"{data}:2", f"{data}:5",
                 "--steps", "4", "--out", str(tmp_path / "i.npy")]) == 0
    assert len(read_paper_motions(tmp_path / "i.npy")) == 4
    capsys.readouterr()
    assert main(["motion", "interpolate", "--model", str(model), f"{data}:2", f"{data}:99",
                 "--out", str(tmp_path / "x.npy")]) == 1
    assert "holds motions 0..29" in capsys.readouterr().err
    assert not (tmp_path / "x.npy").exists()

    # bristle motion files in and out: what `bristle replay` paints
    assert main(["motion", "sample", "--model", str(model), "-n", "3", "--seed", "2",
                 "--out", str(tmp_path / "s.json")]) == 0
    as_json, metadata = read_motion_file(tmp_path / "s.json")
    assert metadata["made_by"] == "bristle motion sample" and len(as_json) == 3
    np.testing.assert_allclose(as_json[1].p, sample(trained, 3, seed=2)[1].p, atol=1e-12)
    assert main(["motion", "reconstruct", "--model", str(model), str(tmp_path / "s.json"),
                 "--out", str(tmp_path / "r.json")]) == 0
    assert len(read_motion_file(tmp_path / "r.json")[0]) == 3
    capsys.readouterr()
    assert main(["motion", "sample", "--model", str(model), "--out",
                 str(tmp_path / "s.txt")]) == 1
    assert "expected a .json (bristle motion file) or .npy" in capsys.readouterr().err
    assert not (tmp_path / "s.txt").exists()


def test_bad_input_gives_a_message_and_writes_nothing(tmp_path, capsys):
    few, junk, out = tmp_path / "few.npy", tmp_path / "junk.npy", tmp_path / "out"
    write_paper_motions(few, synthetic_motions(4, seed=1))
    np.save(junk, np.zeros((3, 60, 5)))
    assert main(["motion", "train", str(few), "--out", str(out / "m.pt")]) == 1
    assert "holds 4 motion(s): training needs at least 10" in capsys.readouterr().err
    assert main(["motion", "train", str(junk), "--out", str(out / "m.pt")]) == 1
    assert "expected (motions, frames, 6)" in capsys.readouterr().err
    not_a_model = tmp_path / "m.pt"
    not_a_model.write_bytes(b"\x00" * 64)
    assert main(["motion", "sample", "--model", str(not_a_model), "--out",
                 str(out / "s.npy")]) == 1
    assert "is not a motion model" in capsys.readouterr().err
    assert main(["motion", "sample", "--model", str(not_a_model), "-n", "0", "--out",
                 str(out / "s.npy")]) == 1
    assert "need at least one sample" in capsys.readouterr().err
    assert not out.exists()
