"""A RAPID program on disk: its program file, its modules, and those it loads at run time.

A program is given by its .pgf file (the modules the controller loads with it) or by its
main module alone; every `Load ... \\File:="<name>"` with a literal file name adds that
module, looked up by file name in the same folder (as the writer lays them out).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from postprocess.rapid.syntax import Call, Const, Module, statements
from postprocess.rapid.reader import RapidSyntaxError, read_module


@dataclass(frozen=True)
class RapidProgram:
    """The modules of a program: those the program file loads (`static`, main among them)
    and those loaded at run time (`Load \\Dynamic`), each by its file name (lower case)."""

    modules: dict[str, Module]  # file name (lower case) -> module
    static: tuple[str, ...]  # file names loaded with the program
    source: str  # the path given to read_program

    def module_of_file(self, file: str) -> Module | None:
        return self.modules.get(Path(file.replace("\\", "/")).name.lower())


def _pgf_modules(path: Path) -> list[str]:
    import xml.etree.ElementTree as ET
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as exc:
        raise RapidSyntaxError(str(path), exc.position[0], f"not a program file: {exc}") from None
    names = [m.text.strip() for m in root.iter("Module") if m.text and m.text.strip()]
    if root.tag != "Program" or not names:
        raise RapidSyntaxError(str(path), 1, "a .pgf program file must be <Program> with at "
                               "least one <Module>")
    return names


def _loaded_files(module: Module):
    """(line, file name) of every `Load ... \\File:="<literal>"` in a module."""
    for r in module.routines.values():
        for s in statements(r.body):
            if isinstance(s, Call) and s.name and s.name.upper() == "LOAD":
                for a in s.args:
                    if a.name and a.name.upper() == "FILE" and isinstance(a.value, Const):
                        yield s.line, str(a.value.value)


def read_program(path: str | Path) -> RapidProgram:
    """A program from its .pgf file or its main module (.mod / .modx), with every module it
    loads at run time (looked up by file name next to it)."""
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no such program file")
    folder = path.parent
    static = _pgf_modules(path) if path.suffix.lower() == ".pgf" else [path.name]
    modules: dict[str, Module] = {}
    todo = [(name, str(path), 1) for name in static]
    while todo:
        name, referrer, line = todo.pop()
        key = Path(name).name.lower()
        if key in modules:
            continue
        file = folder / Path(name).name
        if not file.is_file():
            raise RapidSyntaxError(referrer, line, f"module file {name!r} not found in {folder}")
        mod = read_module(file)
        modules[key] = mod
        todo += [(f, mod.file, ln) for ln, f in _loaded_files(mod)]
    return RapidProgram(modules, tuple(Path(n).name.lower() for n in static), str(path))
