"""The dashboard's page and assets: served by the API, all local (nothing from a CDN), in
the package data, and its config telling the page whether to ask for a token."""

from __future__ import annotations

import fnmatch
import math
import re
import tomllib
from pathlib import Path

from service.dashboard import STATIC_DIR

ROOT = Path(__file__).resolve().parents[2]
REFERENCE = re.compile(r"""(?:src|href)="([^"]+)"|from\s+"([^"]+)"|import\(\s*"([^"]+)"\s*\)""")


def references(text: str) -> list[str]:
    return [next(g for g in m.groups() if g) for m in REFERENCE.finditer(text)]


def test_page_and_every_asset_it_loads_are_served(service) -> None:
    page = service.client.get("/")
    assert page.status_code == 200 and page.headers["content-type"].startswith("text/html")
    todo, seen = ["/"], set()
    types = {".js": "text/javascript", ".css": "text/css", "/": "text/html"}
    while todo:  # follow the page's links and the modules' imports, like a browser
        url = todo.pop()
        r = service.client.get(url)
        assert r.status_code == 200, url
        suffix = "/" if url == "/" else Path(url).suffix
        assert r.headers["content-type"].startswith(types[suffix]), url
        seen.add(url)
        for ref in references(r.text):
            if ref.startswith("data:") or ref.startswith("/docs"):
                continue
            assert not re.match(r"^[a-z]+://|^//", ref), f"{url} loads {ref} from elsewhere"
            local = ref if ref.startswith("/") else "/dashboard/" + ref.removeprefix("./")
            if local not in seen:
                todo.append(local)
    assert {
        "/dashboard/app.js",
        "/dashboard/dom.js",
        "/dashboard/plot.js",
        "/dashboard/style.css",
    } <= seen
    assert service.client.get("/dashboard/nope.js").status_code == 404


def test_assets_are_package_data() -> None:
    globs = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"][
        "package-data"
    ]
    files = [
        p.relative_to(ROOT / "service").as_posix() for p in STATIC_DIR.rglob("*") if p.is_file()
    ]
    assert files
    for f in files:
        assert any(fnmatch.fnmatch(f, g) for g in globs["service"]), f"{f} is not shipped"


def test_config_says_when_a_token_is_needed(make_service, tmp_path: Path) -> None:
    open_ = make_service().client.get("/dashboard/config.json").json()
    assert open_["token_required"] is False
    locked = make_service(api_token="t0k3n", data_dir=tmp_path / "other").client
    cfg = locked.get("/dashboard/config.json").json()
    assert cfg["token_required"] is True and "t0k3n" not in str(cfg)
    # the page and its reads work without the token; the factors are simcore.units'
    assert locked.get("/").status_code == 200 and locked.get("/v1/optimisations").status_code == 200
    units = cfg["units"]
    assert math.isclose(units["speed"]["per_si"], 60 / (2 * math.pi))
    assert units["torque"]["per_si"] == units["force"]["per_si"] == 1e-3
    assert (units["torque"]["unit"], units["speed"]["unit"], units["force"]["unit"]) == (
        "kN m", "r/min", "kN")  # fmt: skip
