"""Property-based run of schemathesis against the OpenAPI schema of the app (in process).

Every operation gets a bounded number of generated requests, valid and invalid (positive
and negative generation); none may answer 5xx or with a status, content type or body that
its OpenAPI entry does not document. The app is seeded with one stored run (a tiny
simulation drained to completion first), and in positive mode the run-id path parameter
is often that run's id and the archive request often carries a drawn `Range` (single,
open, suffix, several, reversed, past the end), so the run, its MCAP file and the Range
handling are exercised against a real archive. The runner is not started, so jobs the
generated requests submit only queue. Cross-field rules (one drive only, mu_s >= mu_c, the lengths of a lumped chain, the
archive's sample budget) cannot be said in JSON Schema, so a schema-valid body may get a
documented 422: the "positive data acceptance" check is left out. (Schemathesis's pytest plugin is not used: it does not load under pytest 9; its
Python API drives hypothesis directly here.)
"""

from __future__ import annotations

import os

import pytest
import schemathesis
from hypothesis import HealthCheck, given, settings
from hypothesis import seed as hypothesis_seed
from hypothesis import strategies as st
from hypothesis.errors import Unsatisfiable
from schemathesis import GenerationMode

pytestmark = pytest.mark.slow
# STICKSLIP_FUZZ_EXAMPLES and STICKSLIP_FUZZ_SEED widen a run by hand (a seed drops the
# derandomised examples: another draw each seed); the suite's run stays 30, derandomised
EXAMPLES = int(os.environ.get("STICKSLIP_FUZZ_EXAMPLES", "30"))
SEED_ENV = os.environ.get("STICKSLIP_FUZZ_SEED")
TOKEN = "schemathesis-token"


def operations(app):
    schema = schemathesis.openapi.from_asgi("/openapi.json", app)
    return [r.ok() for r in schema.get_all_operations()]


def test_schema_has_every_resource(service) -> None:
    paths = {op.path for op in operations(service.app)}
    assert {"/v1/simulations", "/v1/optimisations", "/v1/jobs/{job_id}", "/v1/runs/{run_id}/mcap",
            "/v1/formations/{name}/recommendation", "/healthz", "/readyz"} <= paths  # fmt: skip


SEED = {"torque_nm": 10000, "wob_n": 97347, "duration_s": 5, "sample_hz": 10}
_SPAN = st.integers(0, 3000)
_RANGE = st.one_of(
    st.tuples(_SPAN, _SPAN).map(lambda ab: f"bytes={ab[0]}-{ab[1]}"),
    _SPAN.map(lambda a: f"bytes={a}-"),
    _SPAN.map(lambda a: f"bytes=-{a}"),
    st.lists(st.tuples(_SPAN, _SPAN), min_size=2, max_size=3).map(
        lambda rs: "bytes=" + ", ".join(f"{min(r)}-{max(r)}" for r in rs)
    ),
)


def seeded(op, mode: GenerationMode, run_id: str):
    """The operation's cases; in positive mode, often about the stored run (and its bytes)."""
    cases = op.as_strategy(generation_mode=mode)
    names = {p.name for p in op.path_parameters}
    # DELETE /v1/runs/{run_id} is exercised on other ids: the stored run must stay for the rest
    if (
        mode is not GenerationMode.POSITIVE
        or "run_id" not in names
        or op.method.upper() == "DELETE"
    ):
        return cases
    ranged = op.path.endswith("/mcap")

    def about_the_run(drawn):
        case, real, byte_range = drawn
        if real:
            case.path_parameters = {**(case.path_parameters or {}), "run_id": run_id}
        if ranged and byte_range is not None:
            case.headers = {**(case.headers or {}), "Range": byte_range}
        return case

    return st.tuples(cases, st.booleans(), st.none() | _RANGE).map(about_the_run)


def exercise(op, mode: GenerationMode, seen: dict[str, set[int]], run_id: str) -> None:
    @given(case=seeded(op, mode, run_id))
    @settings(max_examples=EXAMPLES, deadline=None, suppress_health_check=list(HealthCheck),
              derandomize=SEED_ENV is None, database=None)  # fmt: skip
    @hypothesis_seed(None if SEED_ENV is None else int(SEED_ENV))
    def check(case) -> None:
        response = case.call_and_validate(
            headers={"Authorization": f"Bearer {TOKEN}"},
            excluded_checks=[schemathesis.checks.positive_data_acceptance],
        )
        seen.setdefault(op.label, set()).add(response.status_code)
        if case.path_parameters and case.path_parameters.get("run_id") == run_id:
            seen.setdefault("seeded " + op.label, set()).add(response.status_code)

    try:
        check()
    except Unsatisfiable:
        # an operation without parameters or body has no invalid request to generate
        assert mode is GenerationMode.NEGATIVE, op.label


@pytest.mark.parametrize("mode", [GenerationMode.POSITIVE, GenerationMode.NEGATIVE])
def test_no_5xx_and_no_undocumented_status(make_service, mode) -> None:
    # with a token set, schemathesis also checks that a wrong one is refused (401)
    service = make_service(api_token=TOKEN)
    auth = {"Authorization": f"Bearer {TOKEN}"}
    jid = service.client.post("/v1/simulations", json=SEED, headers=auth).json()["id"]
    service.drain()
    (run_id,) = service.client.get(f"/v1/jobs/{jid}").json()["run_ids"]
    assert service.client.get(f"/v1/runs/{run_id}/mcap").status_code == 200
    seen: dict[str, set[int]] = {}
    for op in operations(service.app):
        if op.path.endswith("/events"):  # streams until a job ends; covered by the job tests
            continue
        exercise(op, mode, seen, run_id)
    assert len(seen) >= 5, seen
    if mode is GenerationMode.POSITIVE:  # the stored run and its archive were reached
        assert {200, 206} <= seen["seeded GET /v1/runs/{run_id}/mcap"], seen
        assert 200 in seen["seeded GET /v1/runs/{run_id}"], seen
