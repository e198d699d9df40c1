"""A differentiable raster of the paper's stroke, so strokes can be fitted by gradient descent.

A stroke is a quadratic Bezier swept by a disc whose radius varies linearly in t from r0 to
r1, painted opaque in one grey over what is already there (painter's order). Coverage is a
sigmoid of the signed distance from a pixel centre to the swept disc, so that the stroke's
edge gives gradients; as `softness` (the sigmoid's scale, in pixels) tends to 0 it becomes
the hard footprint of `planner.strokes.raster` (pixel centres at distance <= radius), and
`softness=0` is that hard footprint exactly. Measured against `planner.strokes.raster` on 40
random strokes (tests/test_torch_raster.py): identical at softness 0; mean absolute
difference 0.007, 0.017 and 0.033 (greys 0..1) at softness 0.1, 0.25 and 0.5 px.

Geometry here is in pixel units of an image array: u = column, v = row, pixel (i, j) has
its centre at (u, v) = (j + 0.5, i + 0.5). `render_strokes` maps bristle strokes (canvas
metres) into that frame with the same convention as `planner.strokes.raster`.

A deliberate twin of `planner.strokes.raster`: that one is exact, numpy and fast for
previews and checks; this one is soft and differentiable for fitting, on torch. The test
above ties them pixel for pixel at softness 0.
"""

from __future__ import annotations

from typing import Sequence

import numpy as np
import torch

from planner.strokes.stroke import Stroke, canvas_to_image, image_to_canvas

#: Bezier subdivisions of the centreline. The swept disc of each chord is exact (a rounded
#: cone); 16 chords keep the centreline within |P0 - 2 P1 + P2| / 1024 of the true curve.
SEGMENTS = 16


def bezier_samples(ctrl: torch.Tensor, radii: torch.Tensor, segments: int = SEGMENTS
                   ) -> tuple[torch.Tensor, torch.Tensor]:
    """Centreline points (N, K+1, 2) and radii (N, K+1) at K+1 uniform Bezier parameters."""
    t = torch.linspace(0.0, 1.0, segments + 1, dtype=ctrl.dtype, device=ctrl.device)
    w = torch.stack([(1 - t) ** 2, 2 * (1 - t) * t, t ** 2], dim=-1)  # (K+1, 3)
    pts = torch.einsum("kc,ncd->nkd", w, ctrl)
    r = radii[:, :1] + (radii[:, 1:] - radii[:, :1]) * t
    return pts, r


def swept_disc_sdf(ctrl: torch.Tensor, radii: torch.Tensor, pts: torch.Tensor,
                   segments: int = SEGMENTS) -> torch.Tensor:
    """Signed distance (N, P) from points to each stroke's swept disc (< 0 inside).

    ctrl (N, 3, 2) control points, radii (N, 2), pts (P, 2) shared by all strokes or
    (N, P, 2) one set per stroke. Differentiable in ctrl and radii (not in pts).
    """
    if pts.dim() == 2:
        pts = pts.expand(ctrl.shape[0], -1, -1)
    return _SweptDiscSDF.apply(ctrl, radii, pts, segments)


class _SweptDiscSDF(torch.autograd.Function):
    """Per chord a -> b with radii ra -> rb, the distance to the union of its discs,
    g(s) = |q - s d| - (ra + s dr), is convex in s with a closed-form minimiser; the
    stroke's distance is the minimum over chords. By the envelope theorem the gradient
    needs only the nearest centreline point c, the unit vector n from c to the pixel and
    the Bezier parameter tau of c: d(sd)/dc = -n, d(sd)/dr0 = -(1 - tau), d(sd)/dr1 = -tau.
    Keeping those (N, P) and not the (N, K, P) intermediates makes fitting ~3x cheaper."""

    @staticmethod
    def forward(ctx, ctrl, radii, pts, segments):
        centres, r = bezier_samples(ctrl, radii, segments)
        a, ra = centres[:, :-1], r[:, :-1]
        d, dr = centres[:, 1:] - a, r[:, 1:] - ra
        length = torch.sqrt((d * d).sum(-1) + 1e-24)  # (N, K)
        slope = dr / length
        cone = slope.abs() < 1.0
        lean = slope / torch.sqrt(torch.clamp(1.0 - slope ** 2, min=1e-12))
        ux, uy = (d[..., 0] / length)[..., None], (d[..., 1] / length)[..., None]
        qx = pts[:, None, :, 0] - a[..., 0, None]  # (N, K, P)
        qy = pts[:, None, :, 1] - a[..., 1, None]
        q_par = qx * ux + qy * uy
        q_perp = torch.clamp_(qx * qx + qy * qy - q_par * q_par, min=0.0).sqrt_()
        s = torch.clamp_((q_par + lean[..., None] * q_perp) / length[..., None], 0.0, 1.0)
        # |slope| >= 1: the larger end disc contains the chord's whole swept disc.
        s = torch.where(cone[..., None], s, (dr > 0).to(s.dtype)[..., None])
        qx -= s * d[..., 0, None]
        qy -= s * d[..., 1, None]
        dist = torch.sqrt_(qx * qx + qy * qy)
        sd = dist - ra[..., None] - s * dr[..., None]
        sd_min, k = sd.min(dim=1)
        pick = lambda x: x.gather(1, k[:, None]).squeeze(1)  # noqa: E731
        s_k, dist_k = pick(s), pick(dist)
        safe = torch.clamp(dist_k, min=1e-12)
        normal = torch.stack([pick(qx) / safe, pick(qy) / safe], dim=-1)  # (N, P, 2)
        t0 = k.to(ctrl.dtype) / segments
        ctx.save_for_backward(normal, t0, s_k)
        ctx.segments = segments
        return sd_min

    @staticmethod
    def backward(ctx, grad):
        normal, t0, s = ctx.saved_tensors
        t1 = t0 + 1.0 / ctx.segments
        tau = t0 + s / ctx.segments
        bern = lambda t: torch.stack([(1 - t) ** 2, 2 * (1 - t) * t, t ** 2], -1)  # noqa: E731
        weights = (1 - s)[..., None] * bern(t0) + s[..., None] * bern(t1)  # (N, P, 3)
        g_c = -grad[..., None] * normal  # (N, P, 2)
        g_ctrl = torch.einsum("npj,npd->njd", weights, g_c)
        g_radii = torch.stack([-(grad * (1 - tau)).sum(1), -(grad * tau).sum(1)], dim=-1)
        return g_ctrl, g_radii, None, None


def coverage(sd: torch.Tensor, softness: float) -> torch.Tensor:
    """Opacity in [0, 1] from signed distance in pixels; softness 0 = the hard footprint."""
    if softness <= 0:
        return (sd <= 0).to(sd.dtype)
    return torch.sigmoid(-sd / softness)


def composite(alpha: torch.Tensor, greys: torch.Tensor, background: torch.Tensor | float
              ) -> torch.Tensor:
    """Paint N strokes in order over `background`: c <- c (1 - a_n) + a_n g_n for n = 0..N-1.

    alpha (N, P), greys (N,), background (P,) or a scalar -> canvas (P,). Closed form with
    the transmittance of everything painted later, so autograd sees one vectorised graph.
    """
    keep = 1.0 - alpha
    # later[n] = prod_{m > n} (1 - a_m): how much of stroke n survives the strokes above it.
    ones = torch.ones_like(keep[:1])
    later = torch.flip(torch.cumprod(torch.flip(torch.cat([keep[1:], ones]), [0]), 0), [0])
    paint = (alpha * greys[:, None] * later).sum(0)
    return background * keep[0] * later[0] + paint


def chord_counts(ctrl: np.ndarray, tolerance: float = 0.125) -> np.ndarray:
    """Chords per Bezier (N,) that keep the centreline within `tolerance` (px) of the curve:
    `Stroke.centreline`'s rule (chord error |P0 - 2 P1 + P2| h^2 / 4 for a step h), which
    `planner.strokes.raster` applies at 1/8 pixel; using it makes the two rasters identical."""
    ctrl = np.asarray(ctrl, dtype=float)
    bend = np.linalg.norm(ctrl[:, 0] - 2 * ctrl[:, 1] + ctrl[:, 2], axis=-1)
    return np.maximum(1, np.ceil(np.sqrt(bend / (4 * tolerance)))).astype(int)


def pixel_centres(shape: tuple[int, int], dtype=torch.float32, device=None) -> torch.Tensor:
    """(H * W, 2) pixel-centre coordinates (u, v) in row-major order."""
    rows, cols = shape
    v, u = torch.meshgrid(torch.arange(rows, dtype=dtype, device=device) + 0.5,
                          torch.arange(cols, dtype=dtype, device=device) + 0.5, indexing="ij")
    return torch.stack([u.reshape(-1), v.reshape(-1)], dim=-1)


def render(ctrl: torch.Tensor, radii: torch.Tensor, greys: torch.Tensor,
           shape: tuple[int, int], softness: float = 0.5,
           background: torch.Tensor | float = 1.0, segments: int | Sequence[int] = SEGMENTS,
           chunk: int = 32) -> torch.Tensor:
    """Canvas (H, W) with strokes (pixel units) painted in order; differentiable.

    `segments`: Bezier chords, one count for all strokes or one per stroke. Strokes are
    evaluated `chunk` at a time to bound memory (chunk x chords x H x W).
    """
    pix = pixel_centres(shape, ctrl.dtype, ctrl.device)
    if torch.is_tensor(background):
        canvas = background.reshape(-1).to(ctrl)
    else:
        canvas = torch.full((pix.shape[0],), float(background), dtype=ctrl.dtype,
                            device=ctrl.device)
    per_stroke = np.broadcast_to(np.asarray(segments, dtype=int), (ctrl.shape[0],))
    for lo in range(0, ctrl.shape[0], chunk):
        sl = slice(lo, lo + chunk)
        counts = per_stroke[sl]
        sd = torch.empty((len(counts), pix.shape[0]), dtype=ctrl.dtype, device=ctrl.device)
        for k in np.unique(counts):  # strokes with the same chord count together
            rows = torch.as_tensor(np.flatnonzero(counts == k) + lo, device=ctrl.device)
            sd = sd.index_copy(0, rows - lo, swept_disc_sdf(ctrl[rows], radii[rows], pix,
                                                            int(k)))
        canvas = composite(coverage(sd, softness), greys[sl], canvas)
    return canvas.reshape(shape)


def strokes_to_pixels(strokes: Sequence[Stroke], canvas_size: tuple[float, float],
                      shape: tuple[int, int]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Bezier strokes in canvas metres -> control points (N, 3, 2) as (column, row) pixels
    and radii (N, 2) in pixels, and greys (N,): the image mapping of
    `planner.strokes.stroke.canvas_to_image`, in pixels."""
    su, _ = _scales(canvas_size, shape)
    (width, height), (rows, cols) = canvas_size, shape
    ctrl = np.empty((len(strokes), 3, 2))
    radii = np.empty((len(strokes), 2))
    for n, s in enumerate(strokes):
        if s.kind != "bezier":
            raise ValueError(f"stroke {n}: the torch raster draws bezier strokes, got {s.kind!r}")
        row, col = canvas_to_image(s.points, width, height)
        ctrl[n, :, 0], ctrl[n, :, 1] = col * cols, row * rows
        radii[n] = s.radii * su
    return ctrl, radii, np.array([s.grey for s in strokes], dtype=float)


def _scales(canvas_size: tuple[float, float], shape: tuple[int, int]) -> tuple[float, float]:
    """Pixels per metre along x and y. Radii use x's: a grid whose pixels are more than 1%
    off square (a raster `planner.strokes.raster` would draw differently) is refused."""
    (width, height), (rows, cols) = canvas_size, shape
    su, sv = cols / width, rows / height
    if abs(su - sv) > 0.01 * max(su, sv):
        raise ValueError(f"a {rows} x {cols} px raster of a {width:g} x {height:g} m canvas "
                         f"does not have square pixels")
    return su, sv


def pixels_to_strokes(ctrl: np.ndarray, radii: np.ndarray, greys: np.ndarray,
                      canvas_size: tuple[float, float], shape: tuple[int, int],
                      source: str = "") -> list[Stroke]:
    """Inverse of `strokes_to_pixels`: pixel-unit strokes -> bristle strokes in metres."""
    su, _ = _scales(canvas_size, shape)
    (width, height), (rows, cols) = canvas_size, shape
    ctrl = np.asarray(ctrl, dtype=float)
    points = image_to_canvas(ctrl[..., 1] / rows, ctrl[..., 0] / cols, width, height)
    return [Stroke("bezier", points[n], np.asarray(radii[n], dtype=float) / su, float(greys[n]),
                   source=source, index=n) for n in range(len(points))]


def render_strokes(strokes: Sequence[Stroke], canvas_size: tuple[float, float],
                   shape: tuple[int, int], softness: float = 0.0, background: float = 1.0,
                   device: str | torch.device = "cpu") -> np.ndarray:
    """Raster (H, W) of bristle strokes, comparable pixel for pixel with
    `planner.strokes.raster.rasterize` (same chords, `chord_counts`): at softness 0 the two agree
    up to rounding."""
    ctrl, radii, greys = strokes_to_pixels(strokes, canvas_size, shape)
    as_t = lambda x: torch.as_tensor(x, dtype=torch.float64, device=device)  # noqa: E731
    with torch.no_grad():
        out = render(as_t(ctrl), as_t(radii), as_t(greys), shape, softness, background,
                     segments=chord_counts(ctrl))
    return out.cpu().numpy()
