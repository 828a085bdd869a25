"""Option spellings: the names every command shares, and the old ones still accepted.

The options are named as the API's fields, with the unit in the name, in every command
(``submit`` included): ``--torque-knm``/``--torque-nm``, ``--wob-kn``/``--wob-n``,
``--speed-rpm``/``--speed-rad-s``; ``--string NAME|JSON`` and ``--formation NAME|JSON`` (a
preset's name or the API's object); ``--wob-schedule T:V,...|JSON``. Grids are ``A,B,C``
or ``START:STOP:STEP`` wherever a grid is taken.

The old spellings below still work, each with a warning naming the new one and the unit it
is read in: the old unit of that command, so no script changes meaning (a short
``--torque`` was kN m in ``optimise`` and N m in ``simulate``; that is why it goes).
To rename an option: its new name in the command's parser, the old one here.
"""

from __future__ import annotations

import sys
from collections.abc import Sequence

UNITS_HELP = (
    "Units: every quantity option names its unit, the same in every command: --torque-knm or"
    " --torque-nm, --wob-kn or --wob-n, --speed-rpm or --speed-rad-s; grids are A,B,C or"
    " START:STOP:STEP. --string and --formation take a preset's name or the API's JSON"
    " object. Text output is in kN m, kN, r/min and m/h; --json is SI. The old short --torque,"
    " --wob and --speed still work with a warning naming the option they stand for."
)

# command -> old spelling -> its new spelling (same meaning, same unit)
_CASE = {
    "--torque": "--torque-nm",
    "--wob": "--wob-n",
    "--speed": "--speed-rad-s",
    "--preset": "--string",
    "--string-json": "--string",
    "--formation-json": "--formation",
    "--stall-torque": "--stall-torque-nm",
    "--no-load-speed": "--no-load-speed-rad-s",
    "--torque-limit": "--torque-limit-nm",
    "--torque-lower-limit": "--torque-lower-limit-nm",
    "--model-json": "--model",
}
RENAMED: dict[str, dict[str, str]] = {
    "simulate": _CASE,
    "calibrate": _CASE,
    "optimise": {
        "--torque": "--torque-knm",
        "--wob": "--wob-kn",
        "--speed": "--speed-rad-s",
        "--preset": "--string",
        "--max-torque": "--max-torque-knm",
        "--min-wob": "--min-wob-kn",
        "--max-wob": "--max-wob-kn",
        "--max-bit-speed": "--max-bit-speed-rad-s",
        "--model-json": "--model",
    },
    "estimate": {"--model-json": "--model"},
    "case-study": {"--preset": "--string"},
    "submit": {
        "--torque": "--torque-nm",
        "--wob": "--wob-n",
        "--speed": "--speed-rad-s",
        "--wob-schedule-json": "--wob-schedule",
    },
}

UNITS = {"-knm": "kN m", "-nm": "N m", "-kn": "kN", "-n": "N", "-rad-s": "rad/s", "-rpm": "r/min"}


class SpellingClash(Exception):
    """An old and a new spelling (or two old ones) of one option, both given."""


def _unit(new: str) -> str:
    for suffix, unit in sorted(UNITS.items(), key=lambda kv: -len(kv[0])):
        if new.endswith(suffix):
            return f" (read in {unit})"
    return ""


def respell(argv: Sequence[str]) -> list[str]:
    """``argv`` with every old spelling of its command replaced by the new one, a warning on
    stderr for each."""
    args = list(argv)
    command = next((a for a in args if not a.startswith("-")), None)
    table = RENAMED.get(command or "", {})
    if not table:
        return args
    out: list[str] = []
    given: dict[str, str] = {}  # new spelling -> the option that gave it
    for i, a in enumerate(args):
        if a == "--":  # what follows is not an option
            return out + args[i:]
        name, eq, value = a.partition("=")
        new = table.get(name) if a.startswith("--") else None
        target = new or name
        if a.startswith("--") and (new is not None or name in table.values()):
            if target in given and given[target] != name:
                raise SpellingClash(f"{given[target]} and {name} both give {target}: give it once")
            given[target] = name
        if new is None:
            out.append(a)
            continue
        print(f"stickslip {command}: warning: {name} is deprecated; write {new}{_unit(new)}",
              file=sys.stderr)  # fmt: skip
        out.append(f"{new}{eq}{value}")
    return out
