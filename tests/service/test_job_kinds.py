"""The table of job kinds is the one list: the enum, the response schema, the routes, the
database's measurement query and the CLI's submit agree with it, and its runs are what a
worker and a coordinator can run."""

from __future__ import annotations

import importlib
import pickle
import pkgutil
import re
from typing import get_args

import pytest
from fastapi import APIRouter
from fastapi.routing import APIRoute

import service.api.routes as routes
from service.cli.server_cmd import SUBMIT_BODIES, submit_path
from service.db import jobs_table
from service.jobs.coordinate.kinds import KINDS, kind_of
from service.jobs.work.job import JobKind
from service.schemas.hindcast import HindcastRequest
from service.schemas.jobs import JobOut
from service.schemas.simulations import SimulationRequest


def test_the_enum_and_the_response_schema_name_the_table_s_kinds() -> None:
    assert set(KINDS) == {k.value for k in JobKind}
    assert set(get_args(JobOut.model_fields["kind"].annotation)) == set(KINDS)


def routers() -> list[APIRouter]:
    found = []
    for info in pkgutil.iter_modules(routes.__path__):
        router = getattr(importlib.import_module(f"{routes.__name__}.{info.name}"), "router", None)
        if router is not None:
            found.append(router)
    return found


def test_every_kind_is_posted_to_a_route_of_its_path() -> None:
    assert {k.path for k in KINDS.values()} <= {r.prefix for r in routers()}


def test_a_kind_s_path_takes_a_body_its_kind_is_accepted_as() -> None:
    """The job's kind comes from its request's schema: the route at a kind's path must take
    one of that kind's schemas, or its jobs would be stored as another kind."""
    posted = {}
    for router in routers():
        for route in router.routes:
            if isinstance(route, APIRoute) and "POST" in route.methods and route.body_field:
                posted[route.path] = route.body_field.field_info.annotation
    for kind in KINDS.values():
        assert posted[kind.path] in kind.costs, kind.name


def test_each_schema_names_one_kind() -> None:
    schemas = [schema for k in KINDS.values() for schema in k.costs]
    assert len(schemas) == len(set(schemas))
    assert kind_of(HindcastRequest.model_construct()).name.value == "simulation"
    assert kind_of(SimulationRequest()).name.value == "simulation"
    with pytest.raises(TypeError, match="no job kind is accepted as a JobOut"):
        kind_of(JobOut.model_construct())


def test_the_kinds_with_a_measurement_are_those_the_database_asks_for() -> None:
    """The database answers whether a job's runs have a measurement without loading its
    spec (SQL over the kind); every kind it names must have a reader, and only those."""
    named = set(re.findall(r"kind = '(\w+)'", jobs_table.MEASURED_SQL))
    assert named == {name for name, k in KINDS.items() if k.measured is not None}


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
