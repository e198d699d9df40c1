"""A self-contained HTML animation of the robot painting: a Drake Meshcat recording.

The cell's own diagram (`cell.scene.build_scene(cell, meshcat=...)`) drives a
MeshcatVisualizer; the program is sampled at `fps` frames per second of playback and each
frame published into the recording; every stroke's footprint is a ribbon mesh on the canvas
(its width and grey), cut into pieces that become visible as the brush passes them. Long
programs play as a time-lapse: the recording keeps at most `max_frames` frames, so a 4,000
stroke painting stays a file a browser opens. Meshcat serves on the loopback interface
only while recording; `StaticHtml()` then inlines everything into one file.
"""

from __future__ import annotations

import numpy as np

from cell.layout import Cell
from planner.motion.program import Phase, Program
from planner.ordering.operations import Paint
from planner.strokes.stroke import Stroke

CAMERA_OFFSET = np.array([0.55, -0.75, 0.65])  # m from the canvas centre, world frame
RIBBON_LIFT = 3e-4  # m above the canvas surface, so the paint is drawn over the board
_PIECE_LENGTH = 0.01  # m of stroke per piece that appears at once
_MAX_PIECES = 8


def positions_at(program: Program, t: np.ndarray) -> np.ndarray:
    """Joint positions (len(t), 6) of the program at program times t."""
    starts = np.array([s.t0 for s in program.segments])
    k = np.clip(np.searchsorted(starts, t, side="right") - 1, 0, len(starts) - 1)
    q = np.empty((len(t), 6))
    for i in np.unique(k):
        sel = k == i
        seg = program.segments[i]
        q[sel] = seg.trajectory.eval(t[sel] - seg.t0)[0]
    return q


def ribbon(stroke: Stroke) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Vertices (2N, 3) and triangles (2N - 2, 3) of a stroke's footprint in the canvas frame,
    and the arc length (N,) at each pair of vertices."""
    pts, radii = stroke.centreline(1e-4)
    if stroke.length < 1e-6:  # a dot: a square as wide as the brush mark
        pts = np.array([pts[0] - [radii[0], 0.0], pts[0] + [radii[0], 0.0]])
        radii = np.full(2, radii[0])
    d = np.gradient(pts, axis=0)
    n = np.column_stack([-d[:, 1], d[:, 0]]) / np.maximum(np.linalg.norm(d, axis=1), 1e-12)[:, None]
    left, right = pts + radii[:, None] * n, pts - radii[:, None] * n
    V = np.zeros((2 * len(pts), 3))
    V[0::2, :2], V[1::2, :2] = left, right
    V[:, 2] = RIBBON_LIFT
    i = np.arange(len(pts) - 1)
    F = np.concatenate([np.column_stack([2 * i, 2 * i + 1, 2 * i + 2]),
                        np.column_stack([2 * i + 1, 2 * i + 3, 2 * i + 2])])
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(pts, axis=0), axis=1))])
    return V, F, s


def record_html(program: Program, cell: Cell, fps: float = 15.0, max_frames: int = 3000,
                progress: bool = False) -> str:
    """The animation as one HTML document (see the module notes)."""
    from pydrake.geometry import Meshcat, MeshcatParams, Rgba
    from tqdm import tqdm

    from cell.scene import build_scene

    meshcat = Meshcat(MeshcatParams(host="localhost"))
    scene = build_scene(cell, meshcat=meshcat)
    context = scene.diagram.CreateDefaultContext()
    T = program.cycle_time
    speedup = max(1.0, T * fps / max_frames)
    times = np.append(np.arange(0.0, T, speedup / fps), T)
    meshcat.StartRecording(frames_per_second=fps, set_visualizations_while_recording=False)
    q = positions_at(program, times)
    for t, qk in tqdm(zip(times, q), total=len(times), desc="animation", unit="frame",
                      disable=not progress):
        context.SetTime(t / speedup)
        scene.set_positions(context, qk)
        scene.diagram.ForcedPublish(context)
    animation = meshcat.get_mutable_recording()
    X_WC = np.asarray(cell.X_WB) @ np.asarray(cell.canvas.X_BC)
    painted = [(timed.op.stroke, seg) for timed in program.ops if isinstance(timed.op, Paint)
               for seg in timed.segments if seg.phase is Phase.PAINT]
    for n, (stroke, seg) in enumerate(painted):
        V, F, s = ribbon(stroke)
        V_W = (X_WC[:3, :3] @ V.T).T + X_WC[:3, 3]
        pieces = int(min(_MAX_PIECES, max(1, np.ceil(s[-1] / _PIECE_LENGTH))))
        edges = np.linspace(0.0, s[-1], pieces + 1)
        grey = float(stroke.grey)
        for j in range(pieces):
            lo = int(np.searchsorted(s, edges[j], side="right")) - 1
            hi = max(int(np.searchsorted(s, edges[j + 1], side="left")), lo + 1)
            a, b = 2 * lo, 2 * min(hi, len(s) - 1) + 1  # vertex rows of this piece
            faces = F[((F >= a) & (F <= b)).all(axis=1)] - a
            path = f"/strokes/{n}/{j}"
            meshcat.SetTriangleMesh(path, V_W[a:b + 1].T.copy(),
                                    faces.T.astype(np.int32).copy(), Rgba(grey, grey, grey, 1.0))
            shown = (seg.t0 + seg.duration * (j + 1) / pieces) / speedup
            animation.SetProperty(0, path, "visible", False)
            animation.SetProperty(int(round(shown * fps)), path, "visible", True)
    meshcat.StopRecording()
    meshcat.PublishRecording()
    meshcat.SetProperty("/Grid", "visible", False)
    c = cell.canvas
    centre = X_WC @ [c.width / 2, c.height / 2, 0.0, 1.0]
    meshcat.SetCameraPose(centre[:3] + CAMERA_OFFSET, centre[:3])
    return meshcat.StaticHtml()
