"""Painting with the artist's hand: the warp of a motion onto a stroke, the choice, and the
job with --hand (verified, strokes the arm cannot paint so left plain and listed)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from bristle.cli import main
from cell.brush import mark_width
from common.errors import UserError
from planner.brush_motions.motion import BrushMotion
from planner.brush_motions.motion_file import write_motion_file
from planner.brush_motions.warp import choose, contact_frames, motion_shape, warp_onto
from planner.strokes.stroke import POLYLINE, Stroke
from tests.test_replay import DOWN, drag


def straight(start, end, radius=0.006, grey=0.1) -> Stroke:
    return Stroke(POLYLINE, np.array([start, end], dtype=float), np.array([radius, radius]),
                  grey)


def test_a_motion_is_laid_onto_the_stroke_and_turned_with_it(cell):
    """A drag along +x leaning 20 deg, laid onto a stroke along +y twice as long: the contact
    frames follow the stroke's centreline, the press profile is the recorded one, the tilt is
    the recorded one, and the lean keeps its direction relative to the direction of travel
    (turned 90 deg with the path)."""
    brush = cell.tool.brush
    m = drag(length=0.03, press=0.004, tilt_deg=20.0)
    stroke = straight((0.1, 0.05), (0.1, 0.11))
    w = warp_onto(m, stroke, brush)
    a, b = contact_frames(w.motion)
    p = w.motion.p
    assert np.abs(p[a:b + 1, 0] - 0.1).max() < 1e-9
    assert p[a, 1] == pytest.approx(0.05, abs=1e-9) and p[b, 1] == pytest.approx(0.11, abs=1e-9)
    assert np.all(np.diff(p[a:b + 1, 1]) >= -1e-12)
    # densified between the recorded frames, which it keeps: every recorded height is there
    assert np.abs(p[:, 2][None, :] - m.p[:, 2][:, None]).min(axis=1).max() < 1e-12
    assert p[:, 2].min() == pytest.approx(m.p[:, 2].min())
    assert np.degrees(w.motion.tilt) == pytest.approx(20.0)
    lean = lambda mo: np.arctan2(-mo.axis[:, 1], -mo.axis[:, 0])  # noqa: E731  (toward handle)
    travel_m, travel_w = 0.0, np.pi / 2
    assert np.degrees(lean(w.motion) - travel_w) == pytest.approx(
        np.degrees(lean(m)[0] - travel_m), abs=1e-6)
    assert w.press_scale == 1.0


def held_at(yaw_deg: float, tilt_deg: float, press: float = 0.012) -> BrushMotion:
    """A drag along +x with the brush's face turned `yaw_deg` (about the paper's normal)
    and leaning `tilt_deg` about its own width axis."""
    m = drag(press=press, tilt_deg=0.0)
    R = (Rotation.from_euler("z", yaw_deg, degrees=True).as_matrix() @ DOWN
         @ Rotation.from_euler("x", -tilt_deg, degrees=True).as_matrix())
    return BrushMotion(m.p, np.tile(R, (m.frames, 1, 1)))


@pytest.mark.parametrize("yaw_deg, tilt_deg", [(0, 0), (20, 0), (45, 0), (70, 0), (-35, 0),
                                               (45, 30), (110, 25)])
def test_the_twist_gives_the_planned_width_and_deep_presses_are_scaled(cell, yaw_deg,
                                                                      tilt_deg):
    """The width the brush model paints with the warped motion (from its own rotations, not
    the warp's arithmetic) is the planned one, whatever the recorded yaw."""
    brush = cell.tool.brush
    recorded = held_at(yaw_deg, tilt_deg)  # deeper than press_max (6 mm)
    assert np.degrees(recorded.tilt) == pytest.approx(tilt_deg, abs=1e-5)
    for width in (0.004, 0.008, 0.012):
        w = warp_onto(recorded, straight((0.05, 0.1), (0.1, 0.1), width / 2), brush)
        a, b = contact_frames(w.motion)
        R, p = w.motion.R[a:b + 1], w.motion.p[a:b + 1]
        rel = np.arctan2(R[:, 1, 1], R[:, 0, 1]) - 0.0  # path along +x
        assert np.median(mark_width(brush, rel, -p[:, 2])) == pytest.approx(width, rel=0.02)
        assert np.degrees(w.motion.tilt) == pytest.approx(tilt_deg, abs=1e-5)
        assert w.press_scale == pytest.approx(brush.press_max / 0.012)
        assert -p[:, 2].min() == pytest.approx(brush.press_max)  # the deepest press


def test_the_motion_nearest_in_length_and_width_is_chosen(cell):
    brush = cell.tool.brush
    motions = [drag(length=L) for L in (0.01, 0.03, 0.06, 0.1)]
    shapes = [motion_shape(m, brush) for m in motions] + [None]
    assert choose(straight((0.0, 0.1), (0.055, 0.1)), shapes, brush) == 2
    assert choose(straight((0.0, 0.1), (0.012, 0.1)), shapes, brush) == 0


@pytest.fixture(scope="module")
def library(tmp_path_factory):
    """Motions of several lengths and leans, as a motion file."""
    folder = tmp_path_factory.mktemp("hand")
    motions = [drag(length=L, tilt_deg=a, press=0.004) for L in (0.02, 0.05, 0.1, 0.2)
               for a in (10.0, 25.0)]
    return write_motion_file(folder / "hand.json", motions)


def test_plan_with_the_hand_is_verified_and_reports_what_it_costs(library, tmp_path, capsys):
    from conftest import REPO

    out = tmp_path / "out"
    status = main(["plan", str(REPO / "examples" / "house.json"), "--out", str(out), "--hand",
                   str(library), "--workers", "1"])
    report = capsys.readouterr().out
    assert status == 0, report
    assert "OK: every check passed" in report
    painted = int(report.split("painted with the hand of")[1].split(": ")[1].split(" of")[0])
    assert painted > 0
    assert "PSNR" in report and "SSIM" in report and "program: strokes with the hand" in report
    assert (out / "hand_preview.png").is_file()
    rapid = (out / "rapid" / "Bristle.mod").read_text(encoding="latin-1")
    assert rapid.count(", hand motion ") == painted


def test_a_hand_with_no_motion_on_the_paper_is_refused(cell, tmp_path, capsys):
    from conftest import REPO

    above = BrushMotion(np.column_stack([np.linspace(0, 0.02, 5), np.zeros(5),
                                         np.full(5, 0.003)]), np.tile(DOWN, (5, 1, 1)))
    hand = write_motion_file(tmp_path / "air.json", [above])
    out = tmp_path / "out"
    assert main(["plan", str(REPO / "examples" / "house.json"), "--out", str(out), "--hand",
                 str(hand)]) == 1
    assert "none of its 1 motions touches the paper" in capsys.readouterr().err
    assert not (out / "rapid").exists()
    from bristle.hand import load_hand

    other = tmp_path / "strokes.txt"
    other.write_text("1 2 3\n")
    with pytest.raises(UserError, match="expected a bristle motion file"):
        load_hand(other)


def test_the_style_of_a_program_is_measured_on_its_trajectories(cell, scene):
    """Tilt and press from the forward kinematics of the planned joints: a plain stroke is
    vertical; a replayed drag leaning 25 deg is 25 deg."""
    import bristle
    from planner.motion.style import program_style
    from planner.ordering.operations import Paint, Replay

    plain = bristle.plan_motion(bristle.make_plan([straight((0.1, 0.1), (0.15, 0.1))], cell),
                                cell, scene, options=bristle.JobOptions(workers=1))
    (style,) = program_style(plain, cell, (Paint,))
    assert np.degrees(style.tilt) == pytest.approx(0.0, abs=1e-6)
    assert style.press_spread < 3e-4  # one press, but for what is left of the ramps in the core
    from bristle.replay_job import replay
    result = replay([drag(tilt_deg=25.0, press=0.004)], None, cell, scene=scene)
    (lean,) = program_style(result.program, cell, (Replay,))
    assert np.degrees(lean.tilt) == pytest.approx(25.0, abs=0.05)
    assert lean.press_spread > 0
