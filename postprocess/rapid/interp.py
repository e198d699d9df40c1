"""A small interpreter of RAPID control flow: what a program really does, in which order.

The verifier replays the program the controller would run: routine calls (direct and late
bound), IF, assignments, PERS data that survive a stop, Load/UnLoad of part modules. It
does not move anything: every Move instruction becomes a `MoveEvent` with its arguments
evaluated, handed to a callback. A stop is simulated by a callback raising `Stop`; running
main again with the same `pers` dict is a restart after "PP to main" (VAR data start over,
PERS keep their values, dynamically loaded modules are gone).
"""

from __future__ import annotations

from dataclasses import dataclass

from postprocess.rapid import data as rd
from postprocess.rapid.syntax import Agg, Assign, Binary, Call, Const, Flow, Func, If, Name, Unary
from postprocess.rapid.load import RapidProgram

MOVES = ("MOVEL", "MOVEJ", "MOVEABSJ")
_IDENTITY = ((0.0, 0.0, 0.0), (1.0, 0.0, 0.0, 0.0))
PREDEFINED = {
    "FINE": None,  # a fine point: no zone
    **{k.upper(): rd.predefined_zonedata(r) for k, r in rd.PREDEFINED_ZONES.items()},
    **{k.upper(): (v, rd.V_ORI_DEFAULT, 5000.0, 1000.0) for k, v in rd.PREDEFINED_SPEEDS.items()},
    "TOOL0": (True, _IDENTITY, (0.001, (0.0, 0.0, 0.001), (1.0, 0.0, 0.0, 0.0), 0.0, 0.0, 0.0)),
    "WOBJ0": (False, True, "", _IDENTITY, _IDENTITY),
}


class RapidRuntimeError(ValueError):
    def __init__(self, file: str, line: int, message: str):
        self.file, self.line, self.message = file, line, message
        super().__init__(f"{file}:{line}: {message}")


class Stop(Exception):
    """Raised by a callback to stop the program where it is (the operator pressed stop)."""


class _Return(Exception):
    pass


@dataclass(frozen=True)
class MoveEvent:
    instr: str  # "MoveL", "MoveJ" or "MoveAbsJ"
    target: object  # robtarget or jointtarget value (nested tuples)
    speed: tuple
    zone: tuple | None  # None: fine
    tool: tuple
    wobj: tuple | None  # None: MoveAbsJ (no work object)
    file: str
    line: int
    routine: str  # the routine the instruction is written in
    conf: tuple[bool, bool]  # ConfL, ConfJ monitoring on


class Machine:
    """Runs `main` of a program; see the module notes for callbacks and persistence."""

    def __init__(self, program: RapidProgram, pers: dict | None = None, on_move=None,
                 on_assign=None, on_call=None, on_wait=None):
        self.program = program
        self.pers = {} if pers is None else pers  # upper-case name -> value, survives runs
        self.on_move, self.on_assign = on_move, on_assign
        self.on_call, self.on_wait = on_call, on_wait

    # -- data -----------------------------------------------------------------------
    def _load(self, file_key: str) -> None:
        mod = self.program.modules[file_key]
        self.loaded.append(file_key)
        for key, d in mod.decls.items():
            if key in self.storage:
                raise RapidRuntimeError(mod.file, d.line, f"{d.name!r} is already declared in "
                                        "another loaded module")
            if d.storage == "PERS" and key in self.pers:
                value = self.pers[key]
            else:
                value = None if d.value is None else self.eval(d.value, {}, mod.file)
                if d.storage == "PERS":
                    self.pers[key] = value
            self.globals[key], self.storage[key] = value, d.storage

    def _unload(self, file_key: str, file: str, line: int) -> None:
        if file_key not in self.loaded:
            raise RapidRuntimeError(file, line, f"UnLoad of {file_key!r}, which is not loaded")
        self.loaded.remove(file_key)
        for key in self.program.modules[file_key].decls:
            self.globals.pop(key, None)
            self.storage.pop(key, None)

    def routine(self, name: str, file: str, line: int):
        for key in self.loaded:
            r = self.program.modules[key].routines.get(name.upper())
            if r is not None:
                return r, self.program.modules[key].file
        raise RapidRuntimeError(file, line, f"no routine {name!r} in the loaded modules "
                                f"({', '.join(self.loaded)})")

    # -- running --------------------------------------------------------------------
    def run(self, entry: str = "main") -> bool:
        """Run from `entry` with fresh VAR data and the kept PERS; False if a callback stopped it."""
        self.globals, self.storage, self.loaded, self.stack = {}, {}, [], []
        self.conf = [False, False]
        for key in self.program.static:
            self._load(key)
        r, file = self.routine(entry, self.program.source, 1)
        try:
            self._invoke(r, file, (), {}, file, r.line)
        except Stop:
            return False
        return True

    def _invoke(self, r, file: str, args, caller_locals, caller_file, line) -> None:
        positional = [a for a in args if a.name is None]
        if len(positional) != len(r.params) or len(positional) != len(args):
            raise RapidRuntimeError(caller_file, line, f"{r.name} takes {len(r.params)} "
                                    f"argument(s), got {len(args)}")
        local = {p.upper(): self.eval(a.value, caller_locals, caller_file)
                 for (_, p), a in zip(r.params, positional)}
        if self.on_call:
            self.on_call(r.name, caller_file, line)
        self.stack.append(r.name)
        try:
            self.block(r.body, local, file)
        except _Return:
            pass
        finally:
            self.stack.pop()

    def block(self, stmts, local: dict, file: str) -> None:
        """Run statements; an IF runs the one branch whose condition holds (the static
        checks visit every branch, `syntax.statements`)."""
        for s in stmts:
            if isinstance(s, Call):
                self.call(s, local, file)
            elif isinstance(s, If):
                for cond, body in s.branches:
                    if self._bool(self.eval(cond, local, file), file, s.line):
                        self.block(body, local, file)
                        break
                else:
                    self.block(s.orelse, local, file)
            elif isinstance(s, Assign):
                self.assign(s, local, file)
            elif isinstance(s, Flow) and s.keyword == "RETURN":
                raise _Return()
            else:
                raise RapidRuntimeError(file, s.line, f"{s.keyword} outside an error handler")

    def assign(self, s: Assign, local: dict, file: str) -> None:
        key, value = s.name.upper(), self.eval(s.value, local, file)
        if key in local:
            local[key] = value
            return
        if self.storage.get(key) not in ("VAR", "PERS"):
            raise RapidRuntimeError(file, s.line, f"cannot assign {s.name!r}: not a VAR or PERS "
                                    "of the loaded modules")
        self.globals[key] = value
        if self.storage[key] == "PERS":
            self.pers[key] = value
        if self.on_assign:
            self.on_assign(s.name, value, file, s.line)

    def call(self, s: Call, local: dict, file: str) -> None:
        if s.name is None:  # late binding
            name = self.eval(s.late, local, file)
            if not isinstance(name, str):
                raise RapidRuntimeError(file, s.line, "late binding needs a string")
            r, rfile = self.routine(name, file, s.line)
            return self._invoke(r, rfile, s.args, local, file, s.line)
        name = s.name.upper()
        if name in MOVES:
            return self.move(s, local, file)
        if name in ("CONFL", "CONFJ"):
            on = [a.name.upper() for a in s.args if a.name] == ["ON"]
            self.conf[name == "CONFJ"] = on
            return
        if name == "WAITTIME":
            if self.on_wait:
                t = next(a.value for a in s.args if a.name is None)
                self.on_wait(float(self.eval(t, local, file)), file, s.line)
            return
        if name in ("LOAD", "UNLOAD"):
            path = next((self.eval(a.value, local, file) for a in s.args if a.name is None), "")
            extra = next((self.eval(a.value, local, file) for a in s.args
                          if a.name and a.name.upper() == "FILE"), "")
            mod = self.program.module_of_file(str(path) + str(extra))
            if mod is None:
                raise RapidRuntimeError(file, s.line, f"{s.name}: no module file for "
                                        f"{str(path) + str(extra)!r}")
            key = next(k for k, m in self.program.modules.items() if m is mod)
            if name == "UNLOAD":
                return self._unload(key, file, s.line)
            if key in self.loaded:
                raise RapidRuntimeError(file, s.line, f"Load: {key} is already loaded")
            return self._load(key)
        if name in ("TPWRITE", "STOP"):  # after a Stop the operator presses PLAY: it goes on
            return
        r, rfile = self.routine(s.name, file, s.line)
        self._invoke(r, rfile, s.args, local, file, s.line)

    def move(self, s: Call, local: dict, file: str) -> None:
        pos = [a for a in s.args if a.name is None]
        opt = {a.name.upper(): a for a in s.args if a.name is not None}
        if len(pos) != 4 or set(opt) - {"WOBJ"}:
            raise RapidRuntimeError(file, s.line, f"{s.name}: expected ToPoint, Speed, Zone, "
                                    "Tool [\\WObj:=...] (as bristle writes it)")
        target, speed, zone, tool = (self.eval(a.value, local, file) for a in pos)
        wobj = self.eval(opt["WOBJ"].value, local, file) if "WOBJ" in opt else \
            PREDEFINED["WOBJ0"]
        instr = {"MOVEL": "MoveL", "MOVEJ": "MoveJ", "MOVEABSJ": "MoveAbsJ"}[s.name.upper()]
        if self.on_move:
            self.on_move(MoveEvent(instr, target, speed, zone, tool,
                                   None if instr == "MoveAbsJ" else wobj, file, s.line,
                                   self.stack[-1], tuple(self.conf)))

    # -- expressions ----------------------------------------------------------------
    def eval(self, e, local: dict, file: str):
        if isinstance(e, Const):
            return e.value
        if isinstance(e, Name):
            key = e.name.upper()
            for scope in (local, self.globals, PREDEFINED):
                if key in scope:
                    return scope[key]
            raise RapidRuntimeError(file, e.line, f"unknown data {e.name!r}")
        if isinstance(e, Agg):
            return tuple(self.eval(x, local, file) for x in e.items)
        if isinstance(e, Unary):
            v = self.eval(e.operand, local, file)
            return (not v) if e.op == "NOT" else -v
        if isinstance(e, Binary):
            a, b = self.eval(e.left, local, file), self.eval(e.right, local, file)
            return _BINARY[e.op](a, b)
        if isinstance(e, Func) and e.name.upper() == "OFFS" and len(e.args) == 4:
            p, *d = (self.eval(x, local, file) for x in e.args)
            (x, y, z), *rest = p
            return ((x + d[0], y + d[1], z + d[2]), *rest)
        line = getattr(e, "line", 0)
        raise RapidRuntimeError(file, line, f"cannot evaluate {e!r} (outside bristle's subset)")

    @staticmethod
    def _bool(v, file: str, line: int) -> bool:
        if not isinstance(v, bool):
            raise RapidRuntimeError(file, line, "IF needs a bool condition")
        return v


_BINARY = {"+": lambda a, b: a + b, "-": lambda a, b: a - b, "*": lambda a, b: a * b,
           "/": lambda a, b: a / b, "=": lambda a, b: a == b, "<>": lambda a, b: a != b,
           "<": lambda a, b: a < b, ">": lambda a, b: a > b, "<=": lambda a, b: a <= b,
           ">=": lambda a, b: a >= b, "AND": lambda a, b: a and b, "OR": lambda a, b: a or b,
           "XOR": lambda a, b: a != b, "DIV": lambda a, b: float(int(a) // int(b)),
           "MOD": lambda a, b: float(int(a) % int(b))}
