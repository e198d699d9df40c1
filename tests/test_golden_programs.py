"""The RAPID programs of the README's examples, byte for byte against golden copies.

tests/golden/<example>/ holds every file `bristle plan examples/<example>` wrote (CRLF,
ISO-8859-1), less the header's `! Generated:` line. Any change to them changes what the robot
does: review the diff as safety-critical, then regenerate deliberately with
BRISTLE_REGEN_GOLDEN=1.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

import bristle

REPO = Path(__file__).resolve().parents[1]
GOLDEN = Path(__file__).parent / "golden"


def canonical(data: bytes) -> bytes:
    """A written RAPID file without its generation time."""
    return b"\r\n".join(line for line in data.split(b"\r\n")
                        if not line.strip().startswith(b"! Generated:"))


@pytest.mark.parametrize("example", ["house.json", "portrait_250.csv"])
def test_the_rapid_program_of_an_example_is_what_it_was(example, tmp_path, monkeypatch, scene):
    monkeypatch.chdir(REPO)  # the program names its stroke file as given: examples/...
    plan = bristle.make_plan(f"examples/{example}")
    program = bristle.plan_motion(plan, scene=scene, options=bristle.JobOptions(workers=1))
    paths = bristle.post(program, tmp_path, verify=False).paths
    golden = GOLDEN / Path(example).stem
    if os.environ.get("BRISTLE_REGEN_GOLDEN"):
        golden.mkdir(parents=True, exist_ok=True)
        for old in golden.iterdir():
            old.unlink()
        for path in paths:
            (golden / path.name).write_bytes(canonical(path.read_bytes()))
    assert sorted(p.name for p in paths) == sorted(p.name for p in golden.iterdir())
    for path in paths:
        assert canonical(path.read_bytes()) == (golden / path.name).read_bytes(), (
            f"{path.name} of {example} changed: review the diff, then regenerate")
