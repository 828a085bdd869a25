"""A stream's advice is the stored stick-slip map's recommendation for its formation: the
same point GET /v1/formations/{name}/recommendation names, as a change from the stream's
WOB (declared at the opening)."""

from __future__ import annotations

import pytest

from simcore.spec.model_plain import model_to_dict
from tests.service.helpers import RECOMMEND_GRID, STREAM_CASE, STREAM_HZ, submit

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def stored(tmp_path_factory, local_pool):
    """One optimisation of the soft formation (the recommendation tests' grid) stored."""
    from service.config import Settings

    from .conftest import Service, migrated

    svc = Service(Settings(data_dir=migrated(tmp_path_factory.mktemp("adv") / "data"),
                           workers=2), local_pool)  # fmt: skip
    submit(svc, "/v1/optimisations", {"formation": "soft", **RECOMMEND_GRID, "strategy": "min_change",
                                      "sample_hz": 0})  # fmt: skip
    svc.drain(timeout_s=300)
    yield svc
    svc.close()


def test_the_advice_is_the_stored_recommendation(stored) -> None:
    svc = stored
    rec = svc.client.get("/v1/formations/soft/recommendation",
                         params={"strategy": "min_change"}).json()  # fmt: skip
    body = {"model": model_to_dict(STREAM_CASE), "sample_hz": STREAM_HZ, "archive": False,
            "formation": "soft", "wob_kn": 90.0}  # fmt: skip
    r = svc.client.post("/v1/streams", json=body)
    assert r.status_code == 201, r.text
    advice = r.json()["advice"]
    assert advice["torque_nm"] == pytest.approx(rec["torque_nm"])
    assert advice["wob_kn"] == pytest.approx(rec["wob_n"] / 1e3)
    assert advice["change_wob_kn"] == pytest.approx(rec["wob_n"] / 1e3 - 90.0)
    assert advice["current_wob_kn"] == pytest.approx(90.0)
    svc.client.delete(f"/v1/streams/{r.json()['id']}")
    r = svc.client.post("/v1/streams", json={**body, "formation": "hard"})
    assert r.status_code == 201 and r.json()["advice"] is None
    assert "run an optimisation" in r.json()["advice_note"]
