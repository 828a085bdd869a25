"""The ``stickslip`` command. Each module of this package adds its subcommands.

Commands that talk to the physics only (``simulate``, ``optimise``, ``case-study``) and
commands of the service (``serve``, ``migrate``, ``submit``, ``recommend``) share one
entry point; every module registers itself in :data:`COMMAND_MODULES`.
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys
from collections.abc import Sequence
from typing import Any

from pydantic import ValidationError

from simcore.errors import ParameterError
from simcore.solvers.kernel import refresh_cache

# Modules that define ``register(subparsers)``; each subparser sets ``func(args) -> int``.
COMMAND_MODULES = (
    "service.cli.simulate_cmd",
    "service.cli.optimise_cmd",
    "service.cli.measure_cmd",
    "service.cli.calibrate_cmd",
    "service.cli.estimate_cmd",
    "service.cli.server_cmd",
)

EXIT_BAD_INPUT = 2
EXIT_INTERNAL = 70  # sysexits' EX_SOFTWARE


class CliError(Exception):
    """A usage error the command reports with exit status 2."""


def describe(errors: Sequence[Any], root: object) -> list[str]:
    from ..schemas.inputs import describe as _describe

    return _describe(errors, root)


SIMULATING = frozenset({"simulate", "optimise", "case-study", "calibrate"})


def kernel_cached() -> bool:
    """Whether numba's on-disk cache holds the compiled kernel (else the first run compiles
    it, a wait worth a line). With ``NUMBA_CACHE_DIR`` set the caller owns the cache: True."""
    if os.environ.get("NUMBA_CACHE_DIR"):
        return True
    from simcore.solvers.kernel._cache import HERE

    return any((HERE / "__pycache__").glob("hybrid.*.nbi"))


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="stickslip", description="Drill-string stick-slip simulation"
    )
    sub = parser.add_subparsers(dest="command", required=True)
    for name in COMMAND_MODULES:
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError as exc:
            if exc.name == name:
                continue
            raise
        module.register(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    from .spellings import SpellingClash, respell

    parser = build_parser()
    try:
        spelled = respell(sys.argv[1:] if argv is None else argv)
    except SpellingClash as exc:
        parser.error(str(exc))  # argparse's own way: usage, one line, exit 2
    args = parser.parse_args(spelled)
    refresh_cache()  # the CLI is an edge of the program: an edited kernel drops numba's cache
    if args.command in SIMULATING and not kernel_cached():
        print("stickslip: compiling the simulation kernel on first use (about 30 s, once per"
              " install)", file=sys.stderr)  # fmt: skip
    try:
        return int(args.func(args))
    except (ParameterError, CliError) as exc:
        print(f"stickslip {args.command}: error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except ValidationError as exc:  # a schema of service.schemas, used outside inputs.read
        print(f"stickslip {args.command}: error: {'; '.join(describe(exc.errors(), None))}",
              file=sys.stderr)  # fmt: skip
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        print(f"stickslip {args.command}: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # the reader went away (`| head`): nothing more to say
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 1
    except OSError as exc:  # a file that is not there, a folder not writable, a full disk
        where = f"{exc.filename}: " if exc.filename else ""
        print(f"stickslip {args.command}: error: {where}{exc.strerror or exc}", file=sys.stderr)
        return 1
    except Exception as exc:  # the last line: a bug is one line naming it, not a traceback
        if os.environ.get("STICKSLIP_TRACEBACK"):
            raise
        text = str(exc).splitlines()[0] if str(exc) else ""
        print(f"stickslip {args.command}: internal error ({type(exc).__name__}: {text}); this is"
              " a bug, please report it with the command (STICKSLIP_TRACEBACK=1 shows where)",
              file=sys.stderr)  # fmt: skip
        return EXIT_INTERNAL


if __name__ == "__main__":
    sys.exit(main())
