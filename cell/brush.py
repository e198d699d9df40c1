"""The brush's mark model: how wide a mark it paints for a yaw and a press, and the inverse.

Forward model (all parameters from `BrushSpec`, so a calibration can fit them there):

    mark_width(rel_yaw, press) = f(press) * contact_width(rel_yaw)

* `rel_yaw` is the angle from the path tangent to the brush's face normal (the tool y
  axis, see `planner.motion.toolpath`): 0 = flat face across the path = widest mark.
* Flat brush: the loaded bristles touch the surface in a stadium, a W x T rectangle whose
  ends have splayed into half discs of diameter T (W = width, T = thickness). Its extent
  across the path is `contact_width = T + (W - T) |cos(rel_yaw)|`: W face-on, T edge-on,
  and monotone in between. (A sharp W x T rectangle, `W |cos| + T |sin|`, would paint its
  widest mark across the diagonal, about 14 deg off face-on for the default brush, which a
  real brush's rounded tuft does not; its width/yaw curve is not one-to-one either.)
* Round brush: `contact_width = W` (the diameter) whatever the yaw.
* Press factor: the bristles splay as they are pressed, so
  `f(press) = c + (1 - c) * min(press / press_full, 1)`, from `c = CONTACT_FRACTION` at
  first contact to 1 at `press_full` and flat beyond it; no contact (press < 0) paints 0.

Inverse (`pose_for_width`), chosen for paint quality:

* Flat brush: one fixed press, `nominal_press` = halfway between `press_full` and
  `press_max`, and the width set by turning the brush (as the paper's painters did). On
  that plateau of f the width does not change with a canvas that is off flat or a TCP
  that is off in z by up to (press_max - press_full) / 2 either way, and the paint load
  per length stays the same all along the stroke. The yaw alone spans T .. W.
* Round brush: its width can only come from the press, between `MIN_PRESS_FRACTION` of
  `press_full` (lighter than that the brush skips on an uneven canvas) and `press_full`.
* A width outside the brush's range is clamped to the nearest width it can paint and
  flagged (`too_narrow`, `too_wide`): the caller reports it or splits the stroke into
  passes, it is never silently changed.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cell.layout import BrushSpec

#: Mark width at first contact as a fraction of the full-press width (both brush kinds).
#: A placeholder until a calibration fits it (a candidate BrushSpec field).
CONTACT_FRACTION = 0.4
#: Lightest press the inverse uses for a round brush, as a fraction of press_full.
MIN_PRESS_FRACTION = 0.25
_REL = 1e-9  # relative slack in the range tests (floating point round-off only)


def check_brush(brush: BrushSpec) -> None:
    """Raise ValueError naming the field when the parameters make no physical sense."""
    if brush.kind not in ("flat", "round"):
        raise ValueError(f"brush.kind must be 'flat' or 'round', got {brush.kind!r}")
    for name in ("width", "thickness", "length", "press_full", "press_max", "paint_per_dip"):
        value = getattr(brush, name)
        if not (np.isfinite(value) and value > 0):
            raise ValueError(f"brush.{name} must be a positive length, got {value!r}")
    if brush.kind == "flat" and brush.thickness > brush.width:
        raise ValueError(f"brush.thickness ({brush.thickness} m) must not exceed brush.width "
                         f"({brush.width} m) for a flat brush")
    if not brush.press_full <= brush.press_max < brush.length:
        raise ValueError(f"brush presses must satisfy press_full <= press_max < length, got "
                         f"{brush.press_full}, {brush.press_max}, {brush.length} m")


def press_factor(brush: BrushSpec, press) -> np.ndarray:
    """Fraction of the full-press mark width painted at `press` (m below the surface)."""
    press = np.asarray(press, dtype=float)
    ramp = np.clip(press / brush.press_full, 0.0, 1.0)
    return np.where(press < 0.0, 0.0, CONTACT_FRACTION + (1.0 - CONTACT_FRACTION) * ramp)


def contact_width(brush: BrushSpec, rel_yaw) -> np.ndarray:
    """Extent across the path of the full-press contact patch at `rel_yaw` (rad)."""
    rel_yaw = np.asarray(rel_yaw, dtype=float)
    if brush.kind == "round":
        return np.full(rel_yaw.shape, brush.width)
    return brush.thickness + (brush.width - brush.thickness) * np.abs(np.cos(rel_yaw))


def mark_width(brush: BrushSpec, rel_yaw, press) -> np.ndarray:
    """Width (m) of the mark painted at relative yaw `rel_yaw` (rad) and depth `press` (m)."""
    return press_factor(brush, press) * contact_width(brush, rel_yaw)


def nominal_press(brush: BrushSpec) -> float:
    """The flat brush's painting press: the middle of the plateau press_full .. press_max."""
    return 0.5 * (brush.press_full + brush.press_max)


def max_width(brush: BrushSpec) -> float:
    """The widest mark the brush paints (face-on, fully pressed)."""
    return float(brush.width)


def min_width(brush: BrushSpec) -> float:
    """The narrowest mark `pose_for_width` plans (flat: edge-on; round: lightest press)."""
    if brush.kind == "round":
        return float(mark_width(brush, 0.0, MIN_PRESS_FRACTION * brush.press_full))
    return float(brush.thickness)


@dataclass(frozen=True)
class MarkPose:
    """How to hold the brush for requested widths: arrays of the widths' shape."""

    rel_yaw: np.ndarray  # rad in [0, pi/2], face normal from the path tangent (round: 0)
    press: np.ndarray  # m below the surface
    width: np.ndarray  # the mark actually painted (the request clamped to the range), m
    too_narrow: np.ndarray  # bool: request below min_width (painted at min_width)
    too_wide: np.ndarray  # bool: request above max_width (painted at max_width)


def pose_for_width(brush: BrushSpec, width) -> MarkPose:
    """The relative yaw and press that paint marks of `width` (m); see the module notes."""
    width = np.asarray(width, dtype=float)
    lo, hi = min_width(brush), max_width(brush)
    too_narrow = width < lo * (1 - _REL)
    too_wide = width > hi * (1 + _REL)
    painted = np.clip(width, lo, hi)
    if brush.kind == "round":
        fraction = (painted / brush.width - CONTACT_FRACTION) / (1.0 - CONTACT_FRACTION)
        rel_yaw = np.zeros_like(painted)
        press = brush.press_full * np.clip(fraction, 0.0, 1.0)
    else:
        span = brush.width - brush.thickness
        cos_yaw = (painted - brush.thickness) / span if span > 0 else np.ones_like(painted)
        rel_yaw = np.arccos(np.clip(cos_yaw, 0.0, 1.0))
        press = np.full(painted.shape, nominal_press(brush))
    return MarkPose(rel_yaw, press, painted, too_narrow, too_wide)
