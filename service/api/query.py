"""Unknown query parameters are refused as unknown body fields are: a 422 naming them.

``GET /v1/runs?windw=10:20`` would otherwise answer as if no window were asked for. The
parameters a route takes are its own and its dependencies' (walked once per route),
so a new ``Query`` is known without listing it here.
"""

from __future__ import annotations

import difflib

from fastapi.dependencies.models import Dependant
from fastapi.exceptions import RequestValidationError
from fastapi.requests import HTTPConnection
from fastapi.routing import APIRoute

# routes whose query belongs to the page they serve, not to the API: the shipped viewer reads
# its own (?ds=remote-file&ds.url=...&layoutUrl=...) in the browser
OWN_QUERY_PREFIXES = ("/viewer",)
_KNOWN: dict[int, frozenset[str]] = {}  # by id(route): routes live as long as the app


def _known(route: APIRoute) -> frozenset[str]:
    found = _KNOWN.get(id(route))
    if found is not None:
        return found
    names: set[str] = set()
    todo: list[Dependant] = [route.dependant]
    while todo:
        dep = todo.pop()
        names.update(p.alias for p in dep.query_params)
        todo.extend(dep.dependencies)
    _KNOWN[id(route)] = frozenset(names)
    return _KNOWN[id(route)]


async def known_query(request: HTTPConnection) -> None:
    """Refuse a query parameter the route does not take (422, ``loc: ["query", name]``).
    An ``HTTPConnection``, not a ``Request``: the app-wide dependency runs for WebSocket
    routes too, which take no ``Request`` (their parameters are not checked here)."""
    route = request.scope.get("route")
    if not isinstance(route, APIRoute) or not request.query_params:
        return
    if route.path.startswith(OWN_QUERY_PREFIXES):
        return
    known = _known(route)
    errors = []
    for name in dict.fromkeys(request.query_params):
        if name in known:
            continue
        close = difflib.get_close_matches(name, sorted(known), n=1, cutoff=0.6)
        hint = f"; did you mean {close[0]}?" if close else ""
        takes = f" (this route takes {', '.join(sorted(known))})" if known else ""
        errors.append({"loc": ("query", name), "msg": f"unknown parameter{hint}{takes}",
                       "type": "extra_forbidden", "input": request.query_params[name]})  # fmt: skip
    if errors:
        raise RequestValidationError(errors)
