"""Quantisation as the paper did it: k-means on (r0, r1, G) to the cell's greys and brush widths.

A robot cell has a handful of paint cups and a brush that paints a few widths reliably, so
each stroke's grey and radii are snapped to those levels:

- radii are first limited to `max_radius_fraction` (25%) of the canvas's smaller side, and
  the strokes that needed it are counted as clamped;
- greys: 1-D k-means with k = the number of cups; each cluster's centre is then snapped to
  a cup grey, nearest (`grey_mapping="nearest"`, the default) or by rank ("rank": darkest
  cluster -> darkest cup, which uses every cup when the picture's tones are narrower than
  the cups'). "stroke" skips the clustering and gives each stroke its nearest cup, the
  smallest grey error with fixed cups (the paper mixed its paints to the cluster centres);
- radii: 1-D k-means on the pooled start and end radii (each stroke weighs the same, however
  many polyline vertices it has) with k = `n_widths`, or snapped to given `width_levels`.

Greys and widths are clustered separately because the robot sets them separately (cup vs
brush rotation and press). k-means here is Lloyd's algorithm, the best of several starts
(the data's quantiles and k-means++ with a fixed seed), so results are reproducible.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Sequence

import numpy as np

from common.units import mm
from planner.strokes.stroke import Stroke

GREY_MAPPINGS = ("nearest", "rank", "stroke")


@dataclass(frozen=True)
class QuantiseSummary:
    """What quantisation changed. Radii and widths in metres; greys 0 = black .. 1 = white."""

    n_strokes: int
    max_radius: float  # the radius limit
    n_clamped: int  # strokes with a radius above the limit
    clamp_max: float  # the largest radius cut by the limit
    grey_error_mean: float  # |quantised - input grey| over strokes
    grey_error_max: float
    radius_error_mean: float  # |quantised - clamped radius| over all radii
    radius_error_max: float
    width_levels: tuple[float, ...]  # the brush widths used (2 x radius), ascending
    cup_greys: tuple[float, ...]
    strokes_per_grey: tuple[int, ...]  # per entry of cup_greys
    grey_mapping: str = "nearest"

    def __str__(self) -> str:
        per_grey = ", ".join(f"{g:g}: {n}" for g, n in zip(self.cup_greys, self.strokes_per_grey))
        return "\n".join([
            f"quantised {self.n_strokes} strokes to {len(self.cup_greys)} cup greys and "
            f"{len(self.width_levels)} brush widths",
            f"  radius limit {mm(self.max_radius, 2)} mm: {self.n_clamped} strokes clamped"
            + (f" (largest cut {mm(self.clamp_max, 2)} mm)" if self.n_clamped else ""),
            f"  grey error ({self.grey_mapping}): mean {self.grey_error_mean:.3f}, "
            f"max {self.grey_error_max:.3f}",
            f"  radius error: mean {mm(self.radius_error_mean, 2)} mm, "
            f"max {mm(self.radius_error_max, 2)} mm",
            f"  width levels: {', '.join(f'{mm(w, 2)} mm' for w in self.width_levels) or '-'}",
            f"  strokes per grey: {per_grey}",
        ])


def kmeans_1d(values: np.ndarray, k: int, weights: np.ndarray | None = None,
              restarts: int = 8, seed: int = 0, iterations: int = 100) -> np.ndarray:
    """Ascending cluster centres of 1-D data: weighted Lloyd's, the best of a start at the
    data's quantiles and `restarts` k-means++ starts drawn with a fixed seed."""
    values = np.asarray(values, dtype=float)
    w = np.ones_like(values) if weights is None else np.asarray(weights, dtype=float)
    distinct = np.unique(values)
    if len(distinct) <= k:
        return distinct
    rng = np.random.default_rng(seed)
    starts = [np.quantile(values, (np.arange(k) + 0.5) / k)]
    starts += [_kmeans_pp(values, w, k, rng) for _ in range(restarts)]
    best, best_cost = None, np.inf
    for centres in starts:
        centres = _lloyd(values, w, np.sort(centres), iterations)
        cost = float(np.sum(w * (values - centres[_nearest(values, centres)]) ** 2))
        if cost < best_cost:
            best, best_cost = centres, cost
    return np.unique(best)


def _kmeans_pp(values: np.ndarray, w: np.ndarray, k: int, rng) -> np.ndarray:
    centres = [values[rng.choice(len(values), p=w / w.sum())]]
    for _ in range(k - 1):
        d2 = w * np.min((values[:, None] - np.array(centres)[None, :]) ** 2, axis=1)
        centres.append(values[rng.choice(len(values), p=d2 / d2.sum())])
    return np.array(centres)


def _lloyd(values: np.ndarray, w: np.ndarray, centres: np.ndarray, iterations: int
           ) -> np.ndarray:
    k = len(centres)
    for _ in range(iterations):
        label = _nearest(values, centres)
        sums = np.bincount(label, weights=w * values, minlength=k)
        mass = np.bincount(label, weights=w, minlength=k)
        new = np.where(mass > 0, sums / np.where(mass > 0, mass, 1.0), centres)
        if np.array_equal(new, centres):
            break
        centres = new
    return centres


def _nearest(values: np.ndarray, levels: np.ndarray) -> np.ndarray:
    return np.argmin(np.abs(np.asarray(values)[:, None] - np.asarray(levels)[None, :]), axis=1)


def _assign_cups(grey: np.ndarray, cups: np.ndarray, mapping: str) -> np.ndarray:
    """The cup index for each grey (see the module docstring for the mappings)."""
    if mapping == "stroke":
        return _nearest(grey, cups)
    centres = kmeans_1d(grey, len(cups))
    if mapping == "nearest":
        centre_cup = _nearest(centres, cups)
    else:  # rank: spread the clusters over the sorted cups, darkest to darkest
        slots = np.round(np.linspace(0, len(cups) - 1, len(centres))).astype(int)
        centre_cup = np.argsort(cups)[slots]
    return centre_cup[_nearest(grey, centres)]


def quantise(strokes: Sequence[Stroke], canvas_size: tuple[float, float],
             cup_greys: Sequence[float], n_widths: int = 4,
             width_levels: Sequence[float] | None = None, max_radius_fraction: float = 0.25,
             grey_mapping: str = "nearest") -> tuple[list[Stroke], QuantiseSummary]:
    """Strokes with greys snapped to `cup_greys` and radii to brush width levels.

    `width_levels`: fixed brush widths (m) to snap to instead of choosing `n_widths` levels.
    """
    cups = np.asarray(cup_greys, dtype=float)
    if cups.ndim != 1 or len(cups) == 0 or np.any((cups < 0) | (cups > 1)):
        raise ValueError(f"cup greys must be one or more values in [0, 1], got {cup_greys!r}")
    if grey_mapping not in GREY_MAPPINGS:
        raise ValueError(f"grey_mapping {grey_mapping!r}: expected one of {GREY_MAPPINGS}")
    if width_levels is None and n_widths < 1:
        raise ValueError(f"n_widths must be >= 1, got {n_widths}")
    max_radius = max_radius_fraction * min(canvas_size)
    if not max_radius > 0:
        raise ValueError(f"max_radius_fraction must be > 0, got {max_radius_fraction}")

    if not strokes:
        return [], QuantiseSummary(0, max_radius, 0, 0.0, 0.0, 0.0, 0.0, 0.0, (),
                                   tuple(map(float, cups)), (0,) * len(cups), grey_mapping)

    grey = np.array([s.grey for s in strokes], dtype=float)
    radii = [np.asarray(s.radii) for s in strokes]
    clamped = [np.minimum(r, max_radius) for r in radii]
    cut = np.array([float(np.max(r - c)) for r, c in zip(radii, clamped)])
    if width_levels is not None:
        levels = np.unique(np.minimum(np.asarray(width_levels, dtype=float) / 2, max_radius))
        if len(levels) == 0 or np.any(levels <= 0):
            raise ValueError(f"width levels must be positive widths (m), got {width_levels!r}")
    else:
        weight = np.concatenate([np.full(len(r), 2.0 / len(r)) for r in radii])
        levels = kmeans_1d(np.concatenate(clamped), n_widths, weight)

    cup_of = _assign_cups(grey, cups, grey_mapping)
    out, radius_err = [], []
    for s, c, cup in zip(strokes, clamped, cup_of):
        q = levels[_nearest(c, levels)]
        radius_err.append(np.abs(q - c))
        out.append(replace(s, radii=q, grey=float(cups[cup])))
    radius_err = np.concatenate(radius_err)
    grey_err = np.abs(cups[cup_of] - grey)
    summary = QuantiseSummary(
        n_strokes=len(out), max_radius=max_radius, n_clamped=int(np.sum(cut > 0)),
        clamp_max=float(cut.max()), grey_error_mean=float(grey_err.mean()),
        grey_error_max=float(grey_err.max()), radius_error_mean=float(radius_err.mean()),
        radius_error_max=float(radius_err.max()),
        width_levels=tuple(float(2 * r) for r in levels), cup_greys=tuple(map(float, cups)),
        strokes_per_grey=tuple(int(n) for n in np.bincount(cup_of, minlength=len(cups))),
        grey_mapping=grey_mapping)
    return out, summary
