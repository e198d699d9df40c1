"""The plan as JSON: written by `bristle plan`, read back bit for bit.

Format, version 3 (UTF-8 JSON, one object)::

    {
      "format": "bristle-plan", "version": 3, "units": "m",
      "canvas": {"width": 0.25, "height": 0.25}, "cell": "<default>", "margin": 0.0005,
      "source": "examples/house.json", "source_sha256": "753b...",
      "summary": {"input": {...}, "planned": {...}, "order": "optimised", ...},
      "operations": [
        {"op": "dip", "cup": "grey10", "grey": 0.1},
        {"op": "wipe", "cup": "grey10"},
        {"op": "travel", "from": {"cup": "grey10"}, "to": [0.12, 0.08]},
        {"op": "paint", "source": 17, "passes": 3, "pass": 1,
         "stroke": {<as in a bristle stroke file>}},
        {"op": "wash", "cup": "water"}, {"op": "dry"}, ...
      ]
    }

Places are [x, y] canvas points (m) or stations: {"cup": name}, {"station": "sponge"} or
{"station": "home"}. A paint leaves out the fields at their defaults (reversed false,
pass 0, passes 1, piece 0, pieces 1), a stroke its source where it is the plan's and its
radii where they are all one "radius" (version 2 wrote them all; it is read too). Numbers
are written as Python's shortest round-trip text, so a plan read back is identical. Tool paths are not stored: the motion stage makes them from the
strokes, the same for the same plan and cell (version 1 stored them; it is not read).
"""

from __future__ import annotations

import json
import os
from dataclasses import asdict
from pathlib import Path

import numpy as np

from common.atomic import write_text
from common.errors import UserError
from planner.ordering.operations import (Dip, Dry, Paint, Station, StationKind, Travel, Wash,
                                         Wipe, cup_station)
from planner.ordering.plan import Plan, PlanSummary, ScheduleStats
from planner.strokes.stroke import POLYLINE
from planner.strokes.stroke_file import _stroke_from_json, _stroke_to_json

FORMAT_NAME = "bristle-plan"
VERSION = 3
READS = (2, 3)  # version 2 wrote every field of every paint and stroke
_PAINT_DEFAULTS = {"reversed": False, "pass": 0, "passes": 1, "piece": 0, "pieces": 1}
_SIMPLE = {"dip": Dip, "wipe": Wipe, "wash": Wash, "dry": Dry}


class PlanFileError(UserError, ValueError):
    """A plan file that cannot be read: the message names the file, where and what."""


def plan_to_json(plan: Plan) -> str:
    head = {"format": FORMAT_NAME, "version": VERSION, "units": "m",
            "canvas": {"width": plan.canvas_size[0], "height": plan.canvas_size[1]},
            "cell": plan.cell_source, "margin": plan.margin, "source": plan.source,
            "source_sha256": plan.source_sha256, "summary": asdict(plan.summary)}
    text = json.dumps(head, indent=1, allow_nan=False)[:-2]
    body = ",\n".join(" " + json.dumps(_op_to_json(op, plan.source), allow_nan=False)
                      for op in plan.ops)
    return f'{text},\n "operations": [\n{body}\n ]\n}}\n'


def write_plan(path: str | os.PathLike, plan: Plan) -> None:
    """Write the plan (one operation per line), atomically."""
    write_text(path, plan_to_json(plan))


def read_plan(path: str | os.PathLike) -> Plan:
    path = Path(path)
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise PlanFileError(f"{path}: cannot read the plan ({exc.strerror})") from None
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise PlanFileError(f"{path}: not a JSON plan file ({exc})") from None
    return plan_from_json(doc, str(path))


def plan_from_json(doc, where: str = "<plan>") -> Plan:
    """A Plan from the parsed JSON document `doc` (errors name `where`)."""
    if not isinstance(doc, dict) or doc.get("format") != FORMAT_NAME:
        raise PlanFileError(f"{where}: not a bristle plan (\"format\" must be {FORMAT_NAME!r})")
    if doc.get("version") not in READS:
        raise PlanFileError(f"{where}: plan version {doc.get('version')!r}: this bristle reads "
                            f"versions {', '.join(map(str, READS))}")
    try:
        summary = dict(doc["summary"])
        summary["input"] = ScheduleStats(**summary["input"])
        summary["planned"] = ScheduleStats(**summary["planned"])
        canvas = (float(doc["canvas"]["width"]), float(doc["canvas"]["height"]))
        head = dict(summary=PlanSummary(**summary), canvas_size=canvas,
                    cell_source=str(doc["cell"]), margin=float(doc["margin"]),
                    source=str(doc["source"]), source_sha256=str(doc["source_sha256"]))
        ops = doc["operations"]
    except (KeyError, TypeError) as exc:
        raise PlanFileError(f"{where}: missing or malformed header field ({exc})") from None
    if not isinstance(ops, list) or not ops:
        raise PlanFileError(f"{where}: \"operations\" must be a non-empty list")
    source = head["source"]
    return Plan(ops=tuple(_op_from_json(where, i, item, source) for i, item in enumerate(ops)),
                **head)


def _op_to_json(op, source: str) -> dict:
    if isinstance(op, Paint):
        fields = {"reversed": op.reversed, "pass": op.pass_index, "passes": op.passes,
                  "piece": op.piece, "pieces": op.pieces}
        return {"op": "paint", "source": op.source,
                **{k: v for k, v in fields.items() if v != _PAINT_DEFAULTS[k]},
                "stroke": _stroke_json(op.stroke, source)}
    if isinstance(op, Travel):
        return {"op": "travel", "from": _place(op.start), "to": _place(op.end)}
    name = next(k for k, v in _SIMPLE.items() if isinstance(op, v))
    return {"op": name, **asdict(op)}


def _op_from_json(where: str, i: int, item, source: str):
    at = f"{where}: operation {i}"
    if not isinstance(item, dict) or "op" not in item:
        raise PlanFileError(f"{at}: expected an object with an \"op\" field")
    kind = item["op"]
    try:
        if kind == "paint":
            stroke = _stroke_from_json(where, i, {"source": source, **item["stroke"]}, 1.0)
            f = {**_PAINT_DEFAULTS, **item}
            return Paint(stroke, int(item["source"]), bool(f["reversed"]), int(f["pass"]),
                         int(f["passes"]), int(f["piece"]), int(f["pieces"]))
        if kind == "travel":
            return Travel(_read_place(item["from"]), _read_place(item["to"]))
        if kind in _SIMPLE:
            return _SIMPLE[kind](**{k: v for k, v in item.items() if k != "op"})
    except (KeyError, TypeError, ValueError) as exc:
        raise PlanFileError(f"{at} ({kind}): bad or missing field ({exc})") from None
    raise PlanFileError(f"{at}: unknown operation {kind!r}: expected paint, travel, "
                        f"{', '.join(_SIMPLE)}")


def _stroke_json(stroke, source: str) -> dict:
    """As in a stroke file, with the index always written and the source where it is not
    the plan's (exact round trip); one "radius" for a polyline whose radii are all the same
    (a pass of a split stroke, the most common piece), which stroke files allow too."""
    out = {**_stroke_to_json(stroke), "index": stroke.index}
    out.pop("source", None)
    if stroke.source != source:
        out["source"] = stroke.source
    radii = stroke.radii
    if stroke.kind == POLYLINE and np.all(radii == radii[0]):
        del out["radii"]
        out = {**{k: v for k, v in out.items() if k != "grey"}, "radius": float(radii[0]),
               "grey": out["grey"]}
    return out


def _place(place):
    if not isinstance(place, Station):
        return [place[0], place[1]]
    return {"cup": place.cup} if place.kind is StationKind.CUP else {"station": place.kind.value}


def _read_place(value):
    if isinstance(value, list) and len(value) == 2:
        return float(value[0]), float(value[1])
    if isinstance(value, dict) and set(value) == {"cup"} and isinstance(value["cup"], str):
        return cup_station(value["cup"])
    if isinstance(value, dict) and set(value) == {"station"} and value["station"] in (
            StationKind.SPONGE.value, StationKind.HOME.value):
        return Station(StationKind(value["station"]))
    raise ValueError(f"a place is [x, y], {{\"cup\": name}} or {{\"station\": \"sponge\" | "
                     f"\"home\"}}, got {value!r}")
