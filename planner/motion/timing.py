"""Time-optimal timing of joint paths with TOPP-RA, and the trajectories that come out of it.

A timed path is a chain of pieces: each piece is one TCP motion (a vertical approach, a
painted stroke, a swirl in the water) sampled as joint configurations by `planner.motion.path_ik`,
with its own TCP speed limit, and the arm comes to rest where two pieces meet (the program's
fine points: touch-down, lift-off, the bottom of a dip). The whole chain is one TOPP-RA
problem, so a stroke's approach, painting and lift-off cost a single solve, and
`time_paths` solves many chains together (`planner.motion.reachability`: TOPP-RA's passes
in numpy over all of them at once; the 718 paths of portrait_250 in batches of 48 take
0.6-0.7 s, where toppra took about 3.5 s one path at a time).

The joint path is a natural cubic spline per piece (`planner.motion.joint_path`). Constraints, per
gridpoint:

* joint velocity: a bound on x = sdot^2 at each gridpoint;
* joint acceleration: TOPP-RA's interpolation scheme (the limit holds at both ends of every
  grid interval), written out here with one-sided path derivatives, because at a rest point
  between two pieces the interval before it belongs to the previous piece's spline;
* TCP speed: |dp/ds| sdot <= speed at several points of every grid interval (x = sdot^2
  is linear in s there, so each is a linear constraint on the stage's u and x), and
  sdot = 0 at the rests. The speed is the piece's constant, or a profile given at its
  samples (a replayed human motion's recorded speed) interpolated along the path;
* the ramps at the rests: near each rest, sdot at most that of a start whose joints' jerk
  is limited to a / JERK_TIME (`_RestRamps`). TOPP-RA itself knows no jerk, and without
  this a stop cost the controller's ramp time nowhere but in the program's cycle-time
  model, which read the same program 7 % slower (portrait_250).

Gridpoints: the spline knots, extra ones where the path bends sharply (`_bends`), steps
growing away from each rest and `_RAMP_POINTS` on each rest's jerk-limited ramp, at most
GRID_STEP apart. Limits are
applied with a small safety factor, because TOPP-RA enforces them at the gridpoints only;
the result is sampled inside every grid interval and intervals that break a joint limit
are split and solved again; `planner.motion.program_check` samples the whole program densely to
show the limits hold. Failures raise `TimingError` naming the constraint and the place,
never return None.
"""

from __future__ import annotations

from collections import defaultdict
from dataclasses import dataclass

import numpy as np

from cell.arm import JERK_TIME, ArmModel
from common.errors import UserError
from planner.motion import reachability
from planner.motion.joint_path import JointPath, tcp_rate

TIP_SAFETY = 0.99  # fraction of a TCP speed limit given to TOPP-RA
JOINT_SAFETY = 0.97  # fraction of the joint velocity and acceleration limits
GRID_STEP = 0.01  # m of s between gridpoints in the middle of a piece
_RAMP_START = 2.5e-4  # m: first gridpoint after a rest (about the distance to reach 50 mm/s)
_TIP_SAMPLES = 5  # points per grid interval (its far end included) where the TCP speed is bounded
_RAMP_GROWTH = 4.0  # the gridpoints' distances from a rest grow by this factor
_X_REST = 1e-10  # x allowed at the joins: exactly 0 made toppra's forward pass fail there
# (an equality in its stage LP); the result is set to 0 there (TimedPath), which changes
# the braking into a join by x_rest / (2 delta), far inside the safety margin
_X_CAP = 100.0  # (m/s)^2: the TCP bound where the TCP hardly moves (joint limits bind first)
_MIN_GRID = 1e-6  # m of s between gridpoints
_BEND_SHARE = 0.3  # share of a joint's acceleration a bend may take between gridpoints
_BEND_SPLITS = 8
_REFINE_ROUNDS = 4  # grid refinements where limits break between gridpoints
_CHECK_SAMPLES = 6  # samples inside each grid interval in that test
#: In that test an interval is split where a sample comes within this share of a joint
#: limit, not only above it: a peak can lie between the samples (a 0.16 s stroke of a
#: held-out 4,250-stroke set peaked at 1.0003 x joint 2's acceleration limit there, while
#: its samples stayed under it).
_CHECK_SHARE = 0.995
_RAMP_POINTS = 6  # gridpoints on each rest's jerk-limited ramp, equally spaced in time


class TimingError(UserError, RuntimeError):
    """TOPP-RA found no time parameterisation; the message says which constraint and where."""


@dataclass(frozen=True)
class Piece:
    """One TCP motion between two rests: joint samples (M >= 2, along the motion) and the
    TCP speed limit (m/s) on it, or at each sample (`profile`, (M,); `speed` is then its
    largest value)."""

    q: np.ndarray
    speed: float
    profile: np.ndarray | None = None


class _SpeedLimit:
    """The TCP speed limit along a path: each piece's constant, or its profile interpolated
    over the path parameter between its samples."""

    def __init__(self, path: JointPath, pieces: list[Piece]):
        self.speeds = np.array([p.speed for p in pieces], dtype=float)
        self.profiles = {k: (path.sample_s[k], np.asarray(p.profile, dtype=float))
                         for k, p in enumerate(pieces) if p.profile is not None}

    def at(self, s: np.ndarray, piece: np.ndarray) -> np.ndarray:
        v = self.speeds[piece]
        for k, (s_k, v_k) in self.profiles.items():
            here = piece == k
            v[here] = np.interp(s[here], s_k, v_k)
        return v


def _bends(path: JointPath, arm: ArmModel, X_FT: np.ndarray, limit: _SpeedLimit) -> np.ndarray:
    """Extra gridpoints inside the spline intervals where the path bends: an interval whose
    curvature term |q''| x could take more than `_BEND_SHARE` of a joint's acceleration at
    the fastest x the piece allows there (TCP speed and joint speeds, at the interval's
    start) is split in up to `_BEND_SPLITS` parts, so TOPP-RA sees the bend."""
    c = path.coeffs  # (intervals, 4, 6): q = a + b t + c t^2 + d t^3 in each interval
    h = np.diff(path.knots)
    piece = np.minimum(np.searchsorted(path.piece_bounds[:, 1], np.arange(len(c))),
                       len(limit.speeds) - 1)
    curv = np.maximum(np.abs(2 * c[:, 2]), np.abs(2 * c[:, 2] + 6 * c[:, 3] * h[:, None]))
    x = _x_cap(arm, X_FT, limit, path.knots[:len(c)], piece, c[:, 0], c[:, 1])
    share = np.max(curv * x[:, None] / arm.max_acceleration, axis=1)
    n = np.clip(np.ceil(share / _BEND_SHARE), 1, _BEND_SPLITS).astype(int)
    i = np.repeat(np.arange(len(n)), n - 1)
    k = np.arange(len(i)) - np.repeat(np.cumsum(n - 1) - (n - 1), n - 1) + 1
    return path.knots[i] + k / np.repeat(n, n - 1) * h[i]


def _x_cap(arm: ArmModel, X_FT: np.ndarray, limit: _SpeedLimit, s: np.ndarray,
           piece: np.ndarray, q: np.ndarray, dq: np.ndarray) -> np.ndarray:
    """The largest x = sdot^2 the joint speeds and the TCP speed allow at path points s (in
    their pieces), where the path is at q with dq/ds = dq."""
    x = np.min((arm.max_velocity / (np.abs(dq) + 1e-12)) ** 2, axis=1)
    tip = limit.at(s, piece) / np.maximum(tcp_rate(arm, X_FT, q, dq), 1e-9)
    return np.minimum(np.minimum(x, tip ** 2), _X_CAP)


def _ramp_distance(t: np.ndarray, a: np.ndarray, T: float) -> np.ndarray:
    """Path distance covered t s after a rest by the jerk-limited start: jerk a / T until the
    path acceleration is a (after T), then a."""
    late = np.maximum(t - T, 0.0)
    return np.where(t <= T, a * t ** 3 / (6 * T), a * T * T / 6 + 0.5 * a * T * late
                    + 0.5 * a * late ** 2)


def _ramp_speed(d: np.ndarray, a: np.ndarray, T: float) -> np.ndarray:
    """Path speed of that start at distance d from the rest (the inverse of _ramp_distance)."""
    d1 = a * T * T / 6  # where the acceleration reaches a
    early = a * np.cbrt(6 * np.minimum(d, d1) * T / a) ** 2 / (2 * T)
    late = np.sqrt((0.5 * a * T) ** 2 + 2 * a * np.maximum(d - d1, 0.0))
    return np.where(d <= d1, early, late)


class _RestRamps:
    """The controller's jerk at the rests, in TOPP-RA: near each rest the path speed stays
    under that of a start with the joints' jerk limited to a / JERK_TIME (the cell's
    assumption, which `postprocess.rapid.cycle_time` also makes), as an upper bound on x at
    the gridpoints. The path acceleration is the largest the joints allow along the path's
    tangent at the rest, so a stop costs the ramp time the program's cycle-time model gives
    it."""

    def __init__(self, arm: ArmModel, X_FT: np.ndarray, path: JointPath, limit: _SpeedLimit,
                 T: float = JERK_TIME):
        self.path, self.T = path, T
        j, k = path.joins, np.repeat(np.arange(len(path.joins) - 1), 2)
        self.ends = np.column_stack([j[:-1], j[1:]])  # (K, 2): each piece's start and end
        s = self.ends.ravel()
        q, dq = path.eval(s, 0, k), path.eval(s, 1, k)
        amax = arm.max_acceleration * JOINT_SAFETY
        self.a = np.min(amax / np.maximum(np.abs(dq), 1e-12), axis=1).reshape(-1, 2)
        #: (K, 2) the largest x at those ends (`_x_cap`): how fast each ramp can get
        self.x_cap = _x_cap(arm, X_FT, limit, s, k, q, dq).reshape(-1, 2)

    def x_bound(self, g: np.ndarray, piece: np.ndarray) -> np.ndarray:
        """x = sdot^2 allowed at the gridpoints g (in their pieces) by the nearer rest."""
        to_start, to_end = g - self.ends[piece, 0], self.ends[piece, 1] - g
        d = np.maximum(np.minimum(to_start, to_end), 0.0)
        a = np.where(to_start <= to_end, self.a[piece, 0], self.a[piece, 1])
        return _ramp_speed(d, a, self.T) ** 2

    def gridpoints(self) -> np.ndarray:
        """_RAMP_POINTS gridpoints on the ramp out of each piece's start and into its end,
        up to the path speed sqrt(x_cap) there."""
        v, a, T = np.sqrt(self.x_cap), self.a, self.T
        t = np.where(v <= 0.5 * a * T, np.sqrt(2 * v * T / a), T + (v - 0.5 * a * T) / a)
        f = np.arange(1, _RAMP_POINTS + 1) / _RAMP_POINTS
        d = _ramp_distance(t[..., None] * f, a[..., None], T)  # (K, 2, points)
        d = np.minimum(d, 0.5 * (self.ends[:, 1] - self.ends[:, 0])[:, None, None])
        return np.concatenate([(self.ends[:, 0, None] + d[:, 0]).ravel(),
                               (self.ends[:, 1, None] - d[:, 1]).ravel()])


def _distinct(g: np.ndarray, joins: np.ndarray) -> np.ndarray:
    """Sorted gridpoints, the joins among them, no two closer than _MIN_GRID (closer ones
    make the path acceleration u = dx / (2 delta) amplify rounding noise)."""
    g = np.unique(g[(g > joins[0]) & (g < joins[-1])])
    k = np.searchsorted(joins, g)
    near = np.minimum(g - joins[np.maximum(k - 1, 0)], joins[np.minimum(k, len(joins) - 1)] - g)
    g = g[near >= _MIN_GRID]
    g = g[np.concatenate([[True], np.diff(g) >= _MIN_GRID])] if len(g) else g
    return np.unique(np.concatenate([g, joins]))


def _gridpoints(path: JointPath, speeds: np.ndarray, step: float,
                extra: np.ndarray = np.zeros(0)) -> tuple[np.ndarray, np.ndarray]:
    """Gridpoints (the knots, each piece's middle, steps growing away from each rest, at
    most `step` apart, and `extra`) and the piece of the interval that starts at each."""
    grid = [extra]
    for k in range(len(path.piece_bounds)):
        a, b = path.joins[k], path.joins[k + 1]
        lo, hi = path.piece_bounds[k]
        ramp = _RAMP_START * _RAMP_GROWTH ** np.arange(
            0, np.ceil(np.log(step / _RAMP_START) / np.log(_RAMP_GROWTH)) + 1)
        ramp = ramp[ramp < 0.5 * (b - a)]
        inner = np.concatenate([path.knots[lo:hi + 1], a + ramp, b - ramp, [0.5 * (a + b)],
                                np.linspace(a, b, int(np.ceil((b - a) / step)) + 1)])
        grid.append(inner[(inner >= a) & (inner < b)])
    g = _distinct(np.concatenate(grid), path.joins)
    piece = np.clip(np.searchsorted(path.joins, g, side="right") - 1, 0, len(speeds) - 1)
    return g, piece


_LIMITS = ("joint velocity", "joint acceleration", "TCP speed")


def _problem(arm: ArmModel, X_FT: np.ndarray, path: JointPath, g: np.ndarray,
             piece: np.ndarray, limit: _SpeedLimit, ramps: _RestRamps,
             names: tuple[str, ...] = _LIMITS) -> reachability.Problem:
    """The TOPP-RA stages of one path on gridpoints g (in their pieces), with the limits
    named (all three, or one alone to say which fails): rows of `_acceleration_rows` and
    `_tip_speed_rows`, x bounded by the joint speeds and `_tip_speed_rows`' bound on x."""
    rows, x_hi = [], np.full(len(g), np.inf)
    if "joint velocity" in names:
        dq = np.abs(path.eval(g, 1, piece))
        with np.errstate(divide="ignore"):
            x_hi = np.min((arm.max_velocity * JOINT_SAFETY / dq) ** 2, axis=1)
    if "joint acceleration" in names:
        rows.append(_acceleration_rows(path, g, piece, arm.max_acceleration * JOINT_SAFETY))
    if "TCP speed" in names:
        a, bound, xmax = _tip_speed_rows(arm, X_FT, path, g, piece, limit, ramps)
        rows.append((a, np.ones_like(a), np.full_like(a, -np.inf), bound))
        x_hi = np.minimum(x_hi, xmax)
    a, b, lo, hi = (np.hstack([r[k] for r in rows]) if rows else np.zeros((len(g), 0))
                    for k in range(4))
    return reachability.Problem(g, a, b, lo, hi, np.zeros(len(g)), x_hi)


def _acceleration_rows(path: JointPath, g: np.ndarray, piece: np.ndarray, amax: np.ndarray):
    """TOPP-RA's interpolation scheme: |q'(s_i) u + q''(s_i) x| <= amax at the start of
    interval i and |q'(s_i+1) u + q''(s_i+1) (x + 2 delta u)| <= amax at its end, both in
    its piece: (a, b, lo, hi) of rows lo <= a u + b x <= hi."""
    far = np.append(g[1:], g[-1])  # the far end of each interval, in the interval's piece
    d1, d2 = path.eval(g, 1, piece), path.eval(g, 2, piece)
    e1, e2 = path.eval(far, 1, piece), path.eval(far, 2, piece)
    delta = (far - g)[:, None]
    hi = np.broadcast_to(np.tile(amax, 2), (len(g), 12))
    return np.hstack([d1, e1 + 2 * delta * e2]), np.hstack([d2, e2]), -hi, hi


def _tip_speed_rows(arm, X_FT, path: JointPath, g, piece, limit: _SpeedLimit,
                    ramps: _RestRamps):
    """TCP speed^2 = |dp/ds|^2 x <= speed^2 at `_TIP_SAMPLES` points sigma of each grid
    interval, where x = x_i + 2 u_i (sigma - s_i) exactly (constant acceleration between
    gridpoints): rows 2 (sigma - s_i) u + x <= (speed / |dp/ds|(sigma))^2, as (a, bound).
    The bound on x alone (xmax) is that at the gridpoint and the rests' ramps
    (`_RestRamps`), and (almost, see _X_REST) 0 at the joins and ends."""
    frac = np.linspace(0.0, 1.0, _TIP_SAMPLES + 1)  # index 0: the gridpoint itself
    delta = np.append(np.diff(g), 0.0)
    sigma = (g[:, None] + delta[:, None] * frac).ravel()
    pc = np.repeat(piece, len(frac))
    dpds = tcp_rate(arm, X_FT, path.eval(sigma, 0, pc), path.eval(sigma, 1, pc))
    dpds = dpds.reshape(len(g), len(frac))
    speed = (limit.at(sigma, pc) * TIP_SAFETY).reshape(len(g), len(frac))
    bound = np.minimum((speed / np.maximum(dpds, 1e-9)) ** 2, _X_CAP)
    xmax = np.maximum(np.minimum(bound[:, 0], ramps.x_bound(g, piece)), _X_REST)
    xmax[np.isin(g, path.joins)] = _X_REST
    bound = bound[:, 1:]
    bound[-1] = _X_CAP  # the last gridpoint starts no interval
    return 2 * delta[:, None] * frac[1:], bound, xmax


class TimedPath:
    """The TOPP-RA result: s(t) piecewise constant-acceleration between gridpoints."""

    def __init__(self, path: JointPath, g: np.ndarray, piece: np.ndarray, sd: np.ndarray):
        self.path, self.g, self.piece = path, g, piece[:-1]
        self.sd = np.maximum(sd, 0.0)
        self.sd[np.isin(g, path.joins)] = 0.0  # rests (see _X_REST)
        ds = np.diff(g)
        self.u = (self.sd[1:] ** 2 - self.sd[:-1] ** 2) / (2 * ds)
        self.t = np.concatenate([[0.0], np.cumsum(2 * ds / (self.sd[:-1] + self.sd[1:]))])
        self.join_times = self.t[np.searchsorted(g, path.joins)]

    @property
    def duration(self) -> float:
        return float(self.t[-1])

    def eval(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        t = np.clip(np.atleast_1d(np.asarray(t, dtype=float)), 0.0, self.t[-1])
        k = np.clip(np.searchsorted(self.t, t, side="right") - 1, 0, len(self.u) - 1)
        tau = t - self.t[k]
        sd = self.sd[k] + self.u[k] * tau
        s = np.minimum(self.g[k] + self.sd[k] * tau + 0.5 * self.u[k] * tau ** 2, self.g[k + 1])
        piece = self.piece[k]
        d1 = self.path.eval(s, 1, piece)
        return (self.path.eval(s, 0, piece), d1 * sd[:, None],
                self.path.eval(s, 2, piece) * sd[:, None] ** 2 + d1 * self.u[k][:, None])

    def window(self, k: int) -> "Window":
        """The trajectory of piece k alone (rest to rest)."""
        return Window(self, float(self.join_times[k]), float(self.join_times[k + 1]))


@dataclass(frozen=True)
class Window:
    """A time window [t_start, t_end] of a longer trajectory, as a JointTrajectory."""

    base: TimedPath
    t_start: float
    t_end: float

    @property
    def duration(self) -> float:
        return self.t_end - self.t_start

    def base_time(self, t) -> np.ndarray:
        """Local times (clamped to the window) as times of the base trajectory."""
        return np.clip(np.asarray(t, dtype=float), 0.0, self.duration) + self.t_start

    def eval(self, t):
        return self.base.eval(self.base_time(t))


def sample_trajectories(trajectories, times) -> list[tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """(q, qd, qdd) of each trajectory at its own times (local, s). The windows of one
    timed path (a stroke's approach, painting and lift-off) come from one evaluation of
    that path: a program's checks sample thousands of segments."""
    out: list = [None] * len(trajectories)
    windows = defaultdict(list)  # id(timed path) -> indices of the trajectories that window it
    for k, trajectory in enumerate(trajectories):
        if isinstance(trajectory, Window):
            windows[id(trajectory.base)].append(k)
        else:
            out[k] = tuple(np.asarray(x, dtype=float) for x in trajectory.eval(times[k]))
    for ks in windows.values():
        w = [trajectories[k] for k in ks]
        sampled = w[0].base.eval(np.concatenate([wk.base_time(times[k])
                                                 for k, wk in zip(ks, w)]))
        counts = [len(times[k]) for k in ks]
        for k, end, n in zip(ks, np.cumsum(counts), counts):
            out[k] = tuple(x[end - n:end] for x in sampled)
    return out


@dataclass(frozen=True)
class Hold:
    """Standing still at q for `hold` seconds (a dwell), as a JointTrajectory."""

    q: np.ndarray
    hold: float

    @property
    def duration(self) -> float:
        return self.hold

    def eval(self, t):
        n = len(np.atleast_1d(t))
        return np.tile(self.q, (n, 1)), np.zeros((n, 6)), np.zeros((n, 6))


class _PathTiming:
    """One chain of pieces to time: its joint path, limits and gridpoints (refined where
    a solve broke a limit between them)."""

    def __init__(self, arm: ArmModel, X_FT: np.ndarray, pieces: list[Piece], label: str,
                 step: float):
        speeds = np.array([p.speed for p in pieces], dtype=float)
        if not np.all(np.isfinite(speeds) & (speeds > 0)):
            k = int(np.argmin(np.isfinite(speeds) & (speeds > 0)))
            raise ValueError(f"{label or 'path'}: piece {k}: TCP speed must be positive, got "
                             f"{speeds[k]!r} m/s")
        for k, p in enumerate(pieces):
            if p.profile is not None and (np.shape(p.profile) != (len(p.q),) or not np.all(
                    np.isfinite(p.profile) & (np.asarray(p.profile) > 0))):
                raise ValueError(f"{label or 'path'}: piece {k}: a speed profile needs one "
                                 f"positive TCP speed per sample ({len(p.q)})")
        self.arm, self.X_FT, self.label = arm, X_FT, label
        self.path = JointPath(arm, X_FT, [p.q for p in pieces])
        self.limit = _SpeedLimit(self.path, pieces)
        self.ramps = _RestRamps(arm, X_FT, self.path, self.limit)
        extra = np.concatenate([_bends(self.path, arm, X_FT, self.limit),
                                self.ramps.gridpoints()])
        self.g, self.piece = _gridpoints(self.path, speeds, step, extra)

    def problem(self, names: tuple[str, ...] = _LIMITS) -> reachability.Problem:
        return _problem(self.arm, self.X_FT, self.path, self.g, self.piece, self.limit,
                        self.ramps, names)

    def refine(self, bad: np.ndarray) -> None:
        """Split the grid intervals `bad` in four."""
        g, joins = self.g, self.path.joins
        f = np.array([0.25, 0.5, 0.75])
        self.g = _distinct(np.concatenate([g, (g[bad, None] + np.diff(g)[bad, None] * f).ravel()]),
                           joins)
        self.piece = np.clip(np.searchsorted(joins, self.g, side="right") - 1, 0,
                             len(joins) - 2)

    def failure(self) -> str:
        """Which limit alone makes the problem infeasible, and where it first fails."""
        where = f"{self.label}: " if self.label else ""
        for name in _LIMITS:
            result = reachability.solve([self.problem((name,))])[0]
            if result.x is None:
                bad = np.flatnonzero(~np.all(np.isfinite(result.K), axis=1))
                i = int(bad[-1]) if len(bad) else 0
                return (f"{where}TOPP-RA: the {name} limit alone admits no motion at gridpoint "
                        f"{i} of {len(self.g)} (piece {int(self.piece[i])}, s = "
                        f"{self.g[i] * 1e3:.2f} mm)")
        return (f"{where}TOPP-RA failed with the joint velocity, joint acceleration and TCP "
                f"speed limits together ({len(self.g)} gridpoints, "
                f"{len(self.path.piece_bounds)} pieces), though each alone is feasible: a "
                "numerical failure; report it with the stroke file")


def time_pieces(arm: ArmModel, X_FT: np.ndarray, pieces: list[Piece], label: str = "",
                step: float = GRID_STEP) -> TimedPath:
    """Time-optimal rest-to-rest timing of a chain of pieces (rests at every join)."""
    return time_paths(arm, X_FT, [(pieces, label)], step)[0]


def time_paths(arm: ArmModel, X_FT: np.ndarray, paths: list[tuple[list[Piece], str]],
               step: float = GRID_STEP) -> list[TimedPath]:
    """`time_pieces` of many (pieces, label) chains, solved together
    (`planner.motion.reachability`); each result is the one it would have alone.

    TOPP-RA holds the limits at the gridpoints; where the path bends sharply (a brush that
    turns on the spot) they can be broken between them, so each result is sampled inside
    every grid interval and the intervals that break a joint limit are split and solved
    again (`_REFINE_ROUNDS` times at most). The first path that cannot be timed raises."""
    timings = [_PathTiming(arm, X_FT, pieces, label, step) for pieces, label in paths]
    out: list[TimedPath | None] = [None] * len(paths)
    errors: dict[int, str] = {}
    todo = list(range(len(paths)))
    for round_ in range(_REFINE_ROUNDS + 1):
        results = reachability.solve([timings[i].problem() for i in todo])
        again = []
        for i, result in zip(todo, results):
            if result.x is None:
                errors[i] = timings[i].failure()
                continue
            timed = TimedPath(timings[i].path, timings[i].g, timings[i].piece,
                              np.sqrt(np.maximum(result.x, 0.0)))
            bad = _broken_intervals(timed, arm)
            if not len(bad):
                out[i] = timed
            elif round_ < _REFINE_ROUNDS:
                timings[i].refine(bad)
                again.append(i)
            else:
                errors[i] = (f"{timings[i].label or 'path'}: the joint limits still break "
                             f"between TOPP-RA gridpoints after {_REFINE_ROUNDS} refinements "
                             f"({len(bad)} intervals, first at s = {timed.g[bad[0]] * 1e3:.2f} "
                             "mm): the joint path bends too sharply")
        todo = again
        if not todo:
            break
    if errors:
        raise TimingError(errors[min(errors)])
    return out


def _broken_intervals(timed: TimedPath, arm: ArmModel) -> np.ndarray:
    """Grid intervals where a joint velocity or acceleration limit is broken inside."""
    f = np.linspace(0.0, 1.0, _CHECK_SAMPLES + 2)[1:-1]
    t = (timed.t[:-1, None] + np.diff(timed.t)[:, None] * f).ravel()
    _, qd, qdd = timed.eval(t)
    over = (np.abs(qd) > _CHECK_SHARE * arm.max_velocity) | \
        (np.abs(qdd) > _CHECK_SHARE * arm.max_acceleration)
    return np.flatnonzero(over.any(axis=1).reshape(-1, len(f)).any(axis=1))
