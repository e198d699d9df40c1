"""Ordering at painting scale: colour changes, pen-up travel and time, input vs greedy vs bristle.

    python benchmarks/bench_ordering.py [--strokes 250 4250] [--seed 0]

For each stroke count, in one run: realistic strokes (`planner.strokes.synthetic_sets.portrait_strokes`:
coarse to fine, greys from a photograph), quantised to the default cell's greys and brush
widths, split into passes where wider than the brush (as `bristle plan` does); then the
precedence graph on the passes' footprints and three orders of the same strokes:

* input: the order of the file;
* greedy: bristle's colour runs with nearest-neighbour order inside each run, no local
  search (the "greedy-only" baseline);
* optimised: bristle's ordering (colour runs, relocation, 2-opt, iterated local search).

Times are wall-clock and process CPU (the machine may be shared); "order s" includes the
precedence graph. Targets (issue 3): colour changes input / optimised >= 3, travel of
optimised <= 0.8 x greedy, 4,250 strokes ordered in < 5 s.
"""

from __future__ import annotations

import argparse
import os
import sys
import time


def _timed(fn):
    wall, cpu = time.perf_counter(), time.process_time()
    out = fn()
    return out, time.perf_counter() - wall, time.process_time() - cpu


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--strokes", type=int, nargs="+", default=[250, 4250])
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)

    import numpy as np

    from cell.cellfile import load_cell
    from planner.ordering.order import order_strokes
    from planner.ordering.precedence import precedence_graph
    from planner.strokes.quantise import quantise
    from planner.strokes.synthetic_sets import portrait_strokes
    from planner.strokes.passes import split_into_passes

    cell = load_cell(None)
    brush = cell.tool.brush
    size = (cell.canvas.width, cell.canvas.height)
    ok = True
    for n in args.strokes:
        strokes, _ = quantise(portrait_strokes(n, size, seed=args.seed), size, cell.greys)
        passes = [split_into_passes(s, brush) for s in strokes]
        cups = [c.name for c in cell.paint_cups]
        colours = np.array([cups.index(cell.cup_for_grey(s.grey).name) for s in strokes])
        graph, g_wall, g_cpu = _timed(lambda: precedence_graph(strokes, colours,
                                                               footprints=passes))
        print(f"\n{n} strokes ({sum(map(len, passes))} pieces with passes), "
              f"{len(graph.edges)} precedence edges of {graph.candidates} candidate pairs: "
              f"{g_wall:.2f} s wall, {g_cpu:.2f} s CPU")
        print(f"{'order':>10} {'colour changes':>15} {'travel m':>9} {'order s':>8} "
              f"{'CPU s':>6}")
        rows = {}
        for method in ("input", "greedy", "optimised"):
            o, wall, cpu = _timed(lambda: order_strokes(strokes, brush, method, colours=colours,
                                                        precedence=graph))
            if method != "input":
                wall, cpu = wall + g_wall, cpu + g_cpu
            rows[method] = o
            print(f"{method:>10} {o.colour_changes:15d} {o.travel:9.2f} {wall:8.2f} {cpu:6.2f}")
        fewer = rows["input"].colour_changes / max(rows["optimised"].colour_changes, 1)
        shorter = 1 - rows["optimised"].travel / rows["greedy"].travel
        total = wall
        checks = [(f"colour changes input / bristle = {fewer:.1f} (>= 3)", fewer >= 3),
                  (f"travel {100 * shorter:.1f}% below greedy-only (>= 20%)", shorter >= 0.2)]
        if n >= 4000:
            load = os.getloadavg()[0]
            checks.append((f"ordered in {total:.2f} s wall, {cpu:.2f} s CPU (< 5 s; load "
                           f"average {load:.1f} on {os.cpu_count()} cores)", total < 5))
        for text, passed in checks:
            print(f"  {'PASS' if passed else 'FAIL'}: {text}")
            ok &= passed
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
