"""The size of `plan.json`, beside a baseline checkout's, for the same strokes in one run.

Writes portrait stroke sets (`planner.strokes.synthetic_sets.portrait_rows`, the paper's row
format) of about 250 and 4,250 strokes, runs `bristle plan STROKES --out DIR --plan-only`
with this tree and, with `--baseline DIR` (a checkout of another commit, e.g. 1679fe5 in a
git worktree), with that tree, each in a fresh process of this Python, and prints the sizes
and wall times side by side. It also reads this tree's plan back and checks the round trip
is exact (the plan file is enough to re-run motion from it).

    python benchmarks/bench_plan_file.py [--sizes 250 4250] [--baseline ../base]
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))


def _plan(tree: Path, strokes: Path, out: Path) -> float:
    start = time.perf_counter()
    subprocess.run([sys.executable, "-m", "bristle", "plan", str(strokes), "--out", str(out),
                    "--plan-only"], cwd=tree, check=True, capture_output=True)
    return time.perf_counter() - start


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[250, 4250])
    parser.add_argument("--baseline", type=Path, help="a checkout of the baseline commit")
    args = parser.parse_args(argv)

    from planner.ordering.plan_file import plan_to_json, read_plan
    from planner.strokes.readers.paper import write_paper_rows
    from planner.strokes.synthetic_sets import portrait_rows

    trees = [("this tree", REPO)] + ([("baseline", args.baseline.resolve())]
                                     if args.baseline else [])
    print(f"{'strokes':>7} {'tree':<10} {'plan.json':>12} {'plan-only wall':>15}  round trip")
    ok = True
    with tempfile.TemporaryDirectory() as tmp:
        for n in args.sizes:
            strokes = Path(tmp) / f"portrait_{n}.csv"
            write_paper_rows(strokes, portrait_rows(n, seed=0), f"portrait {n}, seed 0")
            for name, tree in trees:
                out = Path(tmp) / f"{name.replace(' ', '_')}_{n}"
                wall = _plan(tree, strokes, out)
                path = out / "plan.json"
                exact = ""
                if tree == REPO:
                    same = plan_to_json(read_plan(path)) == path.read_text(encoding="utf-8")
                    exact, ok = ("exact" if same else "DIFFERS"), ok and same
                print(f"{n:>7} {name:<10} {path.stat().st_size / 1e6:>9.2f} MB {wall:>13.1f} s"
                      f"  {exact}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
