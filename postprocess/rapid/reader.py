"""A reader for RAPID as bristle writes it: modules, declarations, routines, statements.

The subset: `MODULE`/`ENDMODULE`; `CONST`/`PERS`/`VAR` declarations; `PROC name(params)`
... [`ERROR` ...] `ENDPROC`; statements: assignments, `IF ... THEN ... [ELSEIF | ELSE] ...
ENDIF` and the compact `IF cond statement;`, procedure calls with positional and optional
(`\\Name[:=value]`) arguments (Move instructions, Load/UnLoad, ConfL, user routines), late
binding `%expr%`, `RETURN`, `TRYNEXT`; expressions with aggregates `[...]`, function calls
such as `Offs(p, dx, dy, dz)`, comparisons, AND/OR/NOT, + - * /. Keywords are case-
insensitive; numbers are rounded to float32 as the controller stores them. Every error
names the file and the line (`RapidSyntaxError`). Anything outside the subset is an error,
not a guess: the verifier must never approve what it did not understand.
"""

from __future__ import annotations

import json
import re
from array import array
from pathlib import Path
from typing import NamedTuple

import numpy as np

from postprocess.rapid.syntax import (Agg, Arg, Assign, Binary, Call, Const, Decl, Flow, Func, If,
                                   Module, Name, Routine, Unary)
from postprocess.rapid.symbols import MAX_IDENTIFIER

_TOKEN = re.compile(r"""
    (?P<ws>[ \t\r\f]+) | (?P<nl>\n) | (?P<comment>![^\n]*)
  | (?P<agg>\[[-+0-9.eE,\[\] ]*\])
  | (?P<num>(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)
  | (?P<str>"(?:[^"\n]|"")*")
  | (?P<name>[A-Za-z][A-Za-z0-9_]*)
  | (?P<op>:=|<>|<=|>=|[\\,;()\[\]{}<>=+\-*/%:])
  | (?P<bad>.)
""", re.VERBOSE | re.DOTALL)
#: Tokens that end an operand: an expression made of one token ends before them.
_AFTER_OPERAND = {",", ";", ")", "]", "\\"}
_END_OF_BLOCK = {"ENDPROC", "ENDIF", "ELSE", "ELSEIF", "ERROR", "ENDMODULE", "PROC"}


class RapidSyntaxError(ValueError):
    def __init__(self, file: str, line: int, message: str):
        self.file, self.line, self.message = file, line, message
        super().__init__(f"{file}:{line}: {message}")


class Token(NamedTuple):
    """One token (a named tuple: a program has hundreds of thousands)."""

    kind: str  # num, str, name, op, agg, end
    text: str
    line: int
    value: object = None


def _float32(x: float) -> float:
    return float(np.float32(x))


def _tuples(v):
    """Nested lists of numbers -> nested tuples of float32 values (a list of plain numbers
    in one conversion: array('f') rounds as np.float32 does)."""
    if not isinstance(v, list):
        return _float32(v)
    if not any(isinstance(x, list) for x in v):
        try:
            return tuple(array("f", v).tolist())
        except OverflowError:  # beyond float32: np.float32 makes it inf, as before
            pass
    return tuple(_tuples(x) for x in v)


def tokenize(text: str, file: str) -> list[Token]:
    tokens: list[Token] = []
    line = _scan(text, file, 1, tokens)
    tokens.append(Token("end", "end of file", line))
    return tokens


def _scan(text: str, file: str, line: int, tokens: list[Token]) -> int:
    """Append the tokens of `text` (starting at `line`); the line it ends on. Tokens are
    made with tuple.__new__, which skips the named tuple's Python-level constructor (a
    program has hundreds of thousands of them: that constructor was a fifth of reading)."""
    append, new = tokens.append, tuple.__new__
    for m in _TOKEN.finditer(text):
        kind = m.lastgroup
        if kind == "ws" or kind == "comment":
            continue
        s = m.group()
        if kind == "nl":
            line += 1
        elif kind == "op":
            append(new(Token, ("op", s, line, None)))
        elif kind == "name":
            if len(s) > MAX_IDENTIFIER:
                raise RapidSyntaxError(file, line, f"identifier {s!r} has {len(s)} characters "
                                       f"(RAPID allows at most {MAX_IDENTIFIER})")
            append(new(Token, ("name", s, line, None)))
        elif kind == "agg":
            try:
                append(new(Token, ("agg", s, line, _tuples(json.loads(s)))))
            except ValueError:  # not plain JSON numbers (e.g. "1."): tokenise it piece by piece
                append(Token("op", "[", line))
                _scan(s[1:], file, line, tokens)  # an aggregate holds no line break
        elif kind == "num":
            append(new(Token, ("num", s, line, _float32(float(s)))))
        elif kind == "str":
            append(new(Token, ("str", s, line, s[1:-1].replace('""', '"'))))
        else:
            raise RapidSyntaxError(file, line, f"unexpected character {s!r}")
    return line


class _Parser:
    def __init__(self, tokens: list[Token], file: str):
        self.toks, self.i, self.file = tokens, 0, file

    # -- token helpers -------------------------------------------------------------
    @property
    def tok(self) -> Token:
        return self.toks[self.i]

    def error(self, message: str, line: int | None = None):
        raise RapidSyntaxError(self.file, self.tok.line if line is None else line, message)

    def is_kw(self, *words: str) -> bool:
        t = self.toks[self.i]
        return t.kind == "name" and t.text.upper() in words

    def is_op(self, *ops: str) -> bool:
        t = self.toks[self.i]
        return t.kind == "op" and t.text in ops

    def take(self) -> Token:
        t = self.toks[self.i]
        self.i += 1
        return t

    def expect_op(self, op: str) -> Token:
        if not self.is_op(op):
            self.error(f"expected {op!r}, found {self.tok.text!r}")
        return self.take()

    def expect_kw(self, word: str) -> Token:
        if not self.is_kw(word):
            self.error(f"expected {word}, found {self.tok.text!r}")
        return self.take()

    def name(self, what: str) -> str:
        if self.tok.kind != "name":
            self.error(f"expected {what}, found {self.tok.text!r}")
        return self.take().text

    # -- module --------------------------------------------------------------------
    def module(self) -> Module:
        self.expect_kw("MODULE")
        mod = Module(self.name("a module name"), self.file)
        if self.is_op("("):  # attributes such as (SYSMODULE, NOVIEW)
            while not self.is_op(")"):
                self.take()
            self.take()
        while not self.is_kw("ENDMODULE"):
            if self.tok.kind == "end":
                self.error(f"MODULE {mod.name} has no ENDMODULE")
            if self.is_kw("LOCAL"):
                self.take()
            if self.is_kw("CONST", "PERS", "VAR"):
                decl = self.declaration()
                self._unique(mod, decl.name, decl.line)
                mod.decls[decl.name.upper()] = decl
            elif self.is_kw("PROC"):
                r = self.routine(mod.name)
                self._unique(mod, r.name, r.line)
                mod.routines[r.name.upper()] = r
            else:
                self.error(f"expected a declaration or PROC in MODULE {mod.name}, found "
                           f"{self.tok.text!r}")
        end = self.take()
        if self.tok.kind != "end":
            self.error("text after ENDMODULE")
        mod.lines = end.line
        return mod

    def _unique(self, mod: Module, name: str, line: int) -> None:
        if name.upper() in mod.decls or name.upper() in mod.routines:
            self.error(f"{name!r} is declared twice in MODULE {mod.name}", line)

    def declaration(self) -> Decl:
        storage, line = self.take().text.upper(), self.tok.line
        typ = self.name("a data type")
        name = self.name("a data name")
        value = None
        if self.is_op(":="):
            self.take()
            value = self.expr()
        self.expect_op(";")
        return Decl(storage, typ.lower(), name, value, line)

    def routine(self, module: str) -> Routine:
        line = self.take().line
        name = self.name("a routine name")
        self.expect_op("(")
        params = []
        while not self.is_op(")"):
            if params:
                self.expect_op(",")
            params.append((self.name("a parameter type").lower(), self.name("a parameter name")))
        self.take()
        body = self.block(f"PROC {name} (line {line})", ("ENDPROC", "ERROR"))
        error = ()
        if self.is_kw("ERROR"):
            self.take()
            error = self.block(f"PROC {name} (line {line})", ("ENDPROC",))
        self.expect_kw("ENDPROC")
        return Routine(name, tuple(params), body, error, line, module)

    def block(self, owner: str, ends: tuple[str, ...]) -> tuple:
        out = []
        while not self.is_kw(*ends):
            if self.tok.kind == "end" or self.is_kw(*(_END_OF_BLOCK - set(ends))):
                closer = "ENDPROC" if owner.startswith("PROC") else ends[-1]
                self.error(f"{owner} has no {closer} before {self.tok.text!r}")
            out.append(self.statement())
        return tuple(out)

    # -- statements ----------------------------------------------------------------
    def statement(self):
        t = self.tok
        if self.is_kw("IF"):
            return self.if_statement()
        if self.is_kw("RETURN", "TRYNEXT", "RETRY", "RAISE"):
            self.take()
            self.expect_op(";")
            return Flow(t.line, t.text.upper())
        if self.is_op("%"):
            self.take()
            late = self.expr()
            self.expect_op("%")
            return Call(t.line, None, self.arguments(), late)
        if t.kind != "name":
            self.error(f"expected a statement, found {t.text!r}")
        self.take()
        if self.is_op(":="):
            self.take()
            value = self.expr()
            self.expect_op(";")
            return Assign(t.line, t.text, value)
        return Call(t.line, t.text, self.arguments())

    def if_statement(self) -> If:
        line = self.take().line
        cond = self.expr()
        if not self.is_kw("THEN"):  # compact IF: one statement, no ENDIF
            return If(line, ((cond, (self.statement(),)),), ())
        self.take()
        branches, orelse = [], ()
        owner = f"IF (line {line})"
        branches.append((cond, self.block(owner, ("ELSEIF", "ELSE", "ENDIF"))))
        while self.is_kw("ELSEIF"):
            self.take()
            c = self.expr()
            self.expect_kw("THEN")
            branches.append((c, self.block(owner, ("ELSEIF", "ELSE", "ENDIF"))))
        if self.is_kw("ELSE"):
            self.take()
            orelse = self.block(owner, ("ENDIF",))
        self.expect_kw("ENDIF")
        return If(line, tuple(branches), orelse)

    def arguments(self) -> tuple[Arg, ...]:
        args = []
        while not self.is_op(";"):
            if self.tok.kind == "end":
                self.error("expected ';'")
            if args and self.is_op(","):
                self.take()
            elif args and not self.is_op("\\"):
                self.error(f"expected ',' or ';', found {self.tok.text!r}")
            if self.is_op("\\"):
                self.take()
                name = self.name("an optional argument name")
                value = None
                if self.is_op(":="):
                    self.take()
                    value = self.expr()
                args.append(Arg(name, value))
            else:
                args.append(Arg(None, self.expr()))
        self.take()
        return tuple(args)

    # -- expressions ---------------------------------------------------------------
    _LEVELS = (("OR", "XOR"), ("AND",), ("=", "<>", "<", ">", "<=", ">="), ("+", "-"),
               ("*", "/", "DIV", "MOD"))

    def expr(self, level: int = 0):
        t = self.toks[self.i]
        if level == 0 and t.kind not in ("op", "end") and \
                self.toks[self.i + 1].text in _AFTER_OPERAND:
            # a lone operand (most arguments): no operator levels to descend
            if t.kind in ("num", "str", "agg"):
                self.i += 1
                return Const(t.value)
            if t.kind == "name" and t.text.upper() not in ("TRUE", "FALSE", "NOT"):
                self.i += 1
                return Name(t.text, t.line)
        if level == len(self._LEVELS):
            return self.unary()
        if level == 2 and self.is_kw("NOT"):
            self.take()
            return Unary("NOT", self.expr(level))
        left = self.expr(level + 1)
        ops = self._LEVELS[level]
        while (self.tok.kind in ("op", "name")) and self.tok.text.upper() in ops:
            op = self.take().text.upper()
            left = Binary(op, left, self.expr(level + 1))
        return left

    def unary(self):
        if self.is_op("-"):
            self.take()
            inner = self.unary()
            return Const(-inner.value) if isinstance(inner, Const) and isinstance(
                inner.value, float) else Unary("-", inner)
        return self.primary()

    def primary(self):
        t = self.take()
        if t.kind in ("num", "str", "agg"):
            return Const(t.value)
        if t.kind == "name" and t.text.upper() in ("TRUE", "FALSE"):
            return Const(t.text.upper() == "TRUE")
        if t.kind == "name":
            if self.is_op("("):
                self.take()
                args = []
                while not self.is_op(")"):
                    if args:
                        self.expect_op(",")
                    args.append(self.expr())
                self.take()
                return Func(t.text, tuple(args), t.line)
            return Name(t.text, t.line)
        if t.text == "[":
            items = [self.expr()]
            while self.is_op(","):
                self.take()
                items.append(self.expr())
            self.expect_op("]")
            if all(isinstance(x, Const) for x in items):
                return Const(tuple(x.value for x in items))
            return Agg(tuple(items))
        if t.text == "(":
            inner = self.expr()
            self.expect_op(")")
            return inner
        self.i -= 1
        self.error(f"expected an expression, found {t.text!r}")


def parse_module(text: str, file: str) -> Module:
    return _Parser(tokenize(text, file), file).module()


def read_module(path: str | Path) -> Module:
    path = Path(path)
    data = path.read_bytes()
    text = data.decode("utf-8") if path.suffix.lower() == ".modx" else data.decode("latin-1")
    return parse_module(text, str(path))


def parse_literal(text: str, file: str = "<literal>"):
    """The value of one constant RAPID expression (a data literal), e.g. a robtarget."""
    p = _Parser(tokenize(text, file), file)
    e = p.expr()
    if p.tok.kind != "end" or not isinstance(e, Const):
        p.error("expected one constant expression")
    return e.value
