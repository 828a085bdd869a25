"""GET /v1/formations/{name}/recommendation over a stored case-study job (the paper's soft
grid, 36 cells, every cell archived) where smooth cells differ in robustness: the endpoint
must give the job's own answer, and a simulation run (from rest only) must not qualify a
point by itself."""

from __future__ import annotations

import pytest

from .test_jobs import job, submit

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def soft_case_study(tmp_path_factory, local_pool):
    from service.config import Settings

    from .conftest import Service, migrated

    data = migrated(tmp_path_factory.mktemp("soft") / "data")
    svc = Service(Settings(data_dir=data, workers=2), local_pool)
    jid = submit(svc, "/v1/optimisations", {"formation": "soft"})  # the paper's grid, 10 Hz
    svc.drain(timeout_s=300)
    yield svc, job(svc, jid)
    svc.close()


def test_the_endpoint_gives_the_stored_jobs_own_recommendation(soft_case_study) -> None:
    svc, j = soft_case_study
    assert j["status"] == "succeeded", j["error"]
    cells = j["result"]["cells"]
    assert len(cells) == 36 and len(j["run_ids"]) == 36  # every cell has an archived run
    smooth = [c for c in cells if c["regime"] == "smooth"]
    # the case the old SQL got wrong: some smooth cells are not robust
    assert {c["robust"] for c in smooth} == {True, False}
    mine = j["result"]["recommendation"]
    rec = svc.client.get("/v1/formations/soft/recommendation").json()
    assert (rec["torque_nm"], rec["wob_n"]) == (mine["torque_nm"], mine["wob_n"])
    assert rec["rop_mean_m_per_h"] == pytest.approx(mine["rop_mean_m_per_h"])
    assert rec["robust"] is True and rec["robust_only"] is True
    assert (rec["n_cells"], rec["n_simulation_runs"]) == (1, 0) and "robust" in rec["basis"]
    assert rec["job_ids"] == [j["id"]] and len(rec["run_ids"]) == 1

    best = svc.client.get("/v1/formations/soft/recommendation", params={"strategy": "max_rop"})
    robust_rop = max(c["rop_mean_m_per_h"] for c in smooth if c["robust"])
    assert best.json()["rop_mean_m_per_h"] == pytest.approx(robust_rop)
    assert best.json()["robust"] is True


def test_simulation_runs_alone_never_make_a_point_robust(soft_case_study) -> None:
    svc, j = soft_case_study
    mine = j["result"]["recommendation"]
    cells = {(c["torque_nm"], c["wob_n"]): c for c in j["result"]["cells"]}
    # 3300 N m at 86 kN is smooth from rest but not robust, and nearer the starting point
    # (3000 N m, 93 kN) than the job's choice: only the robustness check excludes it
    fragile = cells[(3300.0, 86000.0)]
    assert fragile["regime"] == "smooth" and fragile["robust"] is False
    # a run at the fragile point (smooth from rest, like its cell), and one beyond the grid
    # whose ROP is above every stored cell's
    sims = [{"torque_nm": 3300, "wob_n": 86000}, {"torque_nm": 5000, "wob_n": 93000}]
    ids = [submit(svc, "/v1/simulations", {"formation": "soft", **b, "duration_s": 300,
                                           "sample_hz": 0}) for b in sims]  # fmt: skip
    svc.drain()
    runs = [job(svc, i)["result"] for i in ids]
    assert [r["regime"] for r in runs] == ["smooth", "smooth"]
    assert runs[1]["rop_mean_m_per_h"] > max(c["rop_mean_m_per_h"] for c in cells.values())

    rec = svc.client.get("/v1/formations/soft/recommendation").json()
    assert (rec["torque_nm"], rec["wob_n"]) == (mine["torque_nm"], mine["wob_n"])
    best = svc.client.get(
        "/v1/formations/soft/recommendation", params={"strategy": "max_rop"}
    ).json()
    assert (best["torque_nm"], best["wob_n"]) == (4500, 93000) and best["robust"] is True

    def lax(strategy: str) -> dict:
        params = {"strategy": strategy, "robust_only": False}
        return svc.client.get("/v1/formations/soft/recommendation", params=params).json()

    near = lax("min_change")  # smooth is enough: the fragile point, from both its results
    assert (near["torque_nm"], near["wob_n"]) == (3300, 86000)
    assert (near["n_cells"], near["n_simulation_runs"], near["robust"]) == (1, 1, False)
    assert "not robust" in near["basis"] and "simulation run" in near["basis"]
    top = lax("max_rop")
    assert (top["torque_nm"], top["wob_n"]) == (5000, 93000)
    assert (top["n_cells"], top["n_simulation_runs"], top["robust"]) == (0, 1, None)
    assert top["robust_only"] is False and "robustness not checked" in top["basis"]
