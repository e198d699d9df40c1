"""SVG attribute values: colours -> grey, lengths with units, transform lists -> 3x3 matrices.

Each parser raises ValueError with a short reason; the SVG reader adds file and element.
"""

from __future__ import annotations

import math
import re

import numpy as np

from planner.strokes.readers.arrays import LUMA_RGB

#: The CSS basic colour keywords, plus the grey shades drawing programs commonly write.
NAMED_COLOURS = {
    "black": (0, 0, 0), "silver": (192, 192, 192), "gray": (128, 128, 128),
    "white": (255, 255, 255), "maroon": (128, 0, 0), "red": (255, 0, 0),
    "purple": (128, 0, 128), "fuchsia": (255, 0, 255), "green": (0, 128, 0),
    "lime": (0, 255, 0), "olive": (128, 128, 0), "yellow": (255, 255, 0),
    "navy": (0, 0, 128), "blue": (0, 0, 255), "teal": (0, 128, 128), "aqua": (0, 255, 255),
    "orange": (255, 165, 0), "darkgray": (169, 169, 169), "lightgray": (211, 211, 211),
    "dimgray": (105, 105, 105), "gainsboro": (220, 220, 220), "whitesmoke": (245, 245, 245),
}
NAMED_COLOURS.update({k.replace("gray", "grey"): v for k, v in list(NAMED_COLOURS.items())
                      if "gray" in k})

#: Absolute length units in metres (CSS: 1 px = 1/96 in).
UNIT_M = {"px": 0.0254 / 96, "": 0.0254 / 96, "pt": 0.0254 / 72, "pc": 0.0254 / 6,
          "in": 0.0254, "cm": 0.01, "mm": 0.001, "q": 0.00025}

_NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
_LENGTH = re.compile(rf"\s*({_NUMBER})\s*([a-zA-Z%]*)\s*$")
_TRANSFORM = re.compile(r"\s*(matrix|translate|scale|rotate|skewX|skewY)\s*\(([^)]*)\)\s*,?")
_NUMBERS = re.compile(_NUMBER)


def colour_to_grey(value: str) -> float | None:
    """Grey 0..1 (Rec. 601 luma) of a CSS colour, or None for 'none'."""
    v = value.strip().lower()
    if v in ("none", "transparent"):
        return None
    if v in NAMED_COLOURS:
        rgb = np.array(NAMED_COLOURS[v], dtype=float) / 255
    elif re.fullmatch(r"#[0-9a-f]{3}", v):
        rgb = np.array([int(c * 2, 16) for c in v[1:]], dtype=float) / 255
    elif re.fullmatch(r"#[0-9a-f]{6}", v):
        rgb = np.array([int(v[k:k + 2], 16) for k in (1, 3, 5)], dtype=float) / 255
    elif m := re.fullmatch(r"rgba?\(([^)]*)\)", v):
        parts = [p.strip() for p in re.split(r"[,\s/]+", m.group(1).strip()) if p.strip()]
        if len(parts) not in (3, 4):
            raise ValueError(f"colour {value!r}: rgb() needs 3 components")
        try:
            rgb = np.array([float(p[:-1]) / 100 if p.endswith("%") else float(p) / 255
                            for p in parts[:3]])
        except ValueError:
            raise ValueError(f"colour {value!r}: rgb() components must be numbers") from None
    else:
        raise ValueError(f"colour {value!r} not understood (use #rgb, #rrggbb, rgb(r, g, b) "
                         f"or a basic colour name; gradients and currentColor are not "
                         f"supported)")
    return float(np.clip(np.clip(rgb, 0, 1) @ LUMA_RGB, 0.0, 1.0))


def parse_length(value: str) -> tuple[float, str]:
    """(number, unit) of a length such as '210mm', '3.5' or '50%'; unit lower case."""
    m = _LENGTH.match(value or "")
    if m is None:
        raise ValueError(f"length {value!r} not understood")
    unit = m.group(2).lower()
    if unit not in UNIT_M and unit != "%":
        raise ValueError(f"length {value!r}: unknown unit {unit!r}")
    return float(m.group(1)), unit


def parse_numbers(value: str) -> list[float]:
    """The numbers of a list attribute such as points or viewBox, refusing other text."""
    rest = _NUMBERS.sub(" ", value or "")
    if rest.replace(",", " ").strip():
        raise ValueError(f"expected numbers, got {value!r:.60}")
    return [float(x) for x in _NUMBERS.findall(value or "")]


def parse_transform(value: str) -> np.ndarray:
    """3x3 matrix of a transform list (functions apply right to left, as SVG composes them)."""
    M = np.eye(3)
    pos = 0
    text = value or ""
    while text[pos:].strip():
        m = _TRANSFORM.match(text, pos)
        if m is None:
            raise ValueError(f"transform {value!r:.60}: not understood at character {pos}")
        name, args = m.group(1), parse_numbers(m.group(2))
        M = M @ _transform_matrix(name, args, value)
        pos = m.end()
    return M


def _transform_matrix(name: str, a: list[float], value: str) -> np.ndarray:
    counts = {"matrix": (6,), "translate": (1, 2), "scale": (1, 2), "rotate": (1, 3),
              "skewX": (1,), "skewY": (1,)}
    if len(a) not in counts[name]:
        takes = " or ".join(map(str, counts[name]))
        raise ValueError(f"transform {value!r:.60}: {name}() takes {takes} numbers")
    T = np.eye(3)
    if name == "matrix":
        T[:2, :] = np.array(a).reshape(3, 2).T
    elif name == "translate":
        T[:2, 2] = [a[0], a[1] if len(a) > 1 else 0.0]
    elif name == "scale":
        T[0, 0], T[1, 1] = a[0], a[1] if len(a) > 1 else a[0]
    elif name == "rotate":
        c, s = math.cos(math.radians(a[0])), math.sin(math.radians(a[0]))
        T[:2, :2] = [[c, -s], [s, c]]
        if len(a) == 3:  # rotate about (cx, cy): translate(c) rotate translate(-c)
            cx, cy = a[1], a[2]
            T[:2, 2] = [cx - c * cx + s * cy, cy - s * cx - c * cy]
    elif name == "skewX":
        T[0, 1] = math.tan(math.radians(a[0]))
    else:
        T[1, 0] = math.tan(math.radians(a[0]))
    return T


def parse_style(attrs: dict[str, str]) -> dict[str, str]:
    """Presentation attributes overridden by the declarations of a `style` attribute."""
    out = {k: v for k, v in attrs.items() if k in ("stroke", "stroke-width", "display",
                                                   "visibility")}
    for decl in (attrs.get("style") or "").split(";"):
        if ":" in decl:
            key, val = decl.split(":", 1)
            out[key.strip().lower()] = val.strip()
    return out
