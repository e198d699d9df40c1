"""Static checks of a RAPID program: every data literal is the record its context needs.

Before anything runs, each declaration and each literal argument is converted by its type
(`postprocess.rapid.data.as_*`): a robtarget with a non-unit quaternion, a confdata that is no confdata,
a jointtarget with six numbers missing are found wherever they are written, also in code
that only a restart would execute.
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


def _check(value, typ: str, what: str, file: str, line: int, add) -> None:
    if typ == "string":
        if not isinstance(value, str) or len(value) > MAX_STRING:
            add(file, line, f"{what}: a string of at most {MAX_STRING} characters expected")
        return
    if typ not in CONVERTERS:
        return
    try:
        CONVERTERS[typ](value)
    except rd.RapidDataError as exc:
        add(file, line, f"{what}: {exc}")


def _routine_params(program: RapidProgram) -> dict[str, tuple]:
    return {key: r.params for m in program.modules.values() for key, r in m.routines.items()}


def check_literals(program: RapidProgram, add) -> None:
    """Call add(file, line, message) for every literal that is not what its context needs."""
    params = _routine_params(program)
    for mod in program.modules.values():
        for d in mod.decls.values():
            if isinstance(d.value, Const):
                _check(d.value.value, d.type, f"{d.storage} {d.type} {d.name}", mod.file, d.line,
                       add)

        def _call(s: Call):
            positional = [a.value for a in s.args if a.name is None]
            key = s.name.upper()
            types = _MOVE_ARGS.get(key) or tuple(t for t, _ in params.get(key, ()))
            for k, (value, typ) in enumerate(zip(positional, types)):
                if isinstance(value, Const):
                    _check(value.value, typ, f"{s.name} argument {k + 1} ({typ})", mod.file,
                           s.line, add)
                elif isinstance(value, Func) and value.name.upper() == "OFFS" and isinstance(
                        value.args[0], Const):
                    _check(value.args[0].value, "robtarget", f"{s.name}: Offs argument",
                           mod.file, s.line, add)
            for a in s.args:
                if a.name and a.name.upper() == "WOBJ" and isinstance(a.value, Const):
                    _check(a.value.value, "wobjdata", f"{s.name} \\WObj", mod.file, s.line, add)

        for r in mod.routines.values():
            for s in (*statements(r.body), *statements(r.error)):
                if isinstance(s, Call) and s.name:
                    _call(s)
