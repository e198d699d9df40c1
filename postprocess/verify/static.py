"""Static checks of a RAPID program: every data literal is the record its context needs.

Before anything runs, each declaration and each literal argument is converted by its type
(`postprocess.rapid.data.as_*`, the robtargets in one batch): a robtarget with a non-unit
quaternion, a confdata that is no confdata, a jointtarget with six numbers missing are
found wherever they are written, also in code that only a restart would execute.
"""

from __future__ import annotations

from postprocess.rapid import data as rd
from postprocess.rapid.syntax import Call, Const, Func, statements
from postprocess.rapid.load import RapidProgram
from postprocess.rapid.symbols import MAX_STRING

CONVERTERS = {"robtarget": rd.as_robtarget, "jointtarget": rd.as_jointtarget,
              "tooldata": rd.as_tooldata, "wobjdata": rd.as_wobjdata,
              "speeddata": rd.as_speeddata, "zonedata": rd.as_zonedata}
#: Types of the positional arguments of the Move instructions bristle writes.
_MOVE_ARGS = {"MOVEL": ("robtarget", "speeddata", "zonedata", "tooldata"),
              "MOVEJ": ("robtarget", "speeddata", "zonedata", "tooldata"),
              "MOVEABSJ": ("jointtarget", "speeddata", "zonedata", "tooldata")}


def _report(checks: list[tuple], add) -> None:
    """add(file, line, message) for each (value, type, what, file, line) that its type's
    converter rejects, in order; the robtargets, most of a program, converted in one batch
    (`rd.robtargets`)."""
    rob = [value for value, typ, *_ in checks if typ == "robtarget"]
    converted = iter(rd.robtargets(rob))
    for value, typ, what, file, line in checks:
        if typ == "string":
            if not isinstance(value, str) or len(value) > MAX_STRING:
                add(file, line, f"{what}: a string of at most {MAX_STRING} characters expected")
            continue
        if typ == "robtarget":
            error = next(converted)
        elif typ in CONVERTERS:
            try:
                CONVERTERS[typ](value)
                error = None
            except rd.RapidDataError as exc:
                error = exc
        else:
            continue
        if isinstance(error, rd.RapidDataError):
            add(file, line, f"{what}: {error}")


def _routine_params(program: RapidProgram) -> dict[str, tuple]:
    return {key: r.params for m in program.modules.values() for key, r in m.routines.items()}


def check_literals(program: RapidProgram, add) -> None:
    """Call add(file, line, message) for every literal that is not what its context needs."""
    params = _routine_params(program)
    checks = []  # (value, type, what, file, line), in the program's order

    for mod in program.modules.values():
        for d in mod.decls.values():
            if isinstance(d.value, Const):
                checks.append((d.value.value, d.type, f"{d.storage} {d.type} {d.name}",
                               mod.file, d.line))

        def _call(s: Call):
            positional = [a.value for a in s.args if a.name is None]
            key = s.name.upper()
            types = _MOVE_ARGS.get(key) or tuple(t for t, _ in params.get(key, ()))
            for k, (value, typ) in enumerate(zip(positional, types)):
                if isinstance(value, Const):
                    checks.append((value.value, typ, f"{s.name} argument {k + 1} ({typ})",
                                   mod.file, s.line))
                elif isinstance(value, Func) and value.name.upper() == "OFFS" and isinstance(
                        value.args[0], Const):
                    checks.append((value.args[0].value, "robtarget", f"{s.name}: Offs argument",
                                   mod.file, s.line))
            for a in s.args:
                if a.name and a.name.upper() == "WOBJ" and isinstance(a.value, Const):
                    checks.append((a.value.value, "wobjdata", f"{s.name} \\WObj", mod.file,
                                   s.line))

        for r in mod.routines.values():
            for s in (*statements(r.body), *statements(r.error)):
                if isinstance(s, Call) and s.name:
                    _call(s)
    _report(checks, add)
