"""The `bristle` command: one entry point, one module per subcommand group.

Each command module exposes `register(subparsers)`, which adds its subparser(s) and sets
`func` (a callable taking the parsed args and returning an exit status). Modules are
imported here, but a module must import heavy or optional dependencies (torch, pydrake)
inside its command functions so that `bristle --help` stays fast and the planner commands
work without torch.
"""

from __future__ import annotations

import argparse
import importlib
import sys

from bristle import __version__
from common.errors import UserError

#: The optional `learn` extra's modules and their packages: a command that misses one says
#: how to add it.
_LEARN_MODULES = {"torch": "torch", "sklearn": "scikit-learn"}

#: Command modules, in the order their commands appear in `bristle --help`.
COMMAND_MODULES = [
    "bristle.cli.plan_cmd",
    "bristle.cli.paint_cmd",
    "bristle.cli.motion_cmd",
    "bristle.cli.verify_cmd",
    "bristle.cli.cell_cmd",
    "bristle.cli.render_cmd",
    "bristle.cli.strokes_cmd",
    "bristle.cli.mocap_cmd",
    "bristle.cli.replay_cmd",
    "bristle.cli.vae_cmd",
    "bristle.cli.motion_model_cmd",
]


class CommandError(UserError):
    """A command-line usage problem (flags that do not go together): printed like any
    UserError."""


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="bristle",
        description="Brush strokes in, verified ABB RAPID painting programs out.",
    )
    parser.add_argument("--version", action="version", version=f"bristle {__version__}")
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in COMMAND_MODULES:
        importlib.import_module(name).register(subparsers)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not hasattr(args, "func"):
        parser.print_help()
        return 2
    try:
        return int(args.func(args) or 0)
    except BrokenPipeError:  # output piped into `head` and the like
        sys.stderr.close()
        return 0
    except ImportError as exc:
        missing = (exc.name or "").split(".")[0]
        if missing not in _LEARN_MODULES:
            raise
        print(f"bristle: error: `bristle {args.command}` needs {_LEARN_MODULES[missing]}, "
              "which is not installed: pip install -e '.[learn]'", file=sys.stderr)
        return 1
    except UserError as exc:  # bad input or an impossible job: the message says which
        print(f"bristle: error: {exc}", file=sys.stderr)
        return exc.status
    except FileNotFoundError as exc:
        print(f"bristle: error: {exc}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
