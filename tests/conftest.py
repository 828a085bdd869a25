"""Shared fixtures: the integrators available, and the paper's cases."""

from __future__ import annotations

import os
import shutil
import tempfile

import pytest

from simcore.solvers.kernel import refresh_cache

refresh_cache()  # the test session is an edge: an edited kernel source drops numba's cache

_OWN_TMP = pytest.StashKey[str]()


def _kernel_cache_empty() -> bool:
    from simcore.solvers.kernel._cache import HERE

    return not os.environ.get("NUMBA_CACHE_DIR") and not any((HERE / "__pycache__").glob("*.nbi"))


def pytest_configure(config: pytest.Config) -> None:
    """Under pytest-xdist (``make test`` runs two workers) each worker gets a temporary folder
    of its own, for itself and the processes it starts: the upload tests compare the
    reader's folders in the temporary folder before and after, and the other worker's
    uploads must not show up there.

    With an empty kernel cache (a fresh clone, or an edited kernel: ``refresh_cache`` above
    dropped it), the controller compiles the kernel a pool worker warms up with once, before
    the workers start: else every process of the first minute (both workers, each server's
    pool workers) compiled the same functions side by side, ~37 s of CPU each."""
    worker = os.environ.get("PYTEST_XDIST_WORKER")
    if not worker:
        if config.getoption("numprocesses", None) and _kernel_cache_empty():
            from service.jobs.work.warm import warm_up

            warm_up()
        return
    own = tempfile.mkdtemp(prefix=f"stickslip-tests-{worker}-")
    config.stash[_OWN_TMP] = own
    os.environ["TMPDIR"] = own
    tempfile.tempdir = None  # gettempdir() reads TMPDIR again


def pytest_unconfigure(config: pytest.Config) -> None:
    own = config.stash.get(_OWN_TMP, None)
    if own:
        shutil.rmtree(own, ignore_errors=True)


# The files that take longest (durations of a full run: the real viewer about a quarter of
# the suite's time, then the browser and process-killing end-to-end tests), run first. Under
# ``make test``'s two workers, a file goes whole to one worker in collection order, so a long
# file collected last would leave the other worker idle at the end: longest first packs them.
SLOW_FIRST = (
    "tests/service/archive/test_archive_viewer.py",
    "tests/service/test_api_friction_curve.py",
    "tests/e2e/",
)


def _slow_rank(item: pytest.Item) -> int:
    path = item.path.as_posix()
    return next((i for i, p in enumerate(SLOW_FIRST) if f"/{p}" in f"/{path}"), len(SLOW_FIRST))


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    items.sort(key=_slow_rank)  # stable: within a rank, the order collected


def available_methods() -> list[str]:
    from simcore.solvers.dispatch import INTEGRATORS, default_method

    default_method()  # registers the compiled kernel when it is importable
    return sorted(INTEGRATORS)


@pytest.fixture(params=available_methods())
def method(request: pytest.FixtureRequest) -> str:
    return str(request.param)
