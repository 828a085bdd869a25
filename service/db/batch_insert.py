"""Many rows in few statements: the writes of a job's runs and cells, and of a stream's run."""

from __future__ import annotations

from typing import Any

INSERT_BATCH = 100  # rows per INSERT statement


def insert_many(conn: Any, table: str, columns: tuple[str, ...], rows: list[list[Any]]) -> None:
    """One multi-row INSERT per batch (``executemany`` runs one statement per row: 0.76 s
    for the 36 runs and cells of one optimisation, with readers waiting on the GIL)."""
    one = "(" + ", ".join("?" * len(columns)) + ")"
    for i in range(0, len(rows), INSERT_BATCH):
        batch = rows[i : i + INSERT_BATCH]
        conn.execute(
            f"INSERT INTO {table} ({', '.join(columns)}) VALUES {', '.join([one] * len(batch))}"
            " ON CONFLICT DO NOTHING",
            [v for row in batch for v in row],
        )
