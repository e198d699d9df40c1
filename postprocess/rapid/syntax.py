"""The syntax tree of a RAPID program as `postprocess.rapid.reader` reads it.

Frozen nodes; statements carry their source line so every later error (the interpreter's,
the verifier's) can name it. Constant sub-expressions, notably whole data literals such as
robtargets, are folded into `Const` values (nested tuples of float32-rounded floats, bools
and strings) by the parser.
"""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True)
class Const:
    value: object  # float, bool, str or nested tuples of them


@dataclass(frozen=True)
class Name:
    name: str
    line: int


@dataclass(frozen=True)
class Agg:
    items: tuple


@dataclass(frozen=True)
class Func:
    name: str
    args: tuple
    line: int


@dataclass(frozen=True)
class Unary:
    op: str  # "-" or "NOT"
    operand: object


@dataclass(frozen=True)
class Binary:
    op: str
    left: object
    right: object


@dataclass(frozen=True)
class Arg:
    """A call argument: positional (name None) or optional `\\name[:=value]`."""
    name: str | None
    value: object = None


@dataclass(frozen=True)
class Call:
    line: int
    name: str | None  # the routine or instruction; None for late binding
    args: tuple[Arg, ...]
    late: object = None  # the expression of %expr%


@dataclass(frozen=True)
class Assign:
    line: int
    name: str
    value: object


@dataclass(frozen=True)
class If:
    line: int
    branches: tuple  # ((condition, body), ...)
    orelse: tuple


def statements(block):
    """Every statement of a block, those in IF branches included, in text order: for
    checks of what a routine says (the interpreter runs only the branch it takes)."""
    for s in block:
        yield s
        if isinstance(s, If):
            for _, body in s.branches:
                yield from statements(body)
            yield from statements(s.orelse)


@dataclass(frozen=True)
class Flow:
    line: int
    keyword: str  # RETURN, TRYNEXT, RETRY, RAISE


@dataclass(frozen=True)
class Decl:
    storage: str  # CONST, PERS, VAR
    type: str
    name: str
    value: object
    line: int


@dataclass(frozen=True)
class Routine:
    name: str
    params: tuple[tuple[str, str], ...]  # (type, name)
    body: tuple
    error: tuple
    line: int
    module: str


@dataclass
class Module:
    name: str
    file: str
    decls: dict[str, Decl] = field(default_factory=dict)  # by upper-case name
    routines: dict[str, Routine] = field(default_factory=dict)
    lines: int = 0
