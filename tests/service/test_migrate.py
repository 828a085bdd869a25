"""Migrations: an empty DuckDB file goes to head; re-running is a no-op; a bad one rolls back."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from service.cli import main
from service.config import Settings
from service.db import Database
from service.db.migrate import current_version, discover, head_version, migrate
from service.db.runs_table import RUN_COLUMNS

MIGRATIONS = Settings().migrations_dir

EXPECTED = {
    "jobs": {"id", "kind", "status", "spec", "spec_sha256", "idempotency_key", "epoch_ns", "progress",
             "error", "result", "attempts", "created_at", "started_at", "finished_at"},
    "runs": {"id", "job_id", "cell_index", "status", "regime", "first_slip_s", "stick_slip_ended_s",
             "bit_speed_mean_rad_s", "bit_speed_max_rad_s", "ssi", "stick_fraction", "period_s",
             "drive_bit_lag_rad", "rop_mean_m_per_h", "rop_peak_m_per_h", "settled_window_start_s",
             "settled_window_end_s", "n_events", "settled", "drive_kind", "torque_nm", "speed_rad_s", "wob_n",
             "duration_s", "sample_hz", "formation", "string_name", "drive", "model_version",
             "archive_path", "stick_threshold_rad_s", "oscillation_period_s", "cycles", "cycles_stuck",
             "noise_floor_rad_s", "stick_threshold_rule"},
    "optimisation_cells": {"job_id", "cell_index", "run_id", "formation", "torque_nm", "wob_n",
                           "regime", "rop_mean_m_per_h", "settled", "model_version", "cell"},
    "formations": {"name", "custom", "spec"},
    "schema_version": {"version", "name", "applied_at"},
}  # fmt: skip


def columns(db: Database, table: str) -> set[str]:
    rows = db.rows(
        "SELECT column_name FROM information_schema.columns WHERE table_name = ?", [table]
    )
    return {r["column_name"] for r in rows}


def test_empty_file_to_head_with_the_cli(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["migrate", "--data-dir", str(tmp_path)]) == 0
    assert "applied 0001_" in capsys.readouterr().out
    db = Database(tmp_path / "stickslip.duckdb")
    try:
        assert current_version(db) == head_version(MIGRATIONS) >= 1
        for table, cols in EXPECTED.items():
            assert cols <= columns(db, table), table
        # every column the store writes for a run exists (a new summary field needs its
        # migration: SUMMARY_COLUMNS follows simcore.Summary by itself)
        assert set(RUN_COLUMNS) <= columns(db, "runs")
        versions = [r["version"] for r in db.rows("SELECT version FROM schema_version ORDER BY 1")]
        assert versions == list(range(1, head_version(MIGRATIONS) + 1))
    finally:
        db.close()
    assert main(["migrate", "--data-dir", str(tmp_path)]) == 0  # idempotent
    assert "applied" not in capsys.readouterr().out


def test_a_version_1_database_with_rows_migrates_settled_unknown(tmp_path: Path) -> None:
    first = tmp_path / "v1"
    first.mkdir()
    shutil.copy(MIGRATIONS / "0001_jobs_runs_cells.sql", first)
    db = Database(tmp_path / "db.duckdb")
    try:
        migrate(db, first)
        with db.transaction() as conn:
            conn.execute(
                "INSERT INTO runs (id, job_id, cell_index, status, regime, drive_kind, wob_n,"
                " duration_s, sample_hz, formation, formation_spec, string_name, string_spec,"
                " drive, model_version, result) VALUES ('r', 'j', 0, 'success', 'stick_slip',"
                " 'constant_torque', 1, 1, 0, 'soft', '{}', 's', '{}', '{}', 'm', '{}')"
            )
            conn.execute(
                "INSERT INTO optimisation_cells (job_id, cell_index, status, formation,"
                " drive_kind, wob_n, model_version, cell)"
                " VALUES ('j', 0, 'success', 'soft', 'constant_torque', 1, 'm', '{}')"
            )
        assert [m.name for m in migrate(db, MIGRATIONS)][0] == "settled"
        assert current_version(db) == head_version(MIGRATIONS)
        assert db.row("SELECT settled FROM runs WHERE id = 'r'") == {"settled": None}
        assert db.row("SELECT settled FROM optimisation_cells") == {"settled": None}
    finally:
        db.close()


def test_a_failing_migration_leaves_the_previous_version(tmp_path: Path) -> None:
    mig = tmp_path / "migrations"
    shutil.copytree(MIGRATIONS, mig)
    n = len(discover(mig))
    (mig / f"{n + 1:04d}_broken.sql").write_text(
        "CREATE TABLE half_done (x INTEGER);\nTHIS IS NOT SQL;\n"
    )
    db = Database(tmp_path / "db.duckdb")
    try:
        with pytest.raises(Exception, match="(?i)syntax|parser"):
            migrate(db, mig)
        assert current_version(db) == n
        assert not columns(db, "half_done")
    finally:
        db.close()


def test_misnumbered_migrations_are_refused(tmp_path: Path) -> None:
    (tmp_path / "0002_gap.sql").write_text("SELECT 1;")
    with pytest.raises(ValueError, match="without gaps"):
        discover(tmp_path)


def test_serve_refuses_an_unmigrated_database(tmp_path: Path) -> None:
    from service.api.app import SchemaOutOfDate, create_app

    with pytest.raises(SchemaOutOfDate, match="stickslip migrate"):
        create_app(Settings(data_dir=tmp_path), start_runner=False)


@pytest.mark.slow
def test_a_built_wheel_carries_every_migration(tmp_path: Path) -> None:
    """The migrations sit at the top of the checkout; a non-editable install must still find
    them: build the wheel as pip would and read its member list back."""
    import subprocess
    import sys
    import zipfile

    repo = Path(__file__).resolve().parents[2]
    done = subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(tmp_path), str(repo)],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert done.returncode == 0, done.stderr[-2000:]
    (wheel,) = tmp_path.glob("stickslip-*.whl")
    names = set(zipfile.ZipFile(wheel).namelist())
    shipped = sorted(n.rsplit("/", 1)[1] for n in names if n.startswith("service/migrations/"))
    assert shipped == sorted(p.name for p in (repo / "migrations").glob("*.sql"))
    assert len(shipped) == head_version(repo / "migrations")
