"""SVG path data (the `d` attribute) -> subpaths of line, quadratic and cubic Bezier segments.

Commands M L H V Q T C S Z, absolute (upper case) and relative (lower case), with implicit
repetition and the implicit lineto after a moveto (SVG 1.1, section 8.3). Elliptical arcs
(A) are refused with a hint. A segment is an array of its control points: (2, 2) a line,
(3, 2) a quadratic, (4, 2) a cubic Bezier.
"""

from __future__ import annotations

import re

import numpy as np

_NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
_TOKEN = re.compile(rf"[\s,]*(?:([A-Za-z])|({_NUMBER}))")
_ARGS = {"M": 2, "L": 2, "H": 1, "V": 1, "Q": 4, "T": 2, "C": 6, "S": 4, "Z": 0}


class PathDataError(ValueError):
    """Path data that does not parse: the message says where (character offset)."""


def _tokens(d: str) -> list[tuple[int, str, float | None]]:
    out, pos = [], 0
    while True:
        m = _TOKEN.match(d, pos)
        if m is None:
            rest = d[pos:].lstrip(" \t\r\n,")
            if rest:
                at = len(d) - len(rest)
                raise PathDataError(f"character {at}: unexpected {rest[:10]!r}")
            return out
        letter, number = m.groups()
        out.append((m.start(1) if letter else m.start(2), letter, None if letter
                    else float(number)))
        pos = m.end()


def parse_path(d: str) -> list[list[np.ndarray]]:
    """Subpaths (lists of segments) of SVG path data, in user coordinates."""
    subpaths: list[list[np.ndarray]] = []
    current: list[np.ndarray] | None = None
    p = start = np.zeros(2)
    last_cmd, last_ctrl = "", None  # for S / T reflection
    tokens = _tokens(d)
    i = 0
    while i < len(tokens):
        pos, letter, _ = tokens[i]
        if letter is None:
            raise PathDataError(f"character {pos}: a number where a command letter was expected")
        cmd = letter.upper()
        if cmd == "A":
            raise PathDataError(f"character {pos}: arc commands (A) are not supported: convert "
                                f"arcs to Bezier curves (Inkscape: Path > Object to Path, then "
                                f"Extensions > Modify Path > Add Nodes)")
        if cmd not in _ARGS:
            raise PathDataError(f"character {pos}: unknown path command {letter!r}")
        if not subpaths and current is None and cmd != "M":
            raise PathDataError(f"character {pos}: path data must start with M or m")
        relative = letter.islower()
        i += 1
        first = True
        while True:
            n = _ARGS[cmd]
            args = [t[2] for t in tokens[i:i + n]]
            if n and (len(args) < n or any(a is None for a in args)):
                if not first and (i >= len(tokens) or tokens[i][1] is not None):
                    break  # the command's repetitions ended at the next command letter
                raise PathDataError(f"character {pos}: {letter!r} needs {n} numbers")
            i += n
            base = p if relative else np.zeros(2)
            if cmd == "Z":
                if current is not None and np.any(p != start):
                    current.append(np.array([p, start]))
                p, current = start, None
                last_cmd = "Z"
                break
            if cmd == "M":
                p = start = base + args[:2]
                current = []
                subpaths.append(current)
                cmd, last_cmd = "L", "M"  # further pairs are implicit linetos
                first = False
                continue
            if current is None:  # drawing after Z starts a new subpath at the start point
                current = []
                subpaths.append(current)
            if cmd in "LHV":
                q = p.copy() if cmd != "L" else base + args
                if cmd == "H":
                    q[0] = args[0] + (p[0] if relative else 0.0)
                elif cmd == "V":
                    q[1] = args[0] + (p[1] if relative else 0.0)
                seg = np.array([p, q])
            elif cmd in "QT":
                ctrl = (base + args[:2] if cmd == "Q" else
                        2 * p - last_ctrl if last_cmd in ("Q", "T") else p)
                seg = np.array([p, ctrl, base + args[-2:]])
                last_ctrl = ctrl
            else:  # C, S
                c1 = (base + args[:2] if cmd == "C" else
                      2 * p - last_ctrl if last_cmd in ("C", "S") else p)
                c2 = base + args[-4:-2]
                seg = np.array([p, c1, c2, base + args[-2:]])
                last_ctrl = c2
            current.append(seg)
            p = seg[-1]
            last_cmd, first = cmd, False
            if i >= len(tokens) or tokens[i][1] is not None:
                break
    return [s for s in subpaths if s]


def flatten(segments: list[np.ndarray], tolerance: float) -> np.ndarray:
    """Vertices (M, 2) of a polyline within `tolerance` of the segments (uniform subdivision
    per curve, with the count from the second-difference bound on its control points)."""
    out = [segments[0][0]]
    for seg in segments:
        if len(seg) == 2:
            out.append(seg[1])
            continue
        second = np.diff(seg, n=2, axis=0)  # P0 - 2 P1 + P2 (and P1 - 2 P2 + P3 for a cubic)
        bound = np.linalg.norm(second, axis=1).max() * (0.25 if len(seg) == 3 else 0.75)
        n = max(1, int(np.ceil(np.sqrt(bound / tolerance))))
        t = np.linspace(0.0, 1.0, n + 1)[1:, None]
        if len(seg) == 3:
            pts = (1 - t) ** 2 * seg[0] + 2 * (1 - t) * t * seg[1] + t ** 2 * seg[2]
        else:
            pts = ((1 - t) ** 3 * seg[0] + 3 * (1 - t) ** 2 * t * seg[1]
                   + 3 * (1 - t) * t ** 2 * seg[2] + t ** 3 * seg[3])
        out.extend(pts)
    return np.array(out)
