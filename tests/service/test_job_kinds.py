"""The table of job kinds is the one list: the enum, the response schema, the routes and
the CLI's submit agree with it, and its runs are what a worker and a coordinator can run."""

from __future__ import annotations

import importlib
import pickle
import pkgutil
from typing import get_args

import service.api.routes as routes
from service.cli.server_cmd import SUBMIT_BODIES, submit_path
from service.jobs.coordinate.kinds import KINDS
from service.jobs.work.job import JobKind
from service.schemas.jobs import JobOut


def test_the_enum_and_the_response_schema_name_the_table_s_kinds() -> None:
    assert set(KINDS) == {k.value for k in JobKind}
    assert set(get_args(JobOut.model_fields["kind"].annotation)) == set(KINDS)


def test_every_kind_is_posted_to_a_route_of_its_path() -> None:
    prefixes = set()
    for info in pkgutil.iter_modules(routes.__path__):
        router = getattr(importlib.import_module(f"{routes.__name__}.{info.name}"), "router", None)
        if router is not None:
            prefixes.add(router.prefix)
    assert {k.path for k in KINDS.values()} <= prefixes


def test_serial_runs_live_on_the_worker_side_and_travel_by_reference() -> None:
    for kind in KINDS.values():
        assert kind.serial.__module__.startswith("service.jobs.work."), kind.name
        assert pickle.loads(pickle.dumps(kind.serial)) is kind.serial
        if kind.fanned is not None:
            assert kind.fanned.__module__.startswith("service.jobs.coordinate."), kind.name


def test_the_cli_submits_to_the_table_s_paths() -> None:
    assert {v: submit_path(v) for v in SUBMIT_BODIES} == {
        "simulate": "/v1/simulations",
        "optimise": "/v1/optimisations",
        "calibrate": "/v1/calibrations",
    }
