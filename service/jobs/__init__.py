"""Jobs: accepted requests run on workers, in two layers.

* :mod:`service.jobs.work`, the worker side: what runs on a local pool process or a Dask
  worker. Plain values in (a ``JobSpec``, a chunk of cells or calls), plain values out (a
  ``TaskOutcome``, a ``ChunkOutcome``); it opens no database and never imports the
  coordinator. The task body of each kind, the channel a task reports through, the run's
  row and archive, the bounds a running task is held to.
* :mod:`service.jobs.coordinate`, the coordinator side, in the API process, above it: the
  table of job kinds, submission (cost, capacity), the executors that hand work to the
  workers, the fan-out that spreads a job's batches over them, the ledger of finished
  chunks, and the runner that claims jobs and stores what comes back. It passes the worker
  side its entry functions (``run_job`` with the kind's serial run, ``run_chunk``).

The layer order of the whole package is held by ``tests/test_layers.py``.
"""
