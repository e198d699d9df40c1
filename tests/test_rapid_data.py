"""RAPID data literals: formatting and parsing round trips, against independent references.

Quaternions are checked against scipy's Rotation (a different implementation); numbers
go through RAPID text and float32 (the controller's `num`) and come back within the
round-trip tolerances the verifier promises (0.01 mm, 1e-5 on quaternion components).
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from postprocess.rapid import data as rd
from postprocess.rapid.reader import RapidSyntaxError, parse_literal


def _poses(n: int, seed: int = 0, reach: float = 1.0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    X = np.tile(np.eye(4), (n, 1, 1))
    X[:, :3, :3] = Rotation.random(n, random_state=seed).as_matrix()
    X[:, :3, 3] = rng.uniform(-reach, reach, (n, 3))
    return X


def test_quaternion_matches_scipy_and_is_canonical():
    R = Rotation.random(500, random_state=1)
    for rot, xyzw in zip(R.as_matrix(), R.as_quat()):
        q = rd.quaternion_of(rot)
        ref = np.roll(xyzw, 1)  # scipy: scalar last
        ref = ref if ref[0] > 0 else -ref
        assert q[0] >= 0
        np.testing.assert_allclose(q, ref, atol=1e-12)
        np.testing.assert_allclose(rd.rotation_of(q), rot, atol=1e-12)


def test_quaternions_in_a_batch_match_scipy_and_each_alone():
    """The writer turns all targets in one batch: each row as scipy has it (half turns
    included, where the largest component is not q1) and as the one-matrix call."""
    R = np.concatenate([Rotation.random(500, random_state=4).as_matrix(),
                        Rotation.from_rotvec(np.pi * np.eye(3)).as_matrix()])
    q = rd.quaternion_of(R)
    ref = np.roll(Rotation.from_matrix(R).as_quat(), 1, axis=1)
    lead = ref[np.arange(len(ref)), np.argmax(np.abs(ref) > 1e-12, axis=1)]
    np.testing.assert_allclose(q, np.where(lead[:, None] > 0, ref, -ref), atol=1e-12)
    assert np.array_equal(q, np.array([rd.quaternion_of(r) for r in R]))
    texts = rd.robtarget_texts(_poses(50, seed=5), np.tile([0, -1, 2, 4], (50, 1)))
    assert texts == [rd.robtarget_text(X, [0, -1, 2, 4]) for X in _poses(50, seed=5)]


@pytest.mark.parametrize("angle", [np.pi, np.pi - 1e-9])
def test_quaternion_of_half_turns(angle):
    """Near q1 = 0 the sign is fixed by the first nonzero component, and stays a rotation."""
    rot = Rotation.from_rotvec(angle * np.array([0.0, 0.6, 0.8])).as_matrix()
    q = rd.quaternion_of(rot)
    assert q[np.flatnonzero(np.abs(q) > 1e-12)[0]] > 0
    np.testing.assert_allclose(rd.rotation_of(q), rot, atol=1e-9)


def test_robtarget_round_trip_through_text_and_float32():
    """Printed, parsed as float32, read back: within 0.01 mm and 1e-5, |q| within 1e-7."""
    X = _poses(2000, seed=2, reach=1.0)
    cf = np.array([1, -2, 3, 5])
    worst_p, worst_q, worst_norm = 0.0, 0.0, 0.0
    for pose in X:
        text = rd.robtarget_text(pose, cf)
        printed = np.array([float(v) for v in text.split("],[")[1].split(",")])
        worst_norm = max(worst_norm, abs(np.linalg.norm(printed) - 1.0))
        rt = rd.as_robtarget(parse_literal(text))
        worst_p = max(worst_p, np.abs(rt.X[:3, 3] - pose[:3, 3]).max())
        worst_q = max(worst_q, np.abs(rt.quat - rd.quaternion_of(pose[:3, :3])).max())
        assert list(rt.cf) == list(cf)
    assert worst_p < 1e-5, f"position error {worst_p * 1e3:.5f} mm"
    assert worst_q < 1e-5
    assert worst_norm < 1e-7
    assert "[9E9,9E9,9E9,9E9,9E9,9E9]" in rd.robtarget_text(X[0], cf)


def test_quaternions_are_printed_with_at_least_six_decimals():
    text = rd.robtarget_text(_poses(1)[0], np.zeros(4))
    quat = text.split("],[")[1]
    assert all(len(v.split(".")[1]) >= 6 for v in quat.split(","))


def test_jointtarget_round_trip():
    q = np.radians([-164.9, 109.99, -0.0001, 159.5, -119.0, 399.9])
    back = rd.as_jointtarget(parse_literal(rd.jointtarget_text(q)))
    np.testing.assert_allclose(back, q, atol=np.radians(1e-4))


def test_tool_wobj_speed_zone_round_trips():
    X = _poses(2, seed=3, reach=0.3)
    tool = rd.as_tooldata(parse_literal(rd.tooldata_text(X[0], 0.25, np.array([0.0, 0.01, 0.05]))))
    np.testing.assert_allclose(tool.X_FT, X[0], atol=1e-5)
    assert tool.mass == pytest.approx(0.25, abs=1e-6)
    np.testing.assert_allclose(tool.cog, [0.0, 0.01, 0.05], atol=1e-8)
    np.testing.assert_allclose(rd.as_wobjdata(parse_literal(rd.wobjdata_text(X[1]))), X[1],
                               atol=1e-5)
    assert rd.as_speeddata(parse_literal(rd.speeddata_text(123.4))) == (
        pytest.approx(123.4, abs=1e-4), 500.0)
    assert rd.as_zonedata(parse_literal(rd.zonedata_text(0.5))) == pytest.approx(0.5)


def test_no_negative_zero():
    assert rd.fmt(-0.0000001, 3) == "0.000"
    assert rd.fmt(-0.0006, 3) == "-0.001"


@pytest.mark.parametrize("text, match", [
    ("[[1,2,3],[1,0.1,0,0],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]]", "not a unit quaternion"),
    ("[[1,2,3],[1,0,0,0],[0,0,0,9],[9E9,9E9,9E9,9E9,9E9,9E9]]", "cfx"),
    ("[[1,2,3],[1,0,0,0],[0,0.5,0,1],[9E9,9E9,9E9,9E9,9E9,9E9]]", "4 integers"),
    ("[[1,2,3],[1,0,0,0],[0,0,0,0],[0,9E9,9E9,9E9,9E9,9E9]]", "external axes"),
    ("[[1,2],[1,0,0,0],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]]", "position"),
])
def test_bad_robtargets_are_rejected(text, match):
    with pytest.raises(rd.RapidDataError, match=match):
        rd.as_robtarget(parse_literal(text))


def test_robtargets_in_a_batch_are_what_each_gives_alone():
    """Good and bad robtargets mixed, and quaternions at the norm tolerance from either side:
    the batch gives each value as_robtarget's RobTarget, or its error."""
    eax = "[9E9,9E9,9E9,9E9,9E9,9E9]"
    tol = rd.QUAT_NORM_TOL
    texts = [rd.robtarget_text(X, np.array([k % 3 - 1, 0, k % 4, k % 8]))
             for k, X in enumerate(_poses(50, seed=4))]
    texts += [f"[[1,2,3],[{1 + f * tol},0,0,0],[0,0,0,0],{eax}]" for f in (0.99, 1.01, -0.99)]
    texts += [f"[[1,2,3],[1,0,0,0],[0,0,0,{cfx}],{eax}]" for cfx in (-1, 7, 8, 2.5)]
    texts += ["[[1,2,3],[1,0,0,0],[0,0,0,0],[0,9E9,9E9,9E9,9E9,9E9]]",
              f"[[1,2],[1,0,0,0],[0,0,0,0],{eax}]", f"[[1,2,3],[1,0,0,0],[0,0,0],{eax}]",
              f"[[1,2,TRUE],[1,0,0,0],[0,0,0,0],{eax}]", "[[1,2,3],[1,0,0,0],[0,0,0,0]]"]
    values = [parse_literal(t) for t in texts]
    batch = rd.robtargets(values)
    errors = 0
    for value, got in zip(values, batch):
        try:
            alone = rd.as_robtarget(value)
        except rd.RapidDataError as exc:
            errors += 1
            assert isinstance(got, rd.RapidDataError) and str(got) == str(exc)
            continue
        assert isinstance(got, rd.RobTarget)
        for field in ("p", "cf", "quat"):
            assert np.array_equal(getattr(got, field), getattr(alone, field))
            assert getattr(got, field).dtype == getattr(alone, field).dtype
    assert errors == 9


def test_bad_records_are_rejected():
    with pytest.raises(rd.RapidDataError, match="mass"):
        rd.as_tooldata(parse_literal("[TRUE,[[0,0,1],[1,0,0,0]],[0,[0,0,0],[1,0,0,0],0,0,0]]"))
    with pytest.raises(rd.RapidDataError, match="robhold"):
        rd.as_wobjdata(parse_literal('[TRUE,TRUE,"",[[0,0,0],[1,0,0,0]],[[0,0,0],[1,0,0,0]]]'))
    with pytest.raises(rd.RapidDataError, match="v_tcp"):
        rd.as_speeddata(parse_literal("[0,500,5000,1000]"))
    with pytest.raises(RapidSyntaxError, match="constant"):
        parse_literal("[1, x]")


def test_predefined_zone_names_and_declared_zones():
    from postprocess.rapid.symbols import zone_name
    assert zone_name(None) == ("fine", None)
    assert zone_name(0.005) == ("z5", None)
    assert zone_name(0.0003) == ("z0", None)  # RAPID's z0 is 0.3 mm
    name, decl = zone_name(0.0015)
    assert name == "zB1_5" and rd.as_zonedata(parse_literal(decl)) == pytest.approx(1.5)


def test_the_verifiers_conversion_memo_does_not_take_0_for_false():
    """The verifier converts each zone and speed as written once; FALSE and 0 are equal as
    tuples, so a zonedata whose finep is 0 must still be converted (and rejected)."""
    from postprocess.verify.moves import _Converted

    zones = _Converted(rd.as_zonedata)
    good = parse_literal(rd.zonedata_text(1.0))
    assert zones(good) == pytest.approx(1.0)
    bad = (0.0,) + good[1:]
    assert bad == good  # what a memo keyed by the value would have confused
    with pytest.raises(rd.RapidDataError, match="finep"):
        zones(bad)
