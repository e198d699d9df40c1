"""Segmentation and the tip against the ground truth of generated takes: exactly the strokes
painted, contact within 2 frames, tip path within 0.5 mm RMS, the right cell; the brush
frame's convention; the pivot; and the takes that cannot be used."""

from __future__ import annotations

import numpy as np
import pytest

from learn.mocap.motive import MocapFileError
from learn.mocap.motive_writer import ExportStyle
from learn.mocap.pivot import calibrate_pivot, pivot_from_take
from learn.mocap.split import SplitOptions, split_take, usable_motions
from learn.mocap.synthetic_strokes import from_paper_motion
from learn.mocap.synthetic_take import Session, write_pivot_take, write_take
from learn.mocap.tip import tip_frame, tip_path
from planner.brush_motions.sheet import Grid
from learn.mocap.track import PoseTrack
from planner.brush_motions.paper_layout import read_paper_motions
from tests.mocap_takes import TIP, compare, painted_take

TIP_RMS_M = 0.5e-3
CONTACT_FRAMES = 2

SESSIONS = {  # several seeds, both worlds, all units, every format version, rates that differ
    "1.21-m-yup": Session(style=ExportStyle(version="1.21", units="Meters", markers=True,
                                            marker_error=True), up="y", gap_in_contact=(3,)),
    "1.22-cm-zup": Session(style=ExportStyle(version="1.22", units="Centimeters",
                                             start_frame=1200), up="z", paper_drift_mm=4.0),
    "1.23-mm-yup": Session(style=ExportStyle(version="1.23", units="Millimeters",
                                             capture_rate=240.0, time_decimals=3), up="y",
                           short_gaps=25, gap_in_contact=(0, 7)),
    "1.24-m-zup": Session(style=ExportStyle(version="1.24", units="Meters", timecode=True,
                                            start_frame=37), up="z", travel_gaps=4),
    "1.25-mm-yup": Session(style=ExportStyle(version="1.25", units="Millimeters", timecode=True,
                                             markers=True, marker_error=True), up="y",
                           paper_drift_mm=2.0, gap_in_contact=(12,)),
}


@pytest.fixture(scope="module", params=list(SESSIONS), ids=list(SESSIONS))
def split_and_truth(request, tmp_path_factory):
    session = SESSIONS[request.param]
    path = tmp_path_factory.mktemp("takes") / f"{request.param}.csv"
    truth = painted_take(path, seed=list(SESSIONS).index(request.param) + 11, session=session)
    return split_take(path, SplitOptions(tip_offset=TIP)), truth


def test_exactly_the_painted_strokes_are_found_on_their_cells(split_and_truth):
    result, truth = split_and_truth
    assert len(result.strokes) == len(truth.strokes) == 20
    assert not result.issues
    c = compare(result, truth)
    assert c.cell_right.all()
    assert np.abs(c.start).max() <= CONTACT_FRAMES and np.abs(c.end).max() <= CONTACT_FRAMES
    assert c.tip_rms.max() < TIP_RMS_M


def test_long_gaps_inside_a_contact_are_flagged_and_nowhere_else(split_and_truth):
    result, truth = split_and_truth
    flagged = [s.motion.index for s in result.strokes if s.motion.flags]
    assert flagged == sorted(truth.session.gap_in_contact)
    for k in flagged:
        (flag,) = result.strokes[k].motion.flags
        assert flag.startswith("Brush hidden for 0.1") and flag.endswith(": not interpolated")


def test_each_stroke_keeps_a_quarter_second_of_approach_and_lift_off(split_and_truth):
    result, _ = split_and_truth
    for s in result.strokes:
        m = s.motion
        assert m.t[m.contact[0]] == pytest.approx(0.25, abs=0.002)
        assert m.duration - m.t[m.contact[1]] == pytest.approx(0.25, abs=0.002)
        assert m.p[0, 2] > 0.004 and m.p[-1, 2] > 0.004  # above the paper at both ends


def test_limits_in_seconds_hold_at_another_export_rate(tmp_path):
    """At 240 fps the gap limit, smoothing window, approach and lift-off are as many
    seconds (twice the frames), and 2 frames at 120 fps are 4 here."""
    session = Session(style=ExportStyle(export_rate=240.0, capture_rate=240.0),
                      gap_in_contact=(2,))
    path = tmp_path / "take.csv"
    truth = painted_take(path, seed=17, strokes=8, session=session)
    result = split_take(path, SplitOptions(tip_offset=TIP))
    c = compare(result, truth)
    assert c.cell_right.all() and not result.issues
    assert np.abs(c.start).max() <= 2 * CONTACT_FRAMES and np.abs(c.end).max() <= 2 * CONTACT_FRAMES
    assert c.tip_rms.max() < TIP_RMS_M
    assert [bool(s.motion.flags) for s in result.strokes] == [k == 2 for k in range(8)]
    m = result.strokes[0].motion
    assert m.t[m.contact[0]] == pytest.approx(0.25, abs=0.001)


def test_a_wrong_tip_offset_breaks_the_tip_bar(tmp_path):
    """Negative control: 1 mm of error in the tip offset, across the brush, costs more than
    the 0.5 mm the right offset stays within."""
    path = tmp_path / "take.csv"
    truth = painted_take(path, seed=3, strokes=8)
    wrong = (TIP[0] + 0.001, TIP[1], TIP[2])
    right = compare(split_take(path, SplitOptions(tip_offset=TIP)), truth)
    off = compare(split_take(path, SplitOptions(tip_offset=wrong)), truth)
    assert right.tip_rms.max() < TIP_RMS_M < off.tip_rms.min()


def test_the_papers_recorded_motions_painted_in_a_take_come_back(tmp_path, shared_data):
    motions = read_paper_motions(shared_data / "motions_60x6.npy")
    contacts = [c for c in map(from_paper_motion, motions) if c is not None]
    assert len(contacts) == 216
    path = tmp_path / "take.csv"
    picked = [contacts[i] for i in np.random.default_rng(5).choice(len(contacts), 20, False)]
    truth = painted_take(path, seed=5, contacts=picked, session=Session(up="z"))
    result = split_take(path, SplitOptions(tip_offset=TIP))
    c = compare(result, truth)
    assert c.cell_right.all() and not result.issues
    assert np.abs(c.start).max() <= CONTACT_FRAMES and np.abs(c.end).max() <= CONTACT_FRAMES
    assert c.tip_rms.max() < TIP_RMS_M


# -- frames ------------------------------------------------------------------------------------


def still_track(name, p, q, n=5):
    return PoseTrack(name, np.tile(p, (n, 1)), np.tile(q, (n, 1)), np.ones(n, bool),
                     np.zeros(n, bool), ())


def test_the_brush_frame_points_out_of_the_brush_and_keeps_the_bodys_x():
    """A brush held upright over the sheet, markers 150 mm up the handle, body unrotated:
    the tip is 150 mm below the body, T's z points down (tilt 0), T's x is B's x."""
    assert np.allclose(tip_frame([0, 0, -0.15]), np.diag([1.0, -1.0, -1.0]))
    paper = still_track("Paper", [0.3, 0.2, 0.7], [0, 0, 0, 1])
    brush = still_track("Brush", [0.35, 0.25, 0.85], [0, 0, 0, 1])
    tip = tip_path(np.arange(5) / 120, paper, brush, np.array([0, 0, -0.15]))
    assert np.allclose(tip.p, [0.05, 0.05, 0.0])
    assert np.allclose(tip.R[:, :, 2], [0, 0, -1]) and np.allclose(tip.R[:, :, 0], [1, 0, 0])
    # a body whose x runs along the brush: T's x comes from B's y
    R = tip_frame([0.15, 0.0, 0.01])
    assert np.allclose(R[:, 2], np.array([0.15, 0, 0.01]) / np.hypot(0.15, 0.01))
    assert np.allclose(R[:, 0], [0, 1, 0]) and np.isclose(np.linalg.det(R), 1)


def test_the_sheet_frame_not_the_world_sets_the_height():
    """The same tip over a sheet turned to Y-up: positions in S are unchanged."""
    from scipy.spatial.transform import Rotation

    to_y_up = Rotation.from_euler("x", 90, degrees=True)
    p_WS, p_WB = np.array([0.3, 0.2, 0.7]), np.array([0.35, 0.25, 0.85])
    paper = still_track("Paper", to_y_up.apply(p_WS), to_y_up.as_quat())
    brush = still_track("Brush", to_y_up.apply(p_WB), to_y_up.as_quat())
    tip = tip_path(np.arange(5) / 120, paper, brush, np.array([0, 0, -0.15]))
    assert np.allclose(tip.p, [0.05, 0.05, 0.0])


# -- pivot -------------------------------------------------------------------------------------


@pytest.mark.parametrize("seed, up, version, units", [(1, "y", "1.21", "Meters"),
                                                      (2, "z", "1.23", "Millimeters"),
                                                      (3, "y", "1.25", "Centimeters")])
def test_a_pivot_take_gives_the_tip_within_half_a_millimetre(tmp_path, seed, up, version, units):
    tip = np.array([0.003, 0.002, -0.17]) * (1 + 0.1 * seed)
    session = Session(up=up, tip_offset=tuple(tip), style=ExportStyle(version=version, units=units))
    path = tmp_path / "pivot.csv"
    write_pivot_take(path, session, seed)
    pivot = pivot_from_take(path, "Brush")
    assert np.linalg.norm(pivot.p_BT - tip) < 0.5e-3
    assert pivot.residual_rms < 0.5e-3 and pivot.turn_deg[1] > 10


def test_a_pivot_take_without_enough_rotation_is_refused(tmp_path):
    path = tmp_path / "pivot.csv"
    write_pivot_take(path, Session(), seed=1, cone_deg=2.0)
    with pytest.raises(MocapFileError, match=r"the brush turned [\d.]+ and [\d.]+ deg RMS about "
                                             r"its two main axes: a pivot take must turn it at "
                                             r"least 5 deg about two different axes"):
        pivot_from_take(path, "Brush")


def test_a_tip_that_slips_during_the_pivot_is_refused():
    from scipy.spatial.transform import Rotation

    turns = Rotation.from_rotvec(np.random.default_rng(0).normal(0, 0.3, (200, 3)))
    p = -turns.apply([0, 0, -0.16]) + np.linspace(0, 0.02, 200)[:, None] * [1, 0, 0]
    with pytest.raises(MocapFileError, match=r"the tip moved [\d.]+ mm RMS about the pivot point"):
        calibrate_pivot(p, turns.as_quat())


# -- takes that cannot be used -----------------------------------------------------------------


def test_a_fully_hidden_stroke_is_reported_with_its_lines(tmp_path):
    path = tmp_path / "take.csv"
    truth = painted_take(path, seed=8, strokes=8, session=Session(hidden_strokes=(4,)))
    result = split_take(path, SplitOptions(tip_offset=TIP))
    assert len(result.strokes) == 7
    (issue,) = result.issues
    a, e = truth.strokes[4].contact
    assert issue.kind == "dropped" and f"lines {a - 6 + 8}-{e + 6 + 8}:" in issue.why
    assert "a stroke may be hidden at frames" in issue.why
    with pytest.raises(MocapFileError, match=r"1 painted stroke\(s\) could not be kept"):
        usable_motions(result)
    assert len(usable_motions(result, allow_dropped=True)) == 7


def test_a_take_without_contact_is_an_error(tmp_path):
    path = tmp_path / "take.csv"
    write_take(path, [], [], Session(), seed=1)
    with pytest.raises(MocapFileError, match=r"no contact: the tip never reached the cut-off of 0 "
                                             r"mm \(lowest [\d.]+ mm, at line \d+\): expected "
                                             r"strokes painted on the sheet"):
        split_take(path, SplitOptions(tip_offset=TIP))


def test_strokes_outside_the_grid_are_dropped_by_name(tmp_path):
    path = tmp_path / "take.csv"
    truth = painted_take(path, seed=9)
    result = split_take(path, SplitOptions(tip_offset=TIP, grid=Grid(columns=4, rows=4)))
    top_row = [k for k, s in enumerate(truth.strokes) if s.cell > 16]
    assert len(result.strokes) == 16 and len(result.issues) == 4 == len(top_row)
    assert all(i.kind == "dropped" and "lies outside the 4x4 grid" in i.why for i in result.issues)
