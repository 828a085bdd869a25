"""GET /v1/formations/{name}/recommendation is simcore's selection on the stored cells.

The truth the route is checked against is computed independently of it: the optimisation
job's own recommendation (made in the worker, before anything was stored) and the CLI's
(``stickslip optimise``, in this process, no database). For the same grid all three must
name the same point, for both strategies. Recommendations are per formation and string
(by content), and a simulation run never changes them.
"""

from __future__ import annotations

import json

import pytest

from service.cli import main
from tests.service.helpers import RECOMMEND_GRID, job, submit

pytestmark = pytest.mark.slow

CLI_GRID = ["--torque-knm", "3.6:4.2:0.3", "--wob-kn", "93:86:7", "--duration", "100"]


@pytest.fixture(scope="module")
def stored(tmp_path_factory, local_pool):
    from service.config import Settings

    from .conftest import Service, migrated

    data = migrated(tmp_path_factory.mktemp("rec") / "data")
    svc = Service(Settings(data_dir=data, workers=2), local_pool)
    jobs = {
        s: submit(
            svc,
            "/v1/optimisations",
            {"formation": "soft", **RECOMMEND_GRID, "strategy": s, "sample_hz": 0},
        )  # fmt: skip
        for s in ("min_change", "max_rop", "paper")
    }
    svc.drain(timeout_s=300)
    yield svc, {s: job(svc, j) for s, j in jobs.items()}
    svc.close()


def cli(strategy: str, capsys: pytest.CaptureFixture[str]) -> dict:
    rc = main(["optimise", "--formation", "soft", *CLI_GRID, "--strategy", strategy, "--json"])
    out = capsys.readouterr()
    assert rc == 0, out.err
    return json.loads(out.out)["recommendation"]


@pytest.mark.parametrize("strategy", ["min_change", "max_rop", "paper"])
def test_route_job_and_cli_agree(stored, strategy, capsys) -> None:
    svc, jobs = stored
    j = jobs[strategy]
    assert j["status"] == "succeeded", j["error"]
    mine = j["result"]["recommendation"]
    assert mine is not None, j["result"]["recommendation_reason"]
    rec = svc.client.get("/v1/formations/soft/recommendation", params={"strategy": strategy})
    assert rec.status_code == 200, rec.text
    r = rec.json()
    point = (mine["torque_nm"], mine["wob_n"])
    assert (r["torque_nm"], r["wob_n"]) == point
    assert r["rop_mean_m_per_h"] == pytest.approx(mine["rop_mean_m_per_h"], rel=1e-12)
    assert r["recommendation"]["note"] == mine["note"]
    assert r["string_name"] == "wang2023_case_study" and len(r["string_key"]) == 16
    assert r["robust"] is True and r["robust_only"] is True
    theirs = cli(strategy, capsys)
    assert (theirs["torque_nm"], theirs["wob_n"]) == point


def test_a_simulation_run_does_not_change_the_recommendation(stored) -> None:
    svc, jobs = stored
    before = svc.client.get("/v1/formations/soft/recommendation").json()
    # smooth from rest, with an ROP above every cell of the grid
    sid = submit(svc, "/v1/simulations", {"formation": "soft", "torque_nm": 5000,
                                         "wob_n": 93000, "duration_s": 100, "sample_hz": 0})  # fmt: skip
    svc.drain()
    assert job(svc, sid)["result"]["regime"] == "smooth"
    for robust_only in (True, False):
        params = {"robust_only": robust_only, "strategy": "max_rop"}
        after = svc.client.get("/v1/formations/soft/recommendation", params=params).json()
        assert after["torque_nm"] != 5000 and after["n_simulation_runs"] == 0
    again = svc.client.get("/v1/formations/soft/recommendation").json()
    assert (again["torque_nm"], again["wob_n"]) == (before["torque_nm"], before["wob_n"])


def test_recommendations_are_per_string_by_content(stored) -> None:
    svc, jobs = stored
    # the case-study chain under the same name, with another bit radius: other content
    lumped = {"kind": "lumped", "name": "wang2023_case_study", "drive_inertia_kg_m2": 930.0,
              "pipe_inertia_kg_m2": [2782.25], "collar_inertia_kg_m2": [750.0],
              "bit_inertia_kg_m2": 471.97, "stiffness_nm_per_rad": [698.06, 1080.0, 907.48],
              "damping_nms_per_rad": [139.61, 190.0, 181.49], "bit_radius_m": 0.12}  # fmt: skip
    body = {"formation": "soft", **RECOMMEND_GRID, "string": lumped, "sample_hz": 0}
    other = job(svc, submit(svc, "/v1/optimisations", body))
    svc.drain(timeout_s=300)
    other = job(svc, other["id"])
    assert other["status"] == "succeeded", other["error"]
    strings = {s["string_key"]: s["string_name"] for s in _strings(svc)}
    assert len(strings) == 2 and set(strings.values()) == {"wang2023_case_study"}
    by_name = svc.client.get(
        "/v1/formations/soft/recommendation", params={"string": "wang2023_case_study"}
    )
    assert by_name.status_code == 409 and "several strings" in by_name.json()["detail"]
    default = svc.client.get("/v1/formations/soft/recommendation").json()  # the preset's content
    mine = jobs["min_change"]["result"]["recommendation"]
    assert (default["torque_nm"], default["wob_n"]) == (mine["torque_nm"], mine["wob_n"])
    assert default["job_ids"] != [other["id"]]
    (key,) = set(strings) - {default["string_key"]}
    got = svc.client.get("/v1/formations/soft/recommendation", params={"string": key})
    want = other["result"]["recommendation"]
    if want is None:
        assert got.status_code == 404
    else:
        assert got.status_code == 200, got.text
        assert (got.json()["torque_nm"], got.json()["wob_n"]) == (want["torque_nm"], want["wob_n"])
        assert got.json()["job_ids"] == [other["id"]]


def _strings(svc) -> list[dict]:
    from service.recommend import strings_of

    return strings_of(svc.state.db, "soft")


def test_a_small_new_grid_adds_to_the_stored_cells_instead_of_replacing_them(stored) -> None:
    """Runs last (it stores one more job): a 2x1 grid of stick-slip cells, which on its own
    recommends nothing, leaves the recommendation resting on the 6 cells stored before."""
    svc, jobs = stored
    before = svc.client.get("/v1/formations/soft/recommendation", params={"strategy": "max_rop"})
    assert before.status_code == 200, before.text
    small = submit(svc, "/v1/optimisations", {"formation": "soft", "torque_nm": [3000.0, 3100.0],
                                              "wob_n": [93000.0], "duration_s": 100.0,
                                              "strategy": "max_rop", "sample_hz": 0})  # fmt: skip
    svc.drain(timeout_s=300)
    newest = job(svc, small)
    assert newest["status"] == "succeeded" and newest["result"]["recommendation"] is None
    after = svc.client.get("/v1/formations/soft/recommendation", params={"strategy": "max_rop"})
    assert after.status_code == 200, after.text
    rec = after.json()
    assert (rec["torque_nm"], rec["wob_n"]) == (before.json()["torque_nm"], before.json()["wob_n"])
    assert rec["job_ids"][0] in {j["id"] for j in jobs.values()}
    # the newest cell of each point: the 6 of the newer full grid and the 2 of the small one
    assert "8 grid points from 2 optimisations" in rec["basis"]
