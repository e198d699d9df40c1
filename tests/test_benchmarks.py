"""The benchmarks' own models run on the current program types (bench_motion's peers had
broken unnoticed when the operations became typed): the stop-at-every-point and the
dip-before-every-stroke programs of the house example, each slower than bristle's."""

import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "benchmarks"))

import bench_motion  # noqa: E402
import bench_speed  # noqa: E402


@pytest.fixture(scope="module")
def house(cell, scene, tmp_path_factory):
    from bristle.job import make_plan
    from planner.motion.planning import plan_motion
    from planner.ordering.plan_file import write_plan

    plan = make_plan(REPO / "examples" / "house.json", cell)
    plan_file = tmp_path_factory.mktemp("house") / "plan.json"
    write_plan(plan_file, plan)
    return plan, plan_motion(plan, cell, scene, progress=False), plan_file


def test_stop_every_point_and_dip_every_stroke_are_slower(house, cell, scene):
    from planner.motion import path_ik
    from planner.motion.transfer import plan_transfer

    plan, program, plan_file = house
    motions = bench_motion.paint_motions(plan, cell)
    assert len(motions) == sum(type(op).__name__ == "Paint" for op in plan.ops) > 0
    solved = path_ik.solve_paths(cell, [m.X_BT for m in motions])
    inline = bench_motion.inline_program_time(program, plan, cell, motions, solved, 400)
    assert inline > 1.2 * program.cycle_time
    assert bench_speed._stop_every_point(plan_file, workers=1) == pytest.approx(inline)
    dip_every, extra = bench_motion._dip_every_stroke(program, plan, cell, scene,
                                                      plan_transfer, 5)
    assert extra > 0 and dip_every > program.cycle_time + extra * 2.0  # a dip and wipe: 4 s
