"""The service's database: every SQL statement it runs lives in this package.

* :mod:`.database`: the DuckDB database of the API process (one writer, concurrent
  readers, the commit generation the caches follow), :class:`Database`;
* :mod:`.store`: the jobs, runs, optimisation cells and formations tables;
* :mod:`.chunks`: the finished chunks of fanned-out jobs (the ledger's rows);
* :mod:`.cells`: the cells recommendations are drawn from;
* :mod:`.models`: the stored (calibrated) models, by name;
* :mod:`.migrate`: the numbered migrations (``stickslip migrate``).

Reading uploaded files through DuckDB (:mod:`service.measured`) is not this database and
stays with the readers. Only the API process imports this package: workers never open it.
"""

from .database import Database, dumps, loads

__all__ = ["Database", "dumps", "loads"]
