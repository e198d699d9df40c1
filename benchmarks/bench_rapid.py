"""RAPID post and verifier at painting scale: time to plan, to post, to verify; output size.

    python benchmarks/bench_rapid.py [--strokes 250 4250] [--budget 5000] [--order optimised]
                                     [--out DIR]

For each stroke count (planner.strokes.synthetic_sets.portrait_strokes), in one run: the time to plan
(quantise + planner.ordering.plan.make_plan: order and paint schedule; planner.motion.planning.plan_motion:
IK, timing, transfers), the RAPID post (render + write), the verifier (read back, replay
the fresh run and a restart after every stroke, check every move) and the size of the
output (modules, lines, bytes), with the cycle time the planner predicts next to the one
the verifier predicts for the program as written.

`--plan simple` replaces make_plan with the stand-in below (the strokes as they are, no
passes, grouped by grey light to dark, nearest-neighbour order, a dip and a wipe whenever
the paint budget is used up, a wash and a dry at each colour change): it keeps every
painted point on the canvas, which make_plan's passes do not yet (they run on past the
canvas edge), so the verifier's verdict at scale is about the post and not the plan.
"""

from __future__ import annotations

import argparse
import logging
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))


def simple_plan(strokes, cell):
    """The stand-in plan of `--plan simple` (see the module notes), in plan_motion's shape."""
    from rapid_programs import Dip, Dry, Paint, Plan, Wash, Wipe

    groups: dict[str, list] = {}
    for s in strokes:
        groups.setdefault(cell.cup_for_grey(s.grey).name, []).append(s)
    ops, at = [], np.zeros(2)
    for cup in sorted(groups, key=lambda n: -next(c.grey for c in cell.cups if c.name == n)):
        if ops:
            ops += [Wash(), Dry()]
        left, used = list(groups[cup]), np.inf
        while left:
            k = int(np.argmin([np.linalg.norm(s.start - at) for s in left]))
            stroke = left.pop(k)
            if used + stroke.painted_area() > cell.tool.brush.paint_per_dip:
                ops += [Dip(cup), Wipe(cup)]
                used = 0.0
            ops.append(Paint(stroke))
            used += stroke.painted_area()
            at = stroke.end
    return Plan((*ops, Wash(), Dry()))


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--strokes", type=int, nargs="+", default=[250, 4250])
    parser.add_argument("--budget", type=int, default=5000, help="lines per module")
    parser.add_argument("--out", type=Path, help="keep the programs here (default: a temp dir)")
    parser.add_argument("--order", default="optimised", choices=["input", "greedy", "optimised"])
    parser.add_argument("--plan", default="planner", choices=["planner", "simple"],
                        help="make_plan (default) or the stand-in (see the module notes)")
    args = parser.parse_args(argv)

    import pydrake.common  # noqa: F401
    from cell.cellfile import load_cell
    from cell.scene import build_scene
    from planner.motion.planning import plan_motion
    from planner.ordering.plan import make_plan
    from planner.strokes.quantise import quantise
    from planner.strokes.synthetic_sets import portrait_strokes
    from postprocess.rapid.files import write_program
    from postprocess.rapid.writer import RapidOptions, render_program
    from postprocess.verify.replay import verify_program

    logging.getLogger("drake").setLevel(logging.WARNING)
    cell = load_cell(None)
    scene = build_scene(cell)
    rows = []
    for n in args.strokes:
        size = (cell.canvas.width, cell.canvas.height)
        t0 = time.perf_counter()
        strokes = portrait_strokes(n, size, seed=0)
        if args.plan == "simple":
            plan = simple_plan(strokes, cell)
        else:
            plan = make_plan(quantise(strokes, size, cell.greys)[0], cell, args.order,
                             progress=True)
        t_order = time.perf_counter() - t0
        program = plan_motion(plan, cell, scene, progress=True)
        t_plan = time.perf_counter() - t0
        out = args.out / str(n) if args.out else Path(tempfile.mkdtemp(prefix=f"rapid{n}_"))
        opt = RapidOptions(line_budget=args.budget)
        t0 = time.perf_counter()
        modules = render_program(program, cell, opt)
        paths = write_program(modules, out, opt)
        t_post = time.perf_counter() - t0
        t0 = time.perf_counter()
        report = verify_program(paths[0], cell, scene, progress=True)
        t_verify = time.perf_counter() - t0
        lines = sum(len(m.lines) for m in modules)
        size = sum(p.stat().st_size for p in paths)
        rows.append((n, t_order, t_plan, t_post, t_verify, len(modules), lines,
                     max(len(m.lines) for m in modules), size, program.cycle_time,
                     report.cycle_time, report.ok, report.queries))
        if not report.ok:
            print(report.summary(10))
        print(f"{n} strokes: program in {out}")
    print("\nstrokes  order s  plan s  post s  verify s  modules   lines  max/module     MB  "
          "cycle plan s  cycle RAPID s  verified  queries")
    for r in rows:
        print(f"{r[0]:7d} {r[1]:8.1f} {r[2]:7.1f} {r[3]:7.1f} {r[4]:9.1f} {r[5]:8d} {r[6]:7d} "
              f"{r[7]:11d} {r[8] / 1e6:6.1f} {r[9]:13.0f} {r[10]:14.0f} {str(r[11]):>9} "
              f"{r[12]:8d}")
    print("(plan s includes order s: quantise + make_plan; the rest is plan_motion)")
    return 0 if all(r[11] for r in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
