"""What a user waits for, beside a baseline checkout: `bristle plan`, `simulate` and `check`.

Runs each command as a user would (a fresh process, the default cell, the same stroke
file) in this tree and in a baseline tree (for issue 17: commit 1679fe5, checked out with
`git worktree add ../base 1679fe5`), one after the other in the same run, and prints wall
seconds side by side, with this tree's CPU seconds (its worker processes included: spread
evenly over the usable cores, the shortest wall time this much work can take, so the most
speed-up it allows), and what each run reports: the planner's and the verifier's cycle
times, this tree's two lower bounds on the cycle (`planner.motion.cycle_bound`), the plan
file's size, the dense check's largest ratio to each limit, and whether it verified
(`check`, with its reach map's picture and without: the median of --check-runs runs in
each tree, taking turns). For this tree's plans also the cycle of the same plan as a
stop-at-every-point program (every waypoint a fine point at the paint speed,
`bench_motion.inline_program_time`), from the plan file the run wrote, re-planned in this
process after the timed runs. Last, the profile of this tree's plan runs: their reports'
time by stage (`bristle.job.run`).

    python benchmarks/bench_speed.py --baseline ../base [--strokes examples/portrait_250.csv]
        [--large HELD_OUT_4250.csv [--simulate-large]] [--skip-simulate] [--workers 2]

A ~4,250-stroke file: `python examples/make_portrait_strokes.py --strokes 4250 --seed 7
--out HELD_OUT_4250.csv` (the examples' file is seed 0).

`plan` and `simulate` get `--workers` (default: every usable core) in both trees: without
it each picks its workers from the 1-minute load average, which the benchmark's own
previous command keeps high, so back-to-back runs would get one worker where a user on an
idle machine gets all (portrait_250 at 5a177f5: 79.9 s with 2 workers, 105.2 s with 1).

Both trees run with this interpreter (so the same libraries); the baseline's own code is
on its path by running from its folder.
"""

from __future__ import annotations

import argparse
import os
import re
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parents[1]
STOP_SAMPLE = 400  # strokes re-timed with a stop at every waypoint, then extrapolated


def _cpu_of_children() -> float:
    """CPU seconds (user + system) of this process's finished children and theirs."""
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def _run(tree: Path, args: list[str], out: Path) -> tuple[float, float, str]:
    """Wall seconds, CPU seconds (its worker processes included) and combined output of
    `python -m bristle ARGS` run from `tree`."""
    started, cpu = time.perf_counter(), _cpu_of_children()
    done = subprocess.run([sys.executable, "-m", "bristle", *args], cwd=tree, text=True,
                          capture_output=True, env={**os.environ, "PYTHONPATH": str(tree)})
    wall, cpu = time.perf_counter() - started, _cpu_of_children() - cpu
    text = done.stdout + done.stderr
    (out / "log.txt").write_text(text, encoding="utf-8")
    if done.returncode not in (0, 1):
        raise SystemExit(f"{tree}: bristle {' '.join(args)} failed ({done.returncode}):\n"
                         f"{text[-2000:]}")
    return wall, cpu, text


def _clock(text: str) -> float | None:
    """Seconds of the breakdown table's 'cycle' row (m:ss.s or h:mm:ss.s)."""
    m = re.search(r"^cycle\s+([\d:.]+)", text, re.M)
    if not m:
        return None
    parts = [float(x) for x in m.group(1).split(":")]
    return sum(p * 60 ** i for i, p in enumerate(reversed(parts)))


def _figures(text: str, out: Path) -> dict:
    verifier = re.search(r"predicted cycle time ([\d.]+) s", text)
    bounds = re.findall(r"lower bound on the cycle \((.*?)\): ([\d.]+) s", text)
    bound = {("at own speeds" if "own TCP speeds" in what else "joint limits"): float(s)
             for what, s in bounds}
    ratios = dict(re.findall(r"^(velocity|acceleration|jerk|tcp speed)\s+([\d.]+)", text, re.M))
    plan_file = out / "plan.json"
    return {"planner cycle (s)": _clock(text),
            "verifier cycle (s)": float(verifier.group(1)) if verifier else None,
            "lower bound (s)": bound.get("joint limits"),
            "lower bound at own speeds (s)": bound.get("at own speeds"),
            "plan.json (MB)": plan_file.stat().st_size / 1e6 if plan_file.exists() else None,
            "verified": ("OK: every check passed" in text) if "verification" in text else None,
            "largest limit ratio": max(map(float, ratios.values())) if ratios else None}


def _stop_every_point(plan_file: Path, workers: int) -> float:
    """Cycle (s) of the plan in `plan_file` as a stop-at-every-point program (its motion
    planned again here, to have the timed program in memory)."""
    from bench_motion import inline_program_time, paint_motions

    from cell.cellfile import load_cell
    from cell.scene import build_scene
    from planner.motion import path_ik
    from planner.motion.planning import plan_motion
    from planner.ordering.plan_file import read_plan

    cell = load_cell(None)
    plan = read_plan(plan_file)
    program = plan_motion(plan, cell, build_scene(cell), progress=False, workers=workers)
    motions = paint_motions(plan, cell)
    solved = path_ik.solve_paths(cell, [m.X_BT for m in motions])
    return inline_program_time(program, plan, cell, motions, solved, STOP_SAMPLE)


def _shown(value) -> str:
    """A table entry: a number to two decimals, yes/NO, or - for none."""
    if value is None:
        return "-"
    if isinstance(value, bool):
        return "yes" if value else "NO"
    return f"{value:.2f}"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--baseline", type=Path, required=True, help="baseline checkout")
    parser.add_argument("--strokes", type=Path, default=HERE / "examples" / "portrait_250.csv")
    parser.add_argument("--large", type=Path, help="a ~4,250-stroke file, planned too")
    parser.add_argument("--skip-simulate", action="store_true")
    parser.add_argument("--simulate-large", action="store_true",
                        help="simulate the --large file too (at 1679fe5 its dense check alone "
                             "takes some 30 minutes)")
    parser.add_argument("--check-runs", type=int, default=5,
                        help="runs of check in each tree, taking turns; the table gives the "
                             "median (one run of it varied 2.2-3.6 s on a 2-core machine)")
    parser.add_argument("--workers", type=int, default=len(os.sched_getaffinity(0)),
                        help="worker processes of plan and simulate (default: usable cores)")
    args = parser.parse_args()
    files = [args.strokes.resolve()] + ([args.large.resolve()] if args.large else [])
    trees = {"baseline": args.baseline.resolve(), "this tree": HERE}
    rows, profiles = [], []
    with tempfile.TemporaryDirectory() as tmp:
        for strokes in files:
            workers = ["--workers", str(args.workers)]
            # (name, command, whether it writes its outputs and pictures to --out)
            commands = [("plan", ["plan", *workers], True)] + \
                ([("check", ["check"], True), ("check, no --out", ["check"], False)]
                 if strokes == files[0] else [])
            if not args.skip_simulate and (strokes == files[0] or args.simulate_large):
                commands.append(("simulate", ["simulate", *workers], True))
            for name, command, written in commands:
                got = {}
                walls, cpus = ({label: [] for label in trees} for _ in range(2))
                for n in range(args.check_runs if command[0] == "check" else 1):
                    for label, tree in trees.items():
                        out = Path(tmp) / (f"{label}-{name}-{strokes.stem}" + f"-{n}" * (n > 0))
                        out.mkdir()
                        wall, cpu, text = _run(tree, [*command, str(strokes)]
                                               + ["--out", str(out)] * written, out)
                        walls[label].append(wall)
                        cpus[label].append(cpu)
                        got[label] = (statistics.median(walls[label]), _figures(text, out),
                                      statistics.median(cpus[label]))
                        print(f"  {name} {strokes.name} in {label}: {wall:.1f} s", flush=True)
                        stages = re.search(r"^time by stage \(s\):\n((?:  .*\n)+)", text, re.M)
                        if stages and label == "this tree":
                            profiles.append((f"{name} {strokes.name}", wall, stages.group(1)))
                if name == "plan":
                    got["this tree"][1]["stop every point (s)"] = _stop_every_point(
                        Path(tmp) / f"this tree-plan-{strokes.stem}" / "plan.json", args.workers)
                    got["baseline"][1]["stop every point (s)"] = None
                rows.append((f"{name} {strokes.name}", got))
    cores = len(os.sched_getaffinity(0))
    print(f"\n{'command':<34}{'baseline s':>11}{'now s':>9}{'speed-up':>9}{'now CPU s':>11}"
          f"{'at most':>9}")
    for what, got in rows:
        (b, _, _), (n, _, cpu) = got["baseline"], got["this tree"]
        print(f"{what:<34}{b:>11.1f}{n:>9.1f}{b / n:>8.2f}x{cpu:>11.1f}"
              f"{b / (cpu / cores):>8.2f}x")
    print(f"(at most: the speed-up if this tree's CPU seconds were spread evenly over the "
          f"{cores} usable cores, the floor of this much work)")
    print(f"\n{'figure':<54}{'baseline':>11}{'now':>11}")
    for what, got in rows:
        keys = [k for k in got["this tree"][1] if got["this tree"][1][k] is not None
                or got["baseline"][1][k] is not None]
        for key in keys:
            print(f"{what + ': ' + key:<54}{_shown(got['baseline'][1][key]):>11}"
                  f"{_shown(got['this tree'][1][key]):>11}")
        now = got["this tree"][1]
        for key in ("lower bound (s)", "lower bound at own speeds (s)"):
            if now[key] and now["planner cycle (s)"]:
                print(f"{what + ': cycle / ' + key[:-4]:<54}{'':>11}"
                      f"{now['planner cycle (s)'] / now[key]:>11.2f}")
        if now.get("stop every point (s)") and now["planner cycle (s)"]:
            print(f"{what + ': stop every point / planner cycle':<54}{'':>11}"
                  f"{now['stop every point (s)'] / now['planner cycle (s)']:>11.2f}")
    for what, wall, stages in profiles:  # the job's own wall clock, inside the process
        print(f"\nwhere this tree's time goes, {what} ({wall:.1f} s wall, its report's "
              f"time by stage, s):\n{stages}", end="")


if __name__ == "__main__":
    main()
