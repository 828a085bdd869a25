"""Property-based run of schemathesis against the OpenAPI schema of the app (in process).

Every operation gets a bounded number of generated requests, valid and invalid (positive
and negative generation); none may answer 5xx or with a status, content type or body that
its OpenAPI entry does not document. The runner is not started, so accepted jobs only
queue. Cross-field rules (one drive only, mu_s >= mu_c, the lengths of a lumped chain, the
archive's sample budget) cannot be said in JSON Schema, so a schema-valid body may get a
documented 422: the "positive data acceptance" check is left out. (Schemathesis's pytest plugin is not used: it does not load under pytest 9; its
Python API drives hypothesis directly here.)
"""

from __future__ import annotations

import pytest
import schemathesis
from hypothesis import HealthCheck, given, settings
from hypothesis.errors import Unsatisfiable
from schemathesis import GenerationMode

pytestmark = pytest.mark.slow
EXAMPLES = 30
TOKEN = "schemathesis-token"


def operations(app):
    schema = schemathesis.openapi.from_asgi("/openapi.json", app)
    return [r.ok() for r in schema.get_all_operations()]


def test_schema_has_every_resource(service) -> None:
    paths = {op.path for op in operations(service.app)}
    assert {"/v1/simulations", "/v1/optimisations", "/v1/jobs/{job_id}", "/v1/runs/{run_id}/mcap",
            "/v1/formations/{name}/recommendation", "/healthz", "/readyz"} <= paths  # fmt: skip


def exercise(op, mode: GenerationMode, seen: dict[str, set[int]]) -> None:
    @given(case=op.as_strategy(generation_mode=mode))
    @settings(max_examples=EXAMPLES, deadline=None, suppress_health_check=list(HealthCheck),
              derandomize=True, database=None)  # fmt: skip
    def check(case) -> None:
        response = case.call_and_validate(
            headers={"Authorization": f"Bearer {TOKEN}"},
            excluded_checks=[schemathesis.checks.positive_data_acceptance],
        )
        seen.setdefault(op.label, set()).add(response.status_code)

    try:
        check()
    except Unsatisfiable:
        # an operation without parameters or body has no invalid request to generate
        assert mode is GenerationMode.NEGATIVE, op.label


@pytest.mark.parametrize("mode", [GenerationMode.POSITIVE, GenerationMode.NEGATIVE])
def test_no_5xx_and_no_undocumented_status(make_service, mode) -> None:
    # with a token set, schemathesis also checks that a wrong one is refused (401)
    service = make_service(api_token=TOKEN)
    seen: dict[str, set[int]] = {}
    for op in operations(service.app):
        if op.path.endswith("/events"):  # streams until a job ends; covered by the job tests
            continue
        exercise(op, mode, seen)
    assert len(seen) >= 5, seen
