"""Which web pages may call the service: a viewer on any origin reads archives and layouts;
no page on another origin creates, cancels or deletes anything unless it is allowed
(STICKSLIP_ALLOWED_ORIGINS); the service's own pages and clients that are no browser can."""

from __future__ import annotations

import pytest

from tests.service.helpers import BASE

EVIL = "https://evil.example"
PREFLIGHT = {"Access-Control-Request-Method": "POST",
             "Access-Control-Request-Headers": "content-type,authorization"}  # fmt: skip


@pytest.mark.parametrize(
    ("method", "path"),
    [("POST", "/v1/simulations"), ("DELETE", "/v1/runs/x"), ("DELETE", "/v1/jobs/x"),
     ("POST", "/v1/optimisations"), ("POST", "/v1/measurements/figures")],
)  # fmt: skip
def test_a_foreign_preflight_is_not_allowed(service, method, path) -> None:
    r = service.client.request(
        "OPTIONS", path,
        headers={"Origin": EVIL, **PREFLIGHT, "Access-Control-Request-Method": method},
    )  # fmt: skip
    assert r.status_code == 403, r.text
    assert not any(k.startswith("access-control-allow") for k in r.headers)


def test_a_foreign_origin_cannot_create_or_delete(service) -> None:
    # a form's POST needs no preflight: the Origin header is what gives it away
    r = service.client.post("/v1/simulations", json=BASE, headers={"Origin": EVIL})
    assert r.status_code == 403 and EVIL in r.json()["detail"], r.text
    assert "STICKSLIP_ALLOWED_ORIGINS" in r.json()["detail"]
    assert "access-control-allow-origin" not in r.headers
    own = service.client.post("/v1/simulations", json=BASE)  # no Origin: not a browser
    assert own.status_code == 202, own.text
    jid = own.json()["id"]
    assert service.client.delete(f"/v1/jobs/{jid}", headers={"Origin": "null"}).status_code == 403
    assert service.client.get(f"/v1/jobs/{jid}").json()["status"] == "queued"


def test_the_services_own_origin_can(service) -> None:
    # the dashboard's fetch from the page the service served: Origin is the Host it asked
    r = service.client.post("/v1/simulations", json=BASE, headers={"Origin": "http://test"})
    assert r.status_code == 202, r.text
    r = service.client.post("/v1/simulations", json=BASE, headers={"Origin": "http://test:80"})
    assert r.status_code == 202, r.text
    other_port = service.client.post(
        "/v1/simulations", json=BASE, headers={"Origin": "http://test:8080"}
    )
    assert other_port.status_code == 403


def test_an_allowed_origin_can(make_service) -> None:
    svc = make_service(allowed_origins=["https://dash.example"])
    pre = svc.client.request(
        "OPTIONS", "/v1/simulations", headers={"Origin": "https://dash.example", **PREFLIGHT}
    )
    assert pre.status_code == 200
    assert pre.headers["access-control-allow-origin"] == "https://dash.example"
    r = svc.client.post("/v1/simulations", json=BASE, headers={"Origin": "https://dash.example"})
    assert r.status_code == 202, r.text
    assert r.headers["access-control-allow-origin"] == "https://dash.example"
    assert (
        svc.client.post("/v1/simulations", json=BASE, headers={"Origin": EVIL}).status_code == 403
    )


def test_viewer_reads_answer_any_origin_and_nothing_else_does(service) -> None:
    pre = service.client.request(
        "OPTIONS", "/v1/runs/x/run-x.json",
        headers={"Origin": EVIL, "Access-Control-Request-Method": "GET"},
    )  # fmt: skip
    assert pre.status_code == 200 and pre.headers["access-control-allow-origin"] == "*"
    listed = service.client.get("/v1/runs", headers={"Origin": EVIL})
    assert listed.status_code == 200
    assert "access-control-allow-origin" not in listed.headers  # a foreign page cannot read it


def test_allowed_origins_from_the_environment(monkeypatch) -> None:
    from service.config import Settings

    monkeypatch.setenv("STICKSLIP_ALLOWED_ORIGINS", "https://a.example, https://b.example/")
    assert Settings().allowed_origins == ["https://a.example", "https://b.example"]
