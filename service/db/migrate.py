"""Numbered SQL migrations (``migrations/NNNN_name.sql``), applied in order by ``stickslip migrate``.

Each file runs in its own transaction together with its row in ``schema_version``, so a
failed migration leaves the database at the previous version. Nothing migrates on import
or on serve: the explicit command does (the Makefile runs it before ``serve``).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

from .database import Database

_NAME = re.compile(r"^(\d{4})_([a-z0-9_]+)\.sql$")


@dataclass(frozen=True)
class Migration:
    version: int
    name: str
    path: Path


def discover(directory: Path) -> list[Migration]:
    found = []
    for path in sorted(directory.glob("*.sql")):
        m = _NAME.match(path.name)
        if not m:
            raise ValueError(f"migration file {path.name!r} is not named NNNN_name.sql")
        found.append(Migration(int(m.group(1)), m.group(2), path))
    versions = [m.version for m in found]
    if versions != list(range(1, len(found) + 1)):
        raise ValueError(f"migrations must be numbered 1..n without gaps, found {versions}")
    return found


def current_version(db: Database) -> int:
    exists = db.row(
        "SELECT count(*) AS n FROM information_schema.tables WHERE table_name = 'schema_version'"
    )
    if not exists or not exists["n"]:
        return 0
    row = db.row("SELECT coalesce(max(version), 0) AS v FROM schema_version")
    return int(row["v"]) if row else 0


def head_version(directory: Path) -> int:
    return len(discover(directory))


def migrate(db: Database, directory: Path) -> list[Migration]:
    """Apply every migration newer than the database's version; return those applied."""
    with db.transaction() as conn:
        conn.execute(
            "CREATE TABLE IF NOT EXISTS schema_version ("
            " version INTEGER PRIMARY KEY, name VARCHAR NOT NULL,"
            " applied_at TIMESTAMPTZ NOT NULL DEFAULT current_timestamp)"
        )
    have = current_version(db)
    applied = []
    for mig in discover(directory):
        if mig.version <= have:
            continue
        with db.transaction() as conn:
            conn.execute(mig.path.read_text())
            conn.execute(
                "INSERT INTO schema_version (version, name) VALUES (?, ?)", [mig.version, mig.name]
            )
        applied.append(mig)
    return applied
