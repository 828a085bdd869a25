"""The service's database: every SQL statement it runs lives in this package.

* :mod:`.database`: the DuckDB database of the API process (one writer, concurrent
  readers, the commit generation the caches follow), :class:`Database`;
* :mod:`.jobs_table`: a job stored, read, listed, asked whether its runs have a measurement;
* :mod:`.job_states`: a job claimed, released, queued again, cancelled, finished (with its
  runs and cells);
* :mod:`.runs_table`: the runs' rows, and the archives they point to;
* :mod:`.cells`: an optimisation's cells, and the cells recommendations are drawn from;
* :mod:`.formations_table`: the formations the jobs name;
* :mod:`.chunks`: the finished chunks of fanned-out jobs (the ledger's rows);
* :mod:`.batch_insert`: many rows in few statements;
* :mod:`.models`: the stored (calibrated) models, by name;
* :mod:`.migrate`: the numbered migrations (``stickslip migrate``).

Reading uploaded files through DuckDB (:mod:`service.measured`) is not this database and
stays with the readers. Only the API process imports this package: workers never open it.
"""

from .database import Database, dumps, loads

__all__ = ["Database", "dumps", "loads"]
