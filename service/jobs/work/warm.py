"""A worker's first job pays for its imports, the compiled kernel's cache and the archive
writer's first call (measured at 2 to 4 s a worker under load, against ~30 ms for a cell of
the paper's case at 10 Hz after that); :func:`warm_up` pays it at the server's start instead.
"""

from __future__ import annotations

import dataclasses
import importlib
import os
import pkgutil
from pathlib import Path

# long enough to reach the sampled loop and to build an archive of every channel
WARM_UP_DURATION_S = 1.0
WARM_UP_HZ = 10.0


def warm_up() -> int:
    """Import what a task needs, run one short simulation and archive it; the process id."""
    from simcore import OutputOptions, simulate
    from simcore.spec.presets import case_study

    from .outcomes import archive_bytes

    # every module of the worker side: each kind's task body brings its own imports
    for module in pkgutil.iter_modules([str(Path(__file__).parent)]):
        importlib.import_module(f"{__package__}.{module.name}")

    case = case_study()[0].template
    short = dataclasses.replace(case, duration_s=WARM_UP_DURATION_S)
    result = simulate(short, output=OutputOptions(sample_hz=WARM_UP_HZ))
    archive_bytes(result, "warm-up", 0)
    return os.getpid()
