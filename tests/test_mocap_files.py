"""Both motion layouts read back: bristle's motion file exactly (to float64 rounding), the
paper's (N, 60, 6) layout to float64 rounding of its Euler angles; the seed motions' padding;
one reader for every source; JSON errors that name the field."""

from __future__ import annotations

import json

import numpy as np
import pytest

from learn.mocap.read import read_motions
from learn.mocap.split import SplitOptions, contact_phase, split_take
from planner.brush_motions.motion import BrushMotion
from planner.brush_motions.motion_file import MotionFileError, read_motion_file, write_motion_file
from planner.brush_motions.paper_layout import PADDING, read_paper_motions, write_paper_motions
from tests.mocap_takes import TIP, painted_take


@pytest.fixture(scope="module")
def take(tmp_path_factory):
    path = tmp_path_factory.mktemp("take") / "take.csv"
    painted_take(path, seed=21, strokes=6)
    return path


@pytest.fixture(scope="module")
def split(take):
    from learn.mocap.synthetic_take import Session

    return split_take(take, SplitOptions(tip_offset=TIP)), Session()


def assert_same_motion(a: BrushMotion, b: BrushMotion, p_tol=1e-15, R_tol=1e-15):
    assert a.frames == b.frames
    assert np.abs(a.p - b.p).max() <= p_tol and np.abs(a.R - b.R).max() <= R_tol
    assert (a.t is None) == (b.t is None)
    if a.t is not None:
        assert np.array_equal(a.t, b.t)
    assert np.array_equal(a.centre, b.centre)
    assert (a.cell, a.contact, a.flags, a.source, a.index) == \
        (b.cell, b.contact, b.flags, b.source, b.index)


def test_the_motion_file_reads_back_to_float64_rounding(tmp_path, split):
    result, _ = split
    motions = result.motions
    motions[2] = BrushMotion(p=motions[2].p, R=motions[2].R, centre=motions[2].centre,
                             flags=("a flag",), source="x.csv", index=7)  # no time base, cell
    path = write_motion_file(tmp_path / "m.json", motions, result.metadata())
    back, metadata = read_motion_file(path)
    assert metadata == json.loads(json.dumps(result.metadata()))
    for a, b in zip(motions, back):
        assert_same_motion(a, b)
    assert metadata["take_frames"][0][0] == result.take.frames[result.strokes[0].rows[0]]


def test_the_paper_layout_reads_back_to_float64_rounding(tmp_path, split):
    result, _ = split
    phases = [contact_phase(m) for m in result.motions]
    short = [m for m in phases if m.frames <= 60]
    assert len(short) >= 2
    path = write_paper_motions(tmp_path / "seed.npy", short)
    back = read_paper_motions(path)
    for a, b in zip(short, back):
        assert a.frames == b.frames
        assert np.abs(a.p - b.p).max() < 1e-17 and np.abs(a.R - b.R).max() < 1e-14
    rows = np.load(path)
    assert rows.shape == (len(short), 60, 6) and np.all(rows[0, short[0].frames:] == PADDING)


def test_long_contact_phases_are_resampled_uniformly_in_time(tmp_path, split):
    result, _ = split
    long = [m for m in map(contact_phase, result.motions) if m.frames > 60][0]
    (back,) = read_paper_motions(write_paper_motions(tmp_path / "seed.npy", [long]))
    at = np.linspace(0, long.duration, 60)
    assert back.frames == 60
    assert np.abs(back.p[:, 0] - np.interp(at, long.t, long.p[:, 0])).max() < 1e-15
    assert np.allclose(back.p[[0, -1]], long.p[[0, -1]], atol=1e-15)


def test_the_seed_motions_padding_is_detected_and_round_trips(tmp_path, shared_data):
    source = shared_data / "motions_60x6.npy"
    motions = read_paper_motions(source)
    frames = np.array([m.frames for m in motions])
    assert len(motions) == 347 and frames.min() == 10 and frames.max() == 60
    assert 45 < frames.mean() < 55
    again = read_paper_motions(write_paper_motions(tmp_path / "again.npy", motions))
    for a, b in zip(motions, again):
        assert a.frames == b.frames
        assert np.abs(a.p - b.p).max() < 1e-17 and np.abs(a.R - b.R).max() < 1e-13
    original = np.load(source)
    assert np.abs(np.load(tmp_path / "again.npy")[:, :, 3:] - original[:, :, 3:]).max() < 1e-12


def test_one_reader_for_every_source(tmp_path, take, split):
    result, _ = split
    json_path = write_motion_file(tmp_path / "m.json", result.motions)
    npy_path = write_paper_motions(tmp_path / "m.npy", result.motions[:1])
    assert len(read_motions(json_path)) == len(read_motions(take, tip_offset=TIP)) == 6
    assert read_motions(npy_path)[0].frames == 60
    with pytest.raises(ValueError, match=r"unknown motion file type '.txt': expected one of "
                                         r".json, .npy, .csv"):
        read_motions(tmp_path / "m.txt")


@pytest.mark.parametrize("edit, message", [
    (lambda d: d["motions"][1]["p_mm"][3].__setitem__(2, float("nan")),
     "motions[1].p_mm[3][2]: nan: expected a finite number"),
    (lambda d: d["motions"][0]["q_wxyz"][5].pop(),
     "motions[0].q_wxyz[5]: expected 4 numbers, got"),
    (lambda d: d["motions"][0]["q_wxyz"][5].__setitem__(0, 2.0),
     "motions[0].q_wxyz[5]: norm "),
    (lambda d: d["motions"][2].__setitem__("contact", [5]),
     "motions[2].contact: [5]: expected [first, last] frame indices or null"),
    (lambda d: d["motions"][2].__setitem__("t_s", d["motions"][2]["t_s"][::-1]),
     "motions[2]: brush motion times must be"),
    (lambda d: d.__setitem__("version", 2), "version: 2: this bristle reads motion file version 1"),
    (lambda d: d.__setitem__("motions", []), "motions: expected a non-empty list of motions"),
])
def test_motion_file_errors_name_the_field(tmp_path, split, edit, message):
    result, _ = split
    path = write_motion_file(tmp_path / "m.json", result.motions)
    doc = json.loads(path.read_text())
    edit(doc)
    path.write_text(json.dumps(doc))
    with pytest.raises(MotionFileError) as e:
        read_motion_file(path)
    assert str(e.value).startswith(f"{path}: {message}")
