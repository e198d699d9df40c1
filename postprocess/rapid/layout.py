"""Module layout of a RAPID program: the main module, and part modules under a line budget.

`assemble` takes the text the writer made for each block (runner lines + stroke routine)
and lays it out. Everything fits the budget: one module, main calls Part001 directly.
Otherwise each part module holds one runner (Part<k>) and its strokes, and main runs the
parts in turn:

    IF nLastStroke < <last stroke of the part> THEN
      Load \\Dynamic, sPartDir \\File:="<name>_P<k>.mod";
      %"Part<k>"%;                              ! late binding: not loaded at link time
      UnLoad sPartDir \\File:="<name>_P<k>.mod";
    ENDIF

so a resumed program does not even load the parts it has finished. The counter and all
shared data live in the main module, which stays loaded: a PERS declared in a dynamically
loaded module would lose its value on UnLoad. If a part is still loaded after a stop
(Load then raises ERR_LOADED), main's error handler skips the Load and runs it; any other
error is raised on, so the controller stops with its message.
"""

from __future__ import annotations

from dataclasses import dataclass

from postprocess.rapid import data as rd

IND = "  "



@dataclass(frozen=True)
class RapidModule:
    name: str
    lines: tuple[str, ...]
    role: str  # "main" or "part"


RESUME_NOTE = ("Resume: nLastStroke counts the strokes painted to the end. Start main again "
               "to continue after it (from jHome, re-dipping first); set it to 0 to start over.")


def _header(w, title: str, facts: list[str]) -> list[str]:
    return [f"{IND}! bristle painting program {w.opt.name}: {title}",
            *[f"{IND}! {line}" for line in facts]]


def _data(w, split: bool) -> list[str]:
    tool, cell = w.cell.tool, w.cell
    X_WU = cell.X_WB @ cell.canvas.X_BC
    q_home = w.program.segments[0].trajectory.eval([0.0])[0][0]
    lines = [f"{IND}! the brush ({tool.name}: TCP at the bristle tip, z out of the brush) and "
             "the canvas (origin at a corner, z out of the surface)",
             f"{IND}PERS tooldata tBrush := {rd.tooldata_text(tool.X_FT, tool.mass, tool.cog)};",
             f"{IND}PERS wobjdata wCanvas := {rd.wobjdata_text(X_WU)};",
             *[f"{IND}CONST speeddata {n} := {text};" for n, text in w.speeds.decls],
             *[f"{IND}CONST zonedata {n} := {text};" for n, text in sorted(w.zones.items())],
             f"{IND}! the configuration the program starts from, and resumes from",
             f"{IND}CONST jointtarget jHome := {rd.jointtarget_text(q_home)};"]
    if split:
        lines.append(f'{IND}CONST string sPartDir := "{w.opt.part_dir}";')
    return lines + [f"{IND}! {RESUME_NOTE}", f"{IND}PERS num nLastStroke := 0;",
                    f"{IND}VAR bool bResume := FALSE;"]


def _resume_routines(w) -> list[str]:
    vj, vl, d = w.speeds.resume_joint, w.speeds.resume_linear, IND * 2
    return [f"{IND}PROC ResumeAt(jointtarget jEntry)",
            f"{d}MoveAbsJ jHome, {vj}, fine, tBrush;",
            f"{d}MoveAbsJ jEntry, {vj}, fine, tBrush;",
            f"{d}bResume := FALSE;",
            f"{IND}ENDPROC",
            f"{IND}PROC GoEntry(robtarget pEntry, num nLift)",
            f"{d}MoveJ Offs(pEntry,0,0,nLift), {vj}, fine, tBrush \\WObj:=wCanvas;",
            f"{d}MoveL pEntry, {vl}, fine, tBrush \\WObj:=wCanvas;",
            f"{d}bResume := FALSE;",
            f"{IND}ENDPROC"]


def _main(w, part_calls: list[str], tail: list[str], split: bool) -> list[str]:
    d = IND * 2
    lines = [f"{IND}PROC main()",
             f"{d}! configuration monitoring: the controller keeps the planned configurations",
             f"{d}ConfL \\On;", f"{d}ConfJ \\On;",
             f"{d}bResume := nLastStroke > 0;",
             f"{d}MoveAbsJ jHome, {w.speeds.resume_joint}, fine, tBrush;",
             *part_calls, *tail]
    if split:
        lines += [f"{IND}ERROR", f"{d}IF ERRNO = ERR_LOADED TRYNEXT;", f"{d}RAISE;"]
    return lines + [f"{IND}ENDPROC"]


def _packs(sizes: list[int], budget: int) -> list[list[int]]:
    """Consecutive groups of block indices whose sizes add up to at most `budget` (one block
    at least per group)."""
    groups, size = [[]], 0
    for i, n in enumerate(sizes):
        if groups[-1] and size + n > budget:
            groups.append([])
            size = 0
        groups[-1].append(i)
        size += n
    return groups if groups[0] else []


def _part_routine(name: str, runner: list[list[str]]) -> list[str]:
    return [f"{IND}PROC {name}()", *[line for lines in runner for line in lines], f"{IND}ENDPROC"]


def assemble(w, body: list[tuple[list[str], list[str]]], blocks, facts: list[str]) -> list[RapidModule]:
    """[main, part 1, ...] from the per-block texts (the last block is the tail)."""
    strokes, (tail, _) = body[:-1], body[-1]
    name = w.opt.name

    def main_module(title: str, split: bool, part_calls: list[str], inline: list[str]):
        return [f"MODULE {name}", *_header(w, title, facts), *_data(w, split),
                *_main(w, part_calls, tail, split), *_resume_routines(w),
                *[line for lines in w.routines.values() for line in lines], *inline,
                "ENDMODULE"]

    runner = "Part001"
    inline = (_part_routine(runner, [r for r, _ in strokes]) +
              [line for _, s in strokes for line in s]) if strokes else []
    calls = [f"{IND * 2}{runner};"] if strokes else []
    single = main_module("one module", False, calls, inline)
    if len(single) <= w.opt.line_budget or len(strokes) <= 1:
        if strokes:
            w.names.add(runner, "runner routine")
        return [RapidModule(name, tuple(single), "main")]

    overhead = 7 + len(facts[:3])  # MODULE, header, PROC/ENDPROC, ENDMODULE
    groups = _packs([len(r) + len(s) for r, s in strokes], w.opt.line_budget - overhead)
    width = max(3, len(str(len(groups))))
    parts, calls = [], []
    for k, group in enumerate(groups, start=1):
        mod = w.names.add(f"{name}_P{k:0{width}d}", f"part module {k}")
        routine = w.names.add(f"Part{k:0{width}d}", f"runner routine {k}")
        first, last = blocks[group[0]].number, blocks[group[-1]].number
        file = mod + w.opt.extension
        d = IND * 3
        calls += [f"{IND * 2}IF nLastStroke < {last} THEN",
                  f'{d}Load \\Dynamic, sPartDir \\File:="{file}";', f'{d}%"{routine}"%;',
                  f'{d}UnLoad sPartDir \\File:="{file}";', f"{IND * 2}ENDIF"]
        title = (f"module {k + 1} of {len(groups) + 1}: part {k}, strokes {first}..{last}; "
                 f"loaded and run by {name}:main")
        lines = [f"MODULE {mod}", *_header(w, title, facts[:3]),
                 *_part_routine(routine, [strokes[i][0] for i in group]),
                 *[line for i in group for line in strokes[i][1]], "ENDMODULE"]
        parts.append(RapidModule(mod, tuple(lines), "part"))
    main = main_module(f"module 1 of {len(groups) + 1} (main)", True, calls, [])
    return [RapidModule(name, tuple(main), "main"), *parts]
