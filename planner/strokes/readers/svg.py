"""SVG drawings -> strokes: every stroked shape is painted along its outline.

What is read:
- shapes: `path` (M L H V Q T C S Z, see `svg_path`), `line`, `polyline`, `polygon`
  (closed back to its first point), `rect` (sharp corners; rx/ry ignored), `circle`,
  `ellipse`; containers `g` and `a`; `transform` on any element (matrix, translate, scale,
  rotate, skewX, skewY). Non-SVG elements (Inkscape, Sodipodi) and defs, title, desc,
  metadata, style, symbol, clipPath, mask, marker, pattern, gradients and filters are
  skipped; any other SVG element (text, image, use, ...) is an error.
- paint: `stroke` and `stroke-width` as attributes or in `style`, inherited from groups.
  Shapes without a stroke (the SVG default) are fills and are skipped, and so are zero
  stroke-widths and zero-length subpaths (SVG paints neither). Stroke colour
  (#rgb, #rrggbb, rgb(), basic names) -> grey by Rec. 601 luma; opacity is ignored.
  stroke-width (user units, times the transform's mean scale) = 2 x radius.
- one stroke per subpath, in document order: a subpath that is a single quadratic Bezier
  stays a Bezier stroke, anything else becomes a polyline (curves flattened to 0.1 mm).

Placement: the document's viewBox (or 0 0 width height) is, by default, scaled uniformly
to fit the canvas and centred (SVG's xMidYMid meet); the document's y axis points down, so
its top edge lies at the canvas's top (y = height). With `fit=False` the document keeps its
physical size (width/height in mm, cm, in, pt, pc or px = 1/96 in) with its top-left corner
at the canvas's top-left corner, and strokes off the canvas are an error.

The file is parsed with the standard library's expat, refusing DTD entity declarations
(no entity expansion tricks) and files over the stroke-file size limit.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from xml.parsers import expat

import numpy as np

from planner.strokes.readers.svg_path import flatten, parse_path
from planner.strokes.readers.svg_style import (UNIT_M, colour_to_grey, parse_length, parse_numbers,
                                       parse_style, parse_transform)
from planner.strokes.stroke_file import (StrokeFileError, check_file_size, check_on_canvas,
                                 check_stroke_count)
from planner.strokes.stroke import BEZIER, POLYLINE, Stroke

SVG_NS = "http://www.w3.org/2000/svg"
SHAPES = {"path", "line", "polyline", "polygon", "rect", "circle", "ellipse"}
CONTAINERS = {"g", "a"}
SKIPPED = {"defs", "title", "desc", "metadata", "style", "symbol", "clipPath", "mask",
           "marker", "pattern", "linearGradient", "radialGradient", "filter", "script"}
FLATTEN_TOLERANCE = 1e-4  # m on the canvas
MAX_DEPTH = 200  # element nesting: deeper is no drawing, and would exhaust the recursion
_KAPPA = 4 * (math.sqrt(2) - 1) / 3  # cubic Bezier control distance for a quarter circle


@dataclass
class _Node:
    tag: str  # local name; "" for elements outside the SVG namespace
    attrs: dict[str, str]
    line: int
    children: list["_Node"] = field(default_factory=list)

    def label(self) -> str:
        ident = self.attrs.get("id")
        return f"<{self.tag}{f' id={ident!r}' if ident else ''}> on line {self.line}"


def read_svg(path, canvas_size: tuple[float, float], fit: bool = True) -> list[Stroke]:
    """Strokes (canvas metres, document order) of the stroked shapes of an SVG file."""
    path = check_file_size(path)
    root = _parse_xml(path)
    if root.tag != "svg":
        raise StrokeFileError(f"{path}: the root element is <{root.tag or '?'}>, not <svg>")
    try:
        X_canvas_doc = _document_to_canvas(root, canvas_size, fit)
    except ValueError as exc:
        raise StrokeFileError(f"{path}: {root.label()}: {exc}") from None
    found: list[tuple[Stroke, str]] = []  # each stroke and the element it came from
    unstroked = _walk(path, root, X_canvas_doc, {"stroke": "none", "stroke-width": "1"},
                      found, top=True)
    if not found:
        raise StrokeFileError(f"{path}: no stroked shapes ({unstroked} shapes have no stroke "
                              f"colour or a zero stroke-width); strokes are read from stroke "
                              f"and stroke-width")
    check_stroke_count(path, len(found))
    strokes = [s for s, _ in found]
    check_on_canvas(path, strokes, canvas_size, where=lambda i: f"{found[i][1]} (stroke {i})")
    return strokes


def _parse_xml(path: Path) -> _Node:
    parser = expat.ParserCreate(namespace_separator="}")
    parser.SetParamEntityParsing(expat.XML_PARAM_ENTITY_PARSING_NEVER)
    stack: list[_Node] = []
    roots: list[_Node] = []

    def start(name, attrs):
        if len(stack) >= MAX_DEPTH:
            raise StrokeFileError(f"{path}: line {parser.CurrentLineNumber}: elements nested "
                                  f"deeper than {MAX_DEPTH}")
        uri, _, local = name.rpartition("}")
        tag = local if uri in ("", SVG_NS) else ""
        node = _Node(tag, {k: v for k, v in attrs.items() if "}" not in k},
                     parser.CurrentLineNumber)
        (stack[-1].children if stack else roots).append(node)
        stack.append(node)

    def refuse_entity(name, *_):
        raise StrokeFileError(f"{path}: line {parser.CurrentLineNumber}: entity declaration "
                              f"{name!r} refused (SVG stroke files need none)")

    parser.StartElementHandler = start
    parser.EndElementHandler = lambda name: stack.pop()
    parser.EntityDeclHandler = refuse_entity
    try:
        parser.Parse(path.read_bytes(), True)
    except expat.ExpatError as exc:
        raise StrokeFileError(f"{path}: line {exc.lineno}, column {exc.offset + 1}: malformed "
                              f"XML: {expat.ErrorString(exc.code)}") from None
    return roots[0]


def _document_to_canvas(root: _Node, canvas_size, fit: bool) -> np.ndarray:
    """3x3 map from the document's user units (y down) to canvas metres (y up)."""
    W, H = canvas_size
    lengths = {k: parse_length(root.attrs[k]) for k in ("width", "height")
               if k in root.attrs and not root.attrs[k].strip().endswith("%")}
    if "viewBox" in root.attrs:
        vb = parse_numbers(root.attrs["viewBox"])
        if len(vb) != 4:
            raise ValueError(f"viewBox {root.attrs['viewBox']!r}: expected 4 numbers")
    elif len(lengths) == 2:
        vb = [0.0, 0.0] + [lengths[k][0] * UNIT_M[lengths[k][1]] / UNIT_M["px"]
                           for k in ("width", "height")]
    else:
        raise ValueError("the document needs a viewBox, or a width and a height")
    x0, y0, vw, vh = vb
    if not (vw > 0 and vh > 0):
        raise ValueError(f"the document's size {vw:g} x {vh:g} must be positive")
    if fit:
        s = min(W / vw, H / vh)
        ox, oy = (W - s * vw) / 2, (H - s * vh) / 2
    else:
        size = [lengths[k][0] * UNIT_M[lengths[k][1]] if k in lengths else
                (vw, vh)[i] * UNIT_M["px"] for i, k in enumerate(("width", "height"))]
        s, ox, oy = min(size[0] / vw, size[1] / vh), 0.0, 0.0
    return np.array([[s, 0.0, ox - s * x0], [0.0, -s, H - oy + s * y0], [0.0, 0.0, 1.0]])


def _walk(path, node: _Node, X_canvas_user: np.ndarray, inherited: dict, out: list,
          top=False) -> int:
    """Append the strokes of `node` and its children; return how many shapes had no stroke."""
    if not node.tag or node.tag in SKIPPED:
        return 0
    if node.tag not in SHAPES and node.tag not in CONTAINERS and not (top and node.tag == "svg"):
        raise StrokeFileError(f"{path}: {node.label()}: unsupported SVG element "
                              f"<{node.tag}> (convert it to a path)")
    style = {**inherited, **parse_style(node.attrs)}
    if style.get("display", "").strip() == "none":
        return 0
    try:
        X = X_canvas_user @ parse_transform(node.attrs.get("transform", ""))
        if node.tag in SHAPES:
            return _shape(path, node, X, style, out)
    except StrokeFileError:
        raise
    except ValueError as exc:  # includes PathDataError
        raise StrokeFileError(f"{path}: {node.label()}: {exc}") from None
    return sum(_walk(path, child, X, style, out) for child in node.children)


def _shape(path, node: _Node, X: np.ndarray, style: dict, out: list) -> int:
    grey = colour_to_grey(style.get("stroke", "none"))
    if grey is None or style.get("visibility", "").strip() in ("hidden", "collapse"):
        return 1
    value, unit = parse_length(style.get("stroke-width", "1"))
    if unit == "%" or value < 0:
        raise ValueError(f"stroke-width {style['stroke-width']!r}: expected a length >= 0")
    if value == 0:
        return 1  # SVG paints no stroke of zero width
    width_user = value * UNIT_M[unit] / UNIT_M["px"]
    radius = 0.5 * width_user * math.sqrt(abs(np.linalg.det(X[:2, :2])))
    for segments in _subpaths(node):
        ctrl = [seg @ X[:2, :2].T + X[:2, 2] for seg in segments]
        pts = np.concatenate(ctrl)
        if np.all(np.abs(pts - pts[0]) <= 1e-12):
            continue  # a zero-length subpath paints nothing (SVG's default butt caps)
        if len(ctrl) == 1 and len(ctrl[0]) == 3:
            kind, pts = BEZIER, ctrl[0]
        else:
            kind, pts = POLYLINE, flatten(ctrl, FLATTEN_TOLERANCE)
            keep = np.r_[True, np.any(np.abs(np.diff(pts, axis=0)) > 1e-12, axis=1)]
            pts = pts[keep]
            if len(pts) < 2:
                continue
        out.append((Stroke(kind, pts, np.full(2 if kind == BEZIER else len(pts), radius), grey,
                           source=str(path), index=len(out)), node.label()))
    return 0


def _subpaths(node: _Node) -> list[list[np.ndarray]]:
    a, tag = node.attrs, node.tag

    def num(key: str, default: float | None = None) -> float:
        return _attr_number(a, key, default)

    if tag == "path":
        return parse_path(a.get("d", ""))
    if tag == "line":
        return [[np.array([[num("x1", 0), num("y1", 0)], [num("x2", 0), num("y2", 0)]])]]
    if tag in ("polyline", "polygon"):
        v = parse_numbers(a.get("points", ""))
        if len(v) < 4 or len(v) % 2:
            raise ValueError(f"points: expected an even count of at least 4 numbers, got {len(v)}")
        pts = np.array(v).reshape(-1, 2)
        if tag == "polygon":
            pts = np.vstack([pts, pts[:1]])
        return [[pts[i:i + 2] for i in range(len(pts) - 1)]]
    if tag == "rect":
        x, y, w, h = num("x", 0), num("y", 0), num("width"), num("height")
        c = np.array([[x, y], [x + w, y], [x + w, y + h], [x, y + h], [x, y]])
        return [[c[i:i + 2] for i in range(4)]]
    cx, cy = num("cx", 0), num("cy", 0)
    rx, ry = (num("r"), num("r")) if tag == "circle" else (num("rx"), num("ry"))
    quarter = []
    for k in range(4):  # four cubic quarter arcs, counter-clockwise in user space
        a0, a1 = k * math.pi / 2, (k + 1) * math.pi / 2
        p0, p1 = np.array([math.cos(a0), math.sin(a0)]), np.array([math.cos(a1), math.sin(a1)])
        t0, t1 = np.array([-p0[1], p0[0]]), np.array([-p1[1], p1[0]])
        quarter.append(np.array([p0, p0 + _KAPPA * t0, p1 - _KAPPA * t1, p1]) * [rx, ry]
                       + [cx, cy])
    return [quarter]


def _attr_number(attrs: dict, key: str, default: float | None = None) -> float:
    if key not in attrs:
        if default is None:
            raise ValueError(f"attribute {key!r} is required")
        return default
    value, unit = parse_length(attrs[key])
    if unit == "%":
        raise ValueError(f"{key}={attrs[key]!r}: percentages are not supported")
    return value * UNIT_M[unit] / UNIT_M["px"]
