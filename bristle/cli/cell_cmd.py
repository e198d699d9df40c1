"""`bristle cell show | init | export`: look at, start from, and view the painting cell."""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from bristle.cli import CommandError
from common.units import mm


def register(subparsers) -> None:
    parser = subparsers.add_parser("cell", help="show, write or export the painting cell",
                                   description="The painting cell: robot, brush, canvas, cups.")
    sub = parser.add_subparsers(dest="cell_command", metavar="ACTION", required=True)

    show = sub.add_parser("show", help="what is where, and the reach margins")
    show.add_argument("--cell", metavar="FILE", help="cell file (default: the embedded cell)")
    show.add_argument("--no-collisions", action="store_true",
                      help="skip the collision check of the reach poses (faster, no Drake)")
    show.set_defaults(func=_show)

    init = sub.add_parser("init", help="write the default cell file for editing")
    init.add_argument("path", nargs="?", default="cell.toml", help="where (default: cell.toml)")
    init.add_argument("--force", action="store_true", help="overwrite an existing file")
    init.set_defaults(func=_init)

    export = sub.add_parser("export", help="write the cell as a GLB file for any 3-D viewer")
    export.add_argument("path", help="output file, e.g. cell.glb")
    export.add_argument("--cell", metavar="FILE", help="cell file (default: the embedded cell)")
    export.add_argument("--q-deg", type=float, nargs=6, metavar="Q",
                        help="arm joint angles in degrees (default: home, all zero)")
    export.set_defaults(func=_export)


def _init(args: argparse.Namespace) -> int:
    from cell.cellfile import write_default_cell
    try:
        path = write_default_cell(args.path, force=args.force)
    except FileExistsError as exc:
        raise CommandError(str(exc)) from None
    print(f"wrote {path}: edit it, then pass it with --cell {path}")
    return 0


def _export(args: argparse.Namespace) -> int:
    from cell.cellfile import load_cell
    from cell.export import export_glb
    cell = load_cell(args.cell)
    q = None if args.q_deg is None else np.radians(args.q_deg)
    if q is not None and not cell.arm.within_limits(q).all():
        raise CommandError(f"--q-deg {args.q_deg} is outside the arm's joint limits")
    path = export_glb(cell, Path(args.path), q)
    print(f"wrote {path}")
    return 0


def _rpy_deg(R: np.ndarray) -> str:
    from cell.frames import rpy_of
    return "rpy (" + ", ".join(f"{a:.0f}" for a in np.degrees(rpy_of(R))) + ") deg"


def _show(args: argparse.Namespace) -> int:
    from cell.cellfile import load_cell
    from cell.placement import canvas_corners
    from cell.reach import PAINT_YAWS, reach_margins
    cell = load_cell(args.cell)
    a, t, b, c = cell.arm, cell.tool, cell.tool.brush, cell.canvas
    lines = [f"cell: {cell.name}  ({cell.source})",
             f"robot:   {a.name}, base at {mm(cell.X_WB[:3, 3], 0)} mm, "
             f"{_rpy_deg(cell.X_WB[:3, :3])} in the world",
             "  joint limits (deg): " + "  ".join(
                 f"{i + 1}: {np.degrees(lo):.0f}..{np.degrees(hi):.0f}"
                 for i, (lo, hi) in enumerate(zip(a.lower, a.upper))),
             "  max speed (deg/s): " + " ".join(f"{v:.0f}" for v in np.degrees(a.max_velocity))
             + "   max accel (deg/s^2): "
             + " ".join(f"{v:.0f}" for v in np.degrees(a.max_acceleration)),
             f"table:   top at z = {cell.table.top_z * 1e3:.0f} mm, "
             f"{mm(cell.table.size, 0)} mm centred at {mm(cell.table.center_xy, 0)} mm",
             f"tool:    {t.name}: TCP {mm(t.X_FT[:3, 3], 0)} mm from the flange, "
             f"{_rpy_deg(t.X_FT[:3, :3])}; "
             + (f"adapter d {t.adapter_diameter * 1e3:.0f} x {t.adapter_length * 1e3:.0f} mm, "
                if t.adapter_length else "no adapter, ")
             + f"holder d {t.holder_diameter * 1e3:.0f} x {t.holder_length * 1e3:.0f} mm; "
             f"mass {t.mass:g} kg",
             f"  brush: {b.kind} {b.width * 1e3:g} x {b.thickness * 1e3:g} mm, bristles "
             f"{b.length * 1e3:g} mm; press full {b.press_full * 1e3:g} mm, max "
             f"{b.press_max * 1e3:g} mm; {b.paint_per_dip * 1e6:g} mm^2 of paint per dip"]
    lo, hi = canvas_corners(cell)[:4].min(0), canvas_corners(cell)[:4].max(0)
    lines.append(f"canvas:  {c.width * 1e3:.0f} x {c.height * 1e3:.0f} mm, board "
                 f"{c.thickness * 1e3:g} mm; frame origin {mm(c.X_BC[:3, 3], 0)} mm, "
                 f"{_rpy_deg(c.X_BC[:3, :3])}; spans x {lo[0] * 1e3:.0f}..{hi[0] * 1e3:.0f}, "
                 f"y {lo[1] * 1e3:.0f}..{hi[1] * 1e3:.0f} mm")
    lines.append("cups:    name        kind   grey  bottom centre (mm)    inside d x depth  level")
    for cup in cell.cups:
        grey = f"{cup.grey:.2f}" if cup.grey is not None else "  - "
        lines.append(f"         {cup.name:<11} {cup.kind:<6} {grey}  {mm(cup.p_BO, 0):<21} "
                     f"{cup.diameter * 1e3:3.0f} x {cup.depth * 1e3:3.0f} mm     "
                     f"{cup.level * 1e3:.0f} mm")
    s = cell.sponge
    lines.append(f"sponge:  {mm(s.size, 0)} mm, bottom centre at {mm(s.p_BO, 0)} mm")
    for o in cell.obstacles:
        shape = {"box": lambda: f"box {mm(o.size, 0)} mm",
                 "cylinder": lambda: f"cylinder r {o.radius * 1e3:g} x {o.length * 1e3:g} mm",
                 "mesh": lambda: f"mesh {o.mesh_path} (scale {o.mesh_scale:g})"}[o.shape]()
        lines.append(f"obstacle: {o.name}: {shape} at {mm(o.X_BO[:3, 3], 0)} mm")
    m = cell.motion
    lines.append(f"motion:  approach {m.approach_height * 1e3:g} mm, travel "
                 f"{m.travel_height * 1e3:g} mm, over cups +{m.cup_clearance * 1e3:g} mm; "
                 f"speeds paint {m.paint_speed * 1e3:g}, approach {m.approach_speed * 1e3:g}, "
                 f"travel {m.travel_speed * 1e3:g} mm/s")
    print("\n".join(lines))
    scene = None
    if not args.no_collisions:
        import logging

        import pydrake.common  # noqa: F401  (sets up the "drake" logger, level synced to C++)
        from cell.scene import build_scene
        logging.getLogger("drake").setLevel(logging.WARNING)  # no context-allocation notes
        scene = build_scene(cell)
    margins = reach_margins(cell, scene=scene)
    print(f"\nreach margins: brush vertical at yaws {np.degrees(PAINT_YAWS[0]):.0f}.."
          f"{np.degrees(PAINT_YAWS[-1]):.0f} deg; wrist centre inside the reach shell, "
          "closest joint limit, smallest |q5| (wrist singularity at 0)"
          + ("" if scene is None else "; collision-free solutions only"))
    print(_margin_table(cell, margins))
    bad = [mg for mg in margins if not mg.reachable]
    for mg in bad:
        print(f"PROBLEM: {mg.target.label}: {mg.problem}")
    return 1 if bad else 0


def _margin_table(cell, margins) -> str:
    """One row per canvas corner / centre, per cup and the sponge: the worst of its targets."""
    c = cell.canvas
    special = {(0, 0): "canvas corner (0, 0)", (1, 0): "canvas corner (w, 0)",
               (0, 1): "canvas corner (0, h)", (1, 1): "canvas corner (w, h)",
               (0.5, 0.5): "canvas centre"}
    groups: dict[str, list] = {"canvas, worst point": [], **{n: [] for n in special.values()}}
    for mg in margins:
        t = mg.target
        if t.group == "canvas":
            p_C = c.X_BC[:3, :3].T @ (t.p_B - c.X_BC[:3, 3])
            groups["canvas, worst point"].append(mg)
            name = special.get((round(p_C[0] / c.width, 6), round(p_C[1] / c.height, 6)))
            if name:
                groups[name].append(mg)
        else:
            groups.setdefault(t.group, []).append(mg)
    rows = [f"  {'where':<24} {'reach':>9} {'joint limit':>15} {'|q5|':>7}"]
    for name, ms in groups.items():
        if not ms:
            continue
        if not all(mg.reachable for mg in ms):
            rows.append(f"  {name:<24} UNREACHABLE")
            continue
        worst = min(ms, key=lambda mg: mg.joint_margin)
        rows.append(f"  {name:<24} {min(mg.reach_margin for mg in ms) * 1e3:6.0f} mm "
                    f"{np.degrees(worst.joint_margin):6.0f} deg (j{worst.worst_joint}) "
                    f"{np.degrees(min(mg.wrist_angle for mg in ms)):4.0f} deg")
    return "\n".join(rows)
