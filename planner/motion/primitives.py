"""Dip, wipe, wash and dry as tool motions (`planner.motion.tool_motion`) built from the
cell layout.

Geometry, from `CupSpec` (cup frame O = outside bottom centre, z up) and `SpongeSpec`:

* every primitive starts and ends *above* its object: the TCP on the object's axis,
  `cup_clearance` above the rim (the sponge's top);
* dip: straight down until the bristle tip is `dip_depth` into the paint (never closer
  than `bottom_gap` to the inside bottom), dwell, straight up;
* wipe: over the rim on the side facing the canvas, down until the tip is `wipe_depth`
  below the rim top, drawn `wipe_inward` past the inner edge toward the centre (the bristles
  scrape over the edge and the paint runs back into the cup), up;
* wash: down to `swirl_depth` below the water surface, `swirl_turns` circles of radius
  `swirl_radius` (kept inside the cup with the brush's half width to spare), up;
* dry: `dab_count` dabs `dab_depth` into the sponge, on spots `dab_spacing` apart, up.

The arm rests where a motion reverses or dwells (a dip's bottom, a dab's press) and flies
through its other corners on a parabola a few mm long (`_rounded`): the wipe, the wash and
the moves between dabs do not stop. Its poses are moves like any other (collision-checked
with the operation's contact, written with zones of under 1 mm between them), each written
at the speed its timing turns the corner at (`ToolMotion.flown`).

The brush's flat face is across the wipe (tool y along the drag); the other primitives keep
that yaw so joint 6 does not turn in between. Each motion allows its operation's contact
(`cell.contact`): the cup's paint for dip and wipe, the water, the sponge. Speeds as on the
canvas: approach speed within the cell's slow_height of the paint, the rim, the water or
the sponge and below, travel speed in the air above (the whole motion at approach speed
without a slow_height).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cell.contact import SPONGE, WATER, Contact, paint_cup
from cell.frames import tool_down
from cell.layout import Cell, CupSpec
from planner.motion.program import Phase
from planner.motion.tool_motion import ToolMotion, piece_speed, with_speed_steps
from planner.ordering.operations import SPONGE_STATION, Station, StationKind, cup_station


@dataclass(frozen=True)
class PrimitiveSpec:
    """Sizes and times of the primitives (m, s). Candidates for the cell file's [motion]."""

    dip_depth: float = 0.006
    bottom_gap: float = 0.004
    dwell: float = 0.3
    wipe_depth: float = 0.003
    wipe_inward: float = 0.012
    wipe_lead: float = 0.005  # height above the rim when moving over it
    swirl_depth: float = 0.008
    swirl_radius: float = 0.010
    swirl_turns: int = 2
    dab_count: int = 3
    dab_depth: float = 0.004
    dab_spacing: float = 0.012
    dab_lift: float = 0.008


DEFAULT_SPEC = PrimitiveSpec()
_SWIRL_POINTS = 24  # poses per swirl turn
_WALL_GAP = 0.005  # m between the swirling bristles and the cup wall
#: A corner without a dwell is flown through on a parabola (`_rounded`) where the path turns
#: by less than ROUND_TURN (a dab reverses: it stops), from ROUND_LENGTH (m) before it to as
#: far after it, at most ROUND_SHARE of either move, in ROUND_LEGS moves
ROUND_TURN, ROUND_LENGTH, ROUND_SHARE, ROUND_LEGS = np.radians(135.0), 0.002, 0.45, 4


def _chain(cell: Cell, points: list, stop_after: list[int], phase: Phase, surface: float,
           dwells, contact: Contact, yaw: float) -> ToolMotion:
    """A motion through `points`, resting at the first, the last and the listed ones
    (`dwells[k]` seconds at the k-th stop; a listed one without a dwell where the path
    turns less than ROUND_TURN is rounded instead, `_rounded`): at approach speed within
    the cell's slow_height of the `surface` (base z of the paint, the water, the rim wiped
    on, the sponge's top) and below, at travel speed above it, stepping without a stop
    where a move crosses it (`tool_motion.with_speed_steps`; all at approach speed without
    a slow_height)."""
    m = cell.motion
    stops = tuple(sorted({0, len(points) - 1, *stop_after}))
    points, stops, dwells, flown = _rounded(np.array(points, dtype=float), stops, tuple(dwells))
    X = tool_down(points, yaw)
    n = len(stops) - 1
    profiles = [None] * n
    if m.slow_height is not None:
        X, at, profiles = with_speed_steps(X, stops, surface + m.slow_height, range(n),
                                           m.travel_speed, m.approach_speed)
        stops, flown = (tuple(int(at[k]) for k in ks) for ks in (stops, flown))
    speeds = tuple(piece_speed(v, m.approach_speed) for v in profiles)
    return ToolMotion(X, stops, (phase,) * n, speeds, tuple(dwells), contact, tuple(profiles),
                      flown)


def _rounded(points: np.ndarray, stops: tuple[int, ...], dwells: tuple[float, ...]):
    """The points with every corner the arm need not stop at (a stop without a dwell where
    the path turns by less than ROUND_TURN: not a dab's or a dip's way back up) replaced by
    a parabola tangent to both moves, ROUND_LEGS moves from ROUND_LENGTH before the corner
    to as far after it (at most ROUND_SHARE of either move, so two corners never overlap):
    the arm flies through it instead of stopping. On each side, poses at 2 and 4 times that
    length (within ROUND_SHARE of the move) keep the joint spline through the samples from
    bowing off the straight moves next to the dense parabola (without them the timed wipe
    sagged 0.14 mm below its depth). The stops and dwells left, re-indexed, and the
    parabolas' poses (`ToolMotion.flown`)."""
    at_stop = dict(zip(stops, dwells, strict=True))
    out, kept, kept_dwells, flown = [], [], [], []
    for k, p in enumerate(points):
        if 0 < k < len(points) - 1 and at_stop.get(k) == 0.0:
            a, b = points[k - 1] - p, points[k + 1] - p
            la, lb = np.linalg.norm(a), np.linalg.norm(b)
            if la > 0.0 and lb > 0.0 and np.arccos(np.clip(-a @ b / (la * lb), -1.0, 1.0)) \
                    < ROUND_TURN:
                d = min(ROUND_LENGTH, ROUND_SHARE * la, ROUND_SHARE * lb)
                A, B = p + d * a / la, p + d * b / lb
                t = np.linspace(0.0, 1.0, ROUND_LEGS + 1)[:, None]
                out.extend(p + m * d * a / la for m in (4, 2) if m * d <= ROUND_SHARE * la)
                flown.extend(range(len(out), len(out) + len(t)))
                out.extend((1 - t) ** 2 * A + 2 * t * (1 - t) * p + t ** 2 * B)
                out.extend(p + m * d * b / lb for m in (2, 4) if m * d <= ROUND_SHARE * lb)
                continue
        if k in at_stop:
            kept.append(len(out))
            kept_dwells.append(at_stop[k])
        out.append(p)
    return np.array(out), tuple(kept), tuple(kept_dwells), tuple(flown)


def _cup_levels(cup: CupSpec, cell: Cell):
    bottom = cup.p_BO[2] + cup.wall
    rim = bottom + cup.depth
    return bottom, rim, rim + cell.motion.cup_clearance


def _toward_canvas(cell: Cell, p_B: np.ndarray) -> float:
    """Direction (rad about base z) from p_B to the canvas centre."""
    c = cell.canvas
    centre = c.X_BC[:3, :3] @ [c.width / 2, c.height / 2, 0.0] + c.X_BC[:3, 3]
    d = centre[:2] - p_B[:2]
    return float(np.arctan2(d[1], d[0]))


def above(cell: Cell, station: Station) -> np.ndarray:
    """The TCP position every primitive at a cup or the sponge starts and ends at."""
    if station.kind is StationKind.SPONGE:
        s = cell.sponge
        return s.p_BO + [0.0, 0.0, s.size[2] + cell.motion.cup_clearance]
    cup = cell.cup(station.cup)
    return np.array([cup.p_BO[0], cup.p_BO[1], _cup_levels(cup, cell)[2]])


def primitive_yaw(cell: Cell, station: Station) -> float:
    """The brush yaw of the primitives at a cup or the sponge: face normal toward the canvas."""
    return _toward_canvas(cell, above(cell, station)) + np.pi / 2


def dip(cell: Cell, cup: CupSpec, spec: PrimitiveSpec = DEFAULT_SPEC) -> ToolMotion:
    bottom, _, top = _cup_levels(cup, cell)
    z = max(bottom + cup.level - spec.dip_depth, bottom + spec.bottom_gap)
    c = cup.p_BO[:2]
    return _chain(cell, [[*c, top], [*c, z], [*c, top]], [1], Phase.DIP, bottom + cup.level,
                  [0.0, spec.dwell, 0.0], paint_cup(cup.name),
                  primitive_yaw(cell, cup_station(cup.name)))


def wipe(cell: Cell, cup: CupSpec, spec: PrimitiveSpec = DEFAULT_SPEC) -> ToolMotion:
    _, rim, top = _cup_levels(cup, cell)
    a = _toward_canvas(cell, cup.p_BO)
    u = np.array([np.cos(a), np.sin(a)])
    r_in = cup.diameter / 2
    c = cup.p_BO[:2]
    edge, inside = c + u * (r_in + cup.wall / 2), c + u * (r_in - spec.wipe_inward)
    z = rim - spec.wipe_depth
    pts = [[*c, top], [*edge, rim + spec.wipe_lead], [*edge, z], [*inside, z], [*c, top]]
    return _chain(cell, pts, [1, 2, 3], Phase.WIPE, rim, [0.0] * 5, paint_cup(cup.name),
                  primitive_yaw(cell, cup_station(cup.name)))


def wash(cell: Cell, spec: PrimitiveSpec = DEFAULT_SPEC) -> ToolMotion:
    cup = cell.water_cup
    bottom, _, top = _cup_levels(cup, cell)
    z = max(bottom + cup.level - spec.swirl_depth, bottom + spec.bottom_gap)
    room = cup.diameter / 2 - cell.tool.brush.width / 2 - _WALL_GAP
    r = min(spec.swirl_radius, max(room, 0.0))
    c = cup.p_BO[:2]
    phi = np.linspace(0.0, 2 * np.pi * spec.swirl_turns, _SWIRL_POINTS * spec.swirl_turns + 1)
    circle = [[*(c + r * np.array([np.cos(f), np.sin(f)])), z] for f in phi]
    pts = [[*c, top], [*c, z], *circle, [*c, z], [*c, top]]
    return _chain(cell, pts, [1, 2, len(pts) - 3, len(pts) - 2], Phase.WASH, bottom + cup.level,
                  [0.0] * 6, WATER, primitive_yaw(cell, cup_station(cup.name)))


def dry(cell: Cell, spec: PrimitiveSpec = DEFAULT_SPEC) -> ToolMotion:
    s = cell.sponge
    top_z = s.p_BO[2] + s.size[2]
    start = above(cell, SPONGE_STATION)
    offsets = (np.arange(spec.dab_count) - (spec.dab_count - 1) / 2) * spec.dab_spacing
    pts, stops = [start], []
    for dx in offsets:
        spot = s.p_BO[:2] + [dx, 0.0]
        pts += [[*spot, top_z + spec.dab_lift], [*spot, top_z - spec.dab_depth],
                [*spot, top_z + spec.dab_lift]]
        stops += [len(pts) - 3, len(pts) - 2, len(pts) - 1]
    pts.append(start)
    return _chain(cell, pts, stops, Phase.DRY, top_z, [0.0] * len(pts), SPONGE,
                  primitive_yaw(cell, SPONGE_STATION))
