"""Every job bounded: its estimated cost at submission, its deadline, memory and cancel while
it runs, and a worker death charged to the job whose worker died, on a real pool."""

from __future__ import annotations

import logging
import os
import signal
import time

import pytest

from service.convert import case_of
from service.jobs.coordinate.cost import run_steps_per_second, simulation_cost, steps_per_second
from service.jobs.coordinate.executors import LocalExecutor
from service.jobs.work.job import JobSpec
from service.schemas.simulations import SimulationRequest
from simcore import (
    Bit,
    Formation,
    OutputOptions,
    Section,
    SimulationCase,
    SolverOptions,
    SpeedControlledDrive,
    Status,
    simulate,
)
from simcore.solvers.dispatch import resolve_method
from simcore.spec.damping import StiffnessProportional
from simcore.spec.geometry import from_sections
from simcore.spec.presets import string_preset, wang2023_base
from tests.service.helpers import BASE, job, submit


def geometry(n: int) -> dict:
    return {"kind": "geometry",
            "pipe": {"length_m": 1000, "outer_diameter_m": 0.127, "inner_diameter_m": 0.1086,
                     "n_elements": n},
            "collar": {"length_m": 200, "outer_diameter_m": 0.2, "inner_diameter_m": 0.07,
                       "n_elements": 2}}  # fmt: skip


# a heavy run on the explicit kernel: 104 elements, about 24,000 steps per simulated
# second, many minutes in all
HEAVY = {"string": geometry(100), "duration_s": 3600, "sample_hz": 0, "method": "kernel"}
# a heavy run on the implicit path, which the automatic choice takes for this stiff chain:
# 1,000 elements in stick-slip (30 r/min, 120 kN), about 27 steps per simulated second,
# half a minute or more
HEAVY_IMPLICIT = {"string": geometry(996), "duration_s": 3600, "sample_hz": 0,
                  "speed_rpm": 30, "wob_n": 120_000}  # fmt: skip
HEAVY_RUNS = pytest.mark.parametrize("heavy", [HEAVY, HEAVY_IMPLICIT], ids=["kernel", "implicit"])
# let them in: these tests stop them while they run
ROOM = {"max_job_element_steps": 1e14}


@pytest.mark.parametrize("n, duration_s", [(5, 5.0), (20, 2.0), (50, 0.5)])
def test_step_estimate_bounds_the_steps_taken(n: int, duration_s: float) -> None:
    body = {"string": geometry(n), "duration_s": duration_s, "sample_hz": 0, "method": "kernel"}
    req = SimulationRequest.model_validate(body)
    taken = simulate(case_of(req), output=OutputOptions(sample_hz=0), method="kernel").solver.steps
    estimate = simulation_cost(req).steps
    assert taken <= estimate <= 2.5 * taken  # an upper bound, and not a wild one


def _lab_rig() -> SimulationCase:
    """A 6 mm rod of four light elements under a stiff speed loop (bench/bench_field.py)."""
    string = from_sections(
        sections=[Section(1.0, 0.006, 0.0, 4, label="rod")],
        drive_inertia_kg_m2=2e-3,
        bit_inertia_kg_m2=0.02,
        bit=Bit(0.05, 1e-4),
        drive_damping_nms_per_rad=1e-4,
        damping=StiffnessProportional(0.002),
    )
    drive = SpeedControlledDrive(1.0, kp_nms_per_rad=10.0, ki_nm_per_rad=50.0, torque_limit_nm=5.0)
    lab = Formation("lab", mu_c=0.5, mu_s=0.8, stribeck_gamma_s_per_rad=3.0)
    return SimulationCase(string, lab, drive, 40.0, 10.0)


def _preset_in_stick_slip() -> SimulationCase:
    """The four-section field preset, distributed damping, sticking and slipping at 30 r/min."""
    drive = SpeedControlledDrive.from_rpm(30.0)
    return SimulationCase(string_preset("field_5in_8half"), wang2023_base(), drive, 80e3, 60.0)


def _field(n: int, **extra: float) -> SimulationCase:
    body = {"string": geometry(n), "duration_s": 60, "sample_hz": 0, **extra}
    return case_of(SimulationRequest.model_validate(body))


IMPLICIT_CASES = {
    "field_104_smooth": lambda: _field(100),
    "field_1000_smooth": lambda: _field(996),
    "field_404_stick_slip": lambda: _field(400, speed_rpm=30, wob_n=120_000),
    "field_1000_stick_slip": lambda: _field(996, speed_rpm=30, wob_n=120_000),
    "lab_rig": _lab_rig,
    "preset_stick_slip": _preset_in_stick_slip,
}


@pytest.mark.parametrize("name", IMPLICIT_CASES)
def test_implicit_step_estimate_bounds_the_steps_taken(name: str) -> None:
    """The estimate follows simcore's choice: these cases run on the implicit path, whose
    steps the estimate bounds without the explicit kernel's stiffness term."""
    case = IMPLICIT_CASES[name]()
    result = simulate(case, output=OutputOptions(sample_hz=0))
    assert result.solver.method == "implicit" and result.status is Status.SUCCESS
    per_s, work = run_steps_per_second(case)
    assert work > 1.0  # an implicit step is dearer per element than an explicit one
    assert result.solver.steps <= per_s * case.duration_s
    # what the explicit kernel's bound would have charged for the same run
    assert steps_per_second(case.string) > per_s or case.string.n_elements < 50


def test_a_field_job_is_charged_for_the_implicit_path_it_runs_on(make_service) -> None:
    """A 1,000-element 5 km-class string over an hour (about 20 s of CPU on the implicit
    path) fits the default budgets; on the explicit kernel, which it would take weeks on,
    the same job is refused; and the archive budget still bounds its memory."""
    svc = make_service()
    body = {"string": geometry(996), "duration_s": 3600, "sample_hz": 0}
    req = SimulationRequest.model_validate(body)
    implicit = simulation_cost(req)
    explicit = simulation_cost(req.model_copy(update={"method": "kernel"}))
    assert explicit.steps > 1e3 * implicit.steps
    assert implicit.element_steps <= svc.state.settings.max_job_element_steps
    r = svc.client.post("/v1/simulations", json={**body, "method": "kernel"})
    assert r.status_code == 422 and r.json()["detail"][0]["loc"] == ["body", "duration_s"]
    r = svc.client.post("/v1/simulations", json={**body, "sample_hz": 50})  # 0.7e9 values
    assert r.status_code == 422 and r.json()["detail"][0]["loc"] == ["body", "sample_hz"]
    jid = submit(svc, "/v1/simulations", {**body, "duration_s": 60})
    svc.drain(timeout_s=120)
    assert job(svc, jid)["status"] == "succeeded", job(svc, jid)["error"]


def test_over_budget_is_a_422_naming_field_and_budget(make_service) -> None:
    svc = make_service(max_string_elements=200, max_job_cells=4, max_job_sampled_values=1e6,
                       max_job_element_steps=1e9)  # fmt: skip
    r = svc.client.post("/v1/simulations", json={"string": geometry(300), "sample_hz": 0})
    assert r.status_code == 422
    assert r.json()["detail"][0]["loc"] == ["body", "string"]
    assert "304 elements" in r.json()["message"] and "STICKSLIP_MAX_STRING_ELEMENTS" in r.text
    r = svc.client.post("/v1/simulations", json=HEAVY)  # about 9e9 element-steps
    assert r.status_code == 422 and r.json()["detail"][0]["loc"] == ["body", "duration_s"]
    assert "element-steps" in r.text and "STICKSLIP_MAX_JOB_ELEMENT_STEPS" in r.text
    r = svc.client.post("/v1/simulations", json={"duration_s": 1000, "sample_hz": 100})
    assert r.status_code == 422 and r.json()["detail"][0]["loc"] == ["body", "sample_hz"]
    grid = {"formation": "soft", "torque_nm": [3000, 3500, 4000], "wob_n": [80000, 90000]}
    r = svc.client.post("/v1/optimisations", json=grid)
    assert r.status_code == 422 and r.json()["detail"][0]["loc"] == ["body", "torque_nm"]
    assert "6 grid cells" in r.text and "budget is 4" in r.text
    assert svc.client.post("/v1/simulations", json=BASE).status_code == 202  # within budget


def test_the_heavy_runs_take_the_paths_they_are_named_after() -> None:
    for heavy, method in ((HEAVY, "kernel"), (HEAVY_IMPLICIT, "implicit")):
        req = SimulationRequest.model_validate(heavy)
        assert resolve_method(req.method, SolverOptions(), case_of(req)) == method


def _wait_started(svc, jid: str, timeout_s: float = 60) -> None:
    deadline = time.monotonic() + timeout_s
    while not svc.state.runner.started(jid):
        assert time.monotonic() < deadline, "the job did not start"
        svc.state.runner.step()
        time.sleep(0.02)


@HEAVY_RUNS
def test_cancel_stops_a_running_simulation_within_a_second(make_service, heavy: dict) -> None:
    svc = make_service(**ROOM)
    jid = submit(svc, "/v1/simulations", heavy)
    _wait_started(svc, jid)
    time.sleep(1.0)  # well inside the compiled loop by now
    assert job(svc, jid)["status"] == "running" and job(svc, jid)["progress"] < 0.5
    cancelled_at = time.monotonic()
    assert svc.client.delete(f"/v1/jobs/{jid}").json()["status"] == "cancelled"
    svc.drain(timeout_s=30)  # returns once the worker handed the job back
    # the loop stops within a step (implicit) or 1024 steps (explicit) of the flag
    # (tests/simcore/test_memory_and_stop.py);
    # here the request, the watch's 0.1 s poll and the harvest on a shared 2-core machine
    # come on top: minutes of work left, stopped in under 2 s
    assert time.monotonic() - cancelled_at < 2.0
    assert job(svc, jid)["status"] == "cancelled"
    quick = submit(svc, "/v1/simulations", {**BASE, "sample_hz": 0})
    svc.drain()
    assert job(svc, quick)["status"] == "succeeded"  # the worker is free again


@HEAVY_RUNS
def test_deadline_stops_a_running_simulation(make_service, heavy: dict) -> None:
    svc = make_service(job_deadline_s=1.0, **ROOM)
    jid = submit(svc, "/v1/simulations", heavy)
    started = time.monotonic()
    svc.drain(timeout_s=30)
    j = job(svc, jid)
    assert j["status"] == "failed" and j["attempts"] == 1
    assert "deadline of 1 s" in j["error"] and "STICKSLIP_JOB_DEADLINE_S" in j["error"]
    assert time.monotonic() - started < 10  # worker start-up included


def test_memory_limit_fails_the_job_not_the_worker() -> None:
    pool = LocalExecutor(1, memory_mb=900)
    try:
        # 360,001 samples x 204 states: 590 MB for the sample array alone, above what the
        # worker (about 570 MB of address space once loaded) has left under 900 MB
        big = {"string": geometry(100), "duration_s": 3600, "sample_hz": 100}
        out = pool.submit(JobSpec("big", "simulation", big, 0)).result(timeout=120)
        assert not out.ok and "out of memory" in out.error and "900 MB" in out.error
        small = pool.submit(JobSpec("small", "simulation", BASE, 0)).result(timeout=120)
        assert small.ok, small.error  # the same worker goes on
    finally:
        pool.close()


def test_a_worker_death_is_charged_to_its_own_job_only(make_service, caplog) -> None:
    svc = make_service(own_pool=True, **ROOM)
    runner, executor = svc.state.runner, svc.state.executor
    victim = submit(svc, "/v1/simulations", {**HEAVY, "wob_n": 90000})
    bystander = submit(svc, "/v1/simulations", {**HEAVY, "wob_n": 91000})
    _wait_started(svc, victim)
    _wait_started(svc, bystander)
    slot, _ = executor._slots[victim]
    pid = int(executor._pid[slot])
    caplog.set_level(logging.WARNING, logger="stickslip.jobs")
    os.kill(pid, signal.SIGKILL)  # the OOM killer, say
    deadline = time.monotonic() + 90  # a loaded machine: the pool notices within a second
    while not job(svc, victim)["error"]:  # harvested; the same step claims both again
        assert time.monotonic() < deadline, "the death was not noticed"
        runner.step()
        time.sleep(0.05)
    v, b = job(svc, victim), job(svc, bystander)
    # the victim used an attempt and started its second; the bystander got its attempt back
    assert v["attempts"] == 2 and f"worker process {pid} died (killed by SIGKILL" in v["error"]
    assert b["attempts"] == 1 and "another job's worker died" in b["error"]
    logged = caplog.text
    assert f"job {victim}: its worker process {pid} died" in logged
    assert f"job {bystander} interrupted by another job's worker death" in logged
    for jid in (victim, bystander):
        svc.client.delete(f"/v1/jobs/{jid}")
    svc.drain(timeout_s=30)
