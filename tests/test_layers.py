"""The layer order of ``simcore`` and ``service``, held by parsing every module's imports.

Every ``import`` and ``from ... import`` is read with :mod:`ast`, wherever it stands: at
the top, inside a function (a deferred import is still a dependency), under
``TYPE_CHECKING``. A module may import its own layer or a lower one, never a higher one,
and no set of modules may import each other in a circle. The order, lowest first:

    simcore.{errors, units, version} < simcore.spec < simcore.physics < simcore.results
    < simcore.solvers < simcore.estimate < simcore.studies < simcore (its public API)
    < service's base (schemas, refusals, process caps, the storage's health, advice, the
      text forms of a measurement's options)
    < service's data (conversions, hindcasts, archives, measurements, plots, settings)
    < service.db (every SQL statement of the service's database) and the recommendations
    < service.streams (live streams, recorded into the database as runs)
    < service.jobs.work (the worker side) < service.jobs.coordinate (the coordinator)
    < service's edges (api, cli, dashboard, viewer)

A new module belongs to the layer of the longest prefix below that names it; a module no
prefix names fails the test, so the order is decided when the module is added.
"""

from __future__ import annotations

import ast
import functools
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("simcore", "service")

LAYERS: tuple[tuple[str, ...], ...] = (
    ("simcore.errors", "simcore.units", "simcore.version"),
    ("simcore.spec",),
    ("simcore.physics",),
    ("simcore.results",),
    ("simcore.solvers",),
    ("simcore.estimate",),
    ("simcore.studies",),
    ("simcore",),
    (
        "service",
        "service.schemas",
        "service.refused",
        "service.processes",
        "service.storage_health",
        "service.advice",
        "service.measured.options",
    ),
    (
        "service.convert",
        "service.hindcast",
        "service.archive",
        "service.measured",
        "service.plots",
        "service.config",
    ),
    ("service.db", "service.recommend"),
    ("service.streams",),
    ("service.jobs", "service.jobs.work"),
    ("service.jobs.coordinate",),
    ("service.api", "service.cli", "service.dashboard", "service.viewer"),
)


def modules() -> dict[str, tuple[Path, bool]]:
    """``{dotted name: (file, is a package)}`` of every module of the packages."""
    found = {}
    for package in PACKAGES:
        for path in sorted((ROOT / package).rglob("*.py")):
            parts = list(path.relative_to(ROOT).with_suffix("").parts)
            is_package = parts[-1] == "__init__"
            if is_package:
                parts.pop()
            found[".".join(parts)] = (path, is_package)
    return found


def imports(name: str, path: Path, is_package: bool, known: set[str]) -> Iterator[tuple[str, int]]:
    """``(imported module, line)`` for every import in the module, resolved to the deepest
    module of the packages it names (``from . import x`` is module ``x`` when it is one)."""
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        targets: list[str] = []
        if isinstance(node, ast.Import):
            targets = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = name.split(".") if is_package else name.split(".")[:-1]
                base = base[: len(base) - (node.level - 1)]
                prefix = ".".join(base + ([node.module] if node.module else []))
            else:
                prefix = node.module or ""
            targets = [f"{prefix}.{a.name}" for a in node.names]
            targets = [t if t in known else prefix for t in targets]
        for target in targets:
            while target and target not in known:
                target = target.rpartition(".")[0]
            if target and target != name:
                yield target, node.lineno


def layer_of(name: str) -> int | None:
    best: tuple[int, int] | None = None  # (prefix length, layer)
    for i, prefixes in enumerate(LAYERS):
        for prefix in prefixes:
            named = name == prefix or name.startswith(prefix + ".")
            if named and (best is None or len(prefix) > best[0]):
                best = (len(prefix), i)
    return None if best is None else best[1]


@functools.cache
def graph() -> dict[str, dict[str, int]]:
    known = modules()
    names = set(known)
    return {
        name: dict(imports(name, path, is_package, names))
        for name, (path, is_package) in known.items()
    }


def cycles(edges: dict[str, dict[str, int]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan's algorithm)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in edges.get(v, {}):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    for v in sorted(edges):
        if v not in index:
            visit(v)
    return found


def test_every_module_has_a_layer() -> None:
    assert [m for m in modules() if layer_of(m) is None] == []


def upward(edges: dict[str, dict[str, int]]) -> list[str]:
    """Every import of a higher layer, named with its line."""
    return [
        f"{a} (layer {layer_of(a)}) imports {b} (layer {layer_of(b)}) at line {line}"
        for a, targets in sorted(edges.items())
        for b, line in sorted(targets.items())
        if (layer_of(a) or 0) < (layer_of(b) or 0)
    ]


def test_no_module_imports_a_higher_layer() -> None:
    assert upward(graph()) == []


def test_no_modules_import_each_other_in_a_circle() -> None:
    assert cycles(graph()) == []


def test_the_checks_see_what_they_must() -> None:
    """The reader finds a deferred relative import (the archive writer, imported inside a
    function of the worker's outcomes), and the checks fail on an upward import and on a
    circle: an empty answer above means something."""
    edges = graph()
    line = edges["service.jobs.work.outcomes"]["service.archive.writer"]
    source = (ROOT / "service/jobs/work/outcomes.py").read_text().splitlines()
    assert source[line - 1].startswith("    ")  # inside a function
    assert "from ...archive.writer import" in source[line - 1]
    assert upward({"service.archive.writer": {"service.jobs.work.job": 7}}) == [
        "service.archive.writer (layer 9) imports service.jobs.work.job (layer 12) at line 7"
    ]
    assert cycles({"a": {"b": 1}, "b": {"c": 1}, "c": {"a": 1}, "d": {"a": 1}}) == [["a", "b", "c"]]


def test_the_worker_side_loads_without_the_coordinator() -> None:
    """What a worker process imports to run any job (every module of the worker side):
    none of the coordinator, the database, the API or the CLI comes with it (DuckDB does:
    the measurement readers decode Parquet with it, in memory)."""
    code = (
        "import importlib, pkgutil, sys\n"
        "import service.jobs.work as work\n"
        "for m in pkgutil.iter_modules(work.__path__):\n"
        "    importlib.import_module(f'service.jobs.work.{m.name}')\n"
        "print('\\n'.join(sorted(sys.modules)))\n"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, check=True
    ).stdout.split()
    above = ("service.jobs.coordinate", "service.db", "service.api", "service.cli")
    assert [m for m in out if m.startswith(above)] == []
