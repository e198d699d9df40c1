"""The Motive CSV reader: every layout by its labels, and a message naming the line or column
for each kind of bad file."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from learn.mocap.motive import MocapFileError, read_motive_csv
from learn.mocap.motive_writer import ExportBody, ExportStyle, write_motive_csv
from learn.mocap.synthetic_take import MARKERS
from learn.mocap.track import MAX_FILLED_GAP_S, pose_track
from tests.mocap_takes import still_take

LAYOUTS = [
    ExportStyle(version="1.21", units="Meters", marker_error=True, markers=True),
    ExportStyle(version="1.22", units="Centimeters", start_frame=1200),
    ExportStyle(version="1.23", units="Millimeters", markers=True, time_decimals=3),
    ExportStyle(version="1.24", units="Meters", timecode=True, marker_error=True,
                capture_rate=240.0),
    ExportStyle(version="1.25", units="Millimeters", timecode=True, markers=True,
                marker_error=True, export_rate=100.0, capture_rate=200.0, start_frame=17),
]


def moving_bodies(n: int, rng) -> list[ExportBody]:
    t = np.arange(n) / 120
    bodies = []
    for k, name in enumerate(["Palette", "Brush", "Paper"]):
        p = np.column_stack([np.sin(t + k), np.cos(2 * t), 0.5 + 0.1 * t]) * (k + 1) / 3
        q = Rotation.from_rotvec(np.column_stack([t, -t / 2, 0.3 * np.ones(n) * k])).as_quat()
        hidden = np.zeros(n, bool)
        hidden[10 + 5 * k:14 + 5 * k] = True
        bodies.append(ExportBody(name, p, q, hidden, MARKERS))
    return bodies


@pytest.mark.parametrize("style", LAYOUTS, ids=lambda s: s.version)
def test_every_layout_reads_back_the_poses_written(tmp_path, style):
    rng = np.random.default_rng(3)
    bodies = moving_bodies(60, rng)
    path = tmp_path / "take.csv"
    write_motive_csv(path, bodies, style, rng)
    take = read_motive_csv(path, ["Paper", "Brush"])
    assert take.version == style.version
    assert take.rigid_bodies == ("Palette", "Brush", "Paper")
    assert take.frames[0] == style.start_frame and np.all(np.diff(take.frames) == 1)
    assert take.t == pytest.approx(take.frames / style.export_rate, abs=10 ** -style.time_decimals)
    rounding = 10 ** -style.time_decimals / 59  # Time rounded, over 59 frame intervals
    assert take.frame_time == pytest.approx(1 / style.export_rate, abs=rounding)
    for body in bodies[1:]:
        raw = take.bodies[body.name]
        assert np.array_equal(raw.valid, ~body.hidden)
        digits = {"Meters": 1e-6, "Centimeters": 1e-8, "Millimeters": 1e-9}[style.units]
        assert np.abs(raw.p[raw.valid] - body.p[~body.hidden]).max() <= digits
        same = np.abs(np.sum(raw.q[raw.valid] * body.q[~body.hidden], axis=1))
        assert same.min() > 1 - 1e-10


def test_the_label_rows_not_their_count_locate_the_bodies(tmp_path):
    """An extra label row (as 1.25's Parent) and reordered bodies change nothing."""
    rng = np.random.default_rng(0)
    bodies = moving_bodies(30, rng)
    a, b = tmp_path / "a.csv", tmp_path / "b.csv"
    write_motive_csv(a, bodies, ExportStyle(version="1.23"), rng)
    write_motive_csv(b, bodies[::-1], ExportStyle(version="1.25", timecode=True), rng)
    ta, tb = (read_motive_csv(p, ["Brush"]).bodies["Brush"] for p in (a, b))
    assert np.array_equal(ta.p, tb.p, equal_nan=True)
    assert ta.columns == (10, 11, 12, 13, 14, 15, 16) and tb.columns == (11, 12, 13, 14, 15, 16, 17)


def test_short_gaps_are_filled_and_long_ones_reported(tmp_path):
    t = np.arange(600) / 120
    p = np.column_stack([0.05 * np.sin(2 * np.pi * t), 0.03 * np.cos(3 * t), 0.01 * t])
    q = Rotation.from_rotvec(np.column_stack([0.5 * np.sin(t), 0.2 * t, 0.1 + 0 * t])).as_quat()
    hidden = np.zeros(600, bool)
    longest = int(round(MAX_FILLED_GAP_S * 120))
    assert longest == 10
    hidden[100:100 + longest] = True  # filled
    hidden[300:300 + longest + 1] = True  # one frame too long: reported
    track = pose_track("Brush", t, np.where(hidden[:, None], np.nan, p),
                       np.where(hidden[:, None], np.nan, q), 1 / 120)
    assert track.filled[100:110].all() and not track.filled[300:311].any()
    assert [(g.first, g.last) for g in track.gaps] == [(300, 310)]
    assert np.abs(track.p[100:110] - p[100:110]).max() < 1e-4
    turn = Rotation.from_quat(track.q[100:110]).inv() * Rotation.from_quat(q[100:110])
    assert np.degrees(turn.magnitude()).max() < 0.01


def test_smoothing_does_not_lag(tmp_path):
    """A 2 Hz sway with 0.1 mm noise: the smoothed path is closer to the truth than the raw
    one, with no delay (a 1-frame lag alone would cost 0.5 mm here)."""
    t = np.arange(1200) / 120
    truth = np.column_stack([0.01 * np.sin(2 * np.pi * 2 * t), np.zeros_like(t), np.zeros_like(t)])
    noisy = truth + np.random.default_rng(1).normal(0, 1e-4, truth.shape)
    q = np.tile([0.0, 0.0, 0.0, 1.0], (1200, 1))
    track = pose_track("Brush", t, noisy, q, 1 / 120)
    error = np.linalg.norm(track.p - truth, axis=1)
    assert error.mean() < 0.6 * np.linalg.norm(noisy - truth, axis=1).mean()
    lags = [np.abs(np.roll(track.p[:, 0], k) - truth[:, 0])[20:-20].mean() for k in (-1, 0, 1)]
    assert np.argmin(lags) == 1


# -- bad files: the message names the line or column and what was expected ---------------------


def test_a_truncated_file_names_its_last_line(tmp_path):
    path = tmp_path / "take.csv"
    still_take(path)
    text = path.read_text()
    path.write_text(text[:text.rindex("\n", 0, len(text) - 1) + 30])
    with pytest.raises(MocapFileError) as e:
        read_motive_csv(path, ["Brush"])
    assert str(e.value) == (f"{path}: line 47: 4 cells, expected 16 as in the header (line 7): "
                            f"the file ends mid-row (truncated)")
    path.write_text(text[:text.rindex("\n", 0, len(text) - 1) + 1])
    with pytest.raises(MocapFileError) as e:
        read_motive_csv(path, ["Brush"])
    assert str(e.value) == (f"{path}: line 1 says Total Exported Frames 40, the file has 39 "
                            f"frame rows (lines 8-46): the file is truncated")


def test_a_missing_rigid_body_names_the_bodies_there_are(tmp_path):
    path = tmp_path / "take.csv"
    still_take(path)
    with pytest.raises(MocapFileError) as e:
        read_motive_csv(path, ["Brsh"])
    assert str(e.value) == (f"{path}: no rigid body 'Brsh' in the Name row: the file has rigid "
                            f"bodies 'Brush', 'Paper'")


def test_nan_text_names_line_and_column(tmp_path):
    path = tmp_path / "take.csv"
    still_take(path)
    lines = path.read_text().splitlines()
    cells = lines[11].split(",")
    cells[4] = "NaN"
    lines[11] = ",".join(cells)
    path.write_text("\n".join(lines))
    with pytest.raises(MocapFileError) as e:
        read_motive_csv(path, ["Brush"])
    assert str(e.value) == (f"{path}: line 12, column 5 (Brush Rotation Z): 'NaN' is not a "
                            f"number: expected a number, or an empty cell where the body was "
                            f"occluded")


@pytest.mark.parametrize("edit, message", [
    (lambda s: s.replace("Length Units,Meters", "Length Units,Inches"),
     "line 1: Length Units 'Inches': expected Meters, Millimeters or Centimeters"),
    (lambda s: s.replace("Rotation Type,Quaternion", "Rotation Type,XYZ"),
     "line 1: Rotation Type 'XYZ': expected Quaternion (export the take with quaternion "
     "rotations)"),
    (lambda s: s.replace("Format Version,1.23", "Format Version,1.1"),
     "line 1: Format Version '1.1': expected one of 1.21, 1.22, 1.23, 1.24, 1.25"),
    (lambda s: s.replace("Time (Seconds)", "Seconds"),
     "line 7, column 2: 'Seconds': expected 'Time (Seconds)'"),
    (lambda s: s.replace("\nFrame,", "\nFrames,"),
     "no header row starting 'Frame,Time (Seconds)' in its 47 lines: the file is truncated or "
     "not a Motive export"),
    (lambda s: s.replace("\n20,", "\n20,0.1,", 1),
     "line 28: 17 cells, expected 16 as in the header (line 7): the header does not match the "
     "data"),
    (lambda s: s.replace("\n20,0.166667", "\n20,0.1", 1),
     "line 28, column 2 (Time): 0.1 does not follow 0.158333: expected increasing values"),
])
def test_bad_settings_and_headers_are_named(tmp_path, edit, message):
    path = tmp_path / "take.csv"
    still_take(path)
    path.write_text(edit(path.read_text().replace("\r\n", "\n")))
    with pytest.raises(MocapFileError) as e:
        read_motive_csv(path, ["Brush"])
    assert str(e.value) == f"{path}: {message}"


def test_a_quaternion_that_is_not_a_rotation_is_refused(tmp_path):
    path = tmp_path / "take.csv"
    still_take(path)
    path.write_text(path.read_text().replace("\n5,0.041667,0.000000,0.000000,0.000000,1.000000",
                                             "\n5,0.041667,0.000000,0.000000,0.000000,0.500000"))
    with pytest.raises(MocapFileError, match=r"line 13, columns 3-6 \(Brush Rotation\): "
                                             r"quaternion of norm 0.500"):
        read_motive_csv(path, ["Brush"])
