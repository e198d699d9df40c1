"""RAPID modules on disk: encoding, line endings, the program file, atomic writes.

IRC5 (RobotWare 6): `<name>.mod` modules in ISO-8859-1 and a `<name>.pgf` program file
that lists the main module only (the parts are loaded at run time from `sPartDir`).
OmniCore (RobotWare 7): the same layout with `.modx` modules in UTF-8. Lines end in CRLF.
Characters the encoding cannot hold (only comments may have them: the preflight keeps code
ASCII) become '?'. Each file is written atomically; part modules of an earlier, longer
program with the same name are removed so a stale part can never be copied to the robot.
"""

from __future__ import annotations

import re
from pathlib import Path

from common import atomic
from postprocess.rapid.layout import RapidModule
from postprocess.rapid.writer import RapidOptions

ENCODINGS = {"irc5": "iso-8859-1", "omnicore": "utf-8"}


def module_bytes(module: RapidModule, controller: str) -> bytes:
    text = "\r\n".join(module.lines) + "\r\n"
    return text.encode(ENCODINGS[controller], errors="replace")


def pgf_bytes(main: RapidModule, options: RapidOptions) -> bytes:
    encoding = ENCODINGS[options.controller].upper()
    lines = [f'<?xml version="1.0" encoding="{encoding}" ?>', "<Program>",
             f"  <Module>{main.name}{options.extension}</Module>", "</Program>"]
    return ("\r\n".join(lines) + "\r\n").encode(ENCODINGS[options.controller])


def write_program(modules: list[RapidModule], out_dir: str | Path,
                  options: RapidOptions = RapidOptions()) -> list[Path]:
    """Write the program file and every module into `out_dir`; the paths, program file first."""
    out = Path(out_dir)
    main = next(m for m in modules if m.role == "main")
    paths = [out / f"{options.name}.pgf"]
    atomic.write_bytes(paths[0], pgf_bytes(main, options))
    for m in modules:
        path = out / f"{m.name}{options.extension}"
        atomic.write_bytes(path, module_bytes(m, options.controller))
        paths.append(path)
    stale = re.compile(rf"{re.escape(options.name)}_P\d+{re.escape(options.extension)}\Z",
                       re.IGNORECASE)
    keep = {p.name for p in paths}
    for old in out.iterdir():
        if stale.match(old.name) and old.name not in keep:
            old.unlink()
    return paths
