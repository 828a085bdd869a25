"""Test modules share helpers through helper modules, never through each other, and the
benchmarks stand on the product and their own tooling, never on the tests. Function-local
imports count."""

from __future__ import annotations

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def imported(path: Path) -> set[str]:
    """Every module ``path`` imports, absolute names (relative imports resolved)."""
    package = path.relative_to(ROOT).with_suffix("").parts[:-1]
    out: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            out |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            base = package[: len(package) - node.level + 1] if node.level else ()
            module = ".".join([*base, *([node.module] if node.module else [])])
            out.add(module)
            out |= {f"{module}.{a.name}" for a in node.names}  # `from tests.service import x`
    return out


def is_test_module(name: str) -> bool:
    """A test module by its package path, or by a bare name (a test folder put on sys.path)."""
    parts = name.split(".")
    return parts[-1].startswith("test_") and (parts[0] == "tests" or len(parts) == 1)


def test_no_test_module_imports_another() -> None:
    found = {
        (str(p.relative_to(ROOT)), name)
        for p in (ROOT / "tests").rglob("*.py")
        for name in imported(p)
        if is_test_module(name)
    }
    assert found == set()


def test_bench_does_not_import_the_tests() -> None:
    found = {
        (str(p.relative_to(ROOT)), name)
        for p in (ROOT / "bench").rglob("*.py")
        for name in imported(p)
        if name.split(".")[0] == "tests"
    }
    assert found == set()
