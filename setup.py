"""The one build step pyproject.toml cannot say: ship the top-level ``migrations/`` in the wheel.

The SQL migrations live at the top of the repository (beside the code they migrate for, as the
project's layout has it) but an installed wheel must migrate too, so the build copies them into
the package as ``service/migrations/`` (``service.config.MIGRATIONS_DIR`` finds either).
"""

from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

HERE = Path(__file__).resolve().parent


class BuildWithMigrations(build_py):
    def run(self) -> None:
        super().run()
        target = Path(self.build_lib) / "service" / "migrations"
        target.mkdir(parents=True, exist_ok=True)
        for sql in sorted((HERE / "migrations").glob("*.sql")):
            self.copy_file(str(sql), str(target / sql.name))


setup(cmdclass={"build_py": BuildWithMigrations})
