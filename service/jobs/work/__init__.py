"""The worker side of jobs: top-level functions of plain values that return plain values.

Everything here may run in a pool process or on a Dask worker, so nothing here imports
:mod:`service.jobs.coordinate` (nor the API, the CLI or the database): the coordinator
hands these functions what they need.

* :mod:`.job`: what a job is as data (its kind and status names, ``JobSpec``, ``RunOutcome``,
  ``TaskOutcome``, ``JobCancelled``, run ids);
* :mod:`.tasks`: ``run_job``, the entry of a whole job (it runs the serial run it is given
  and records any exception as the outcome); :mod:`.chunks`: ``run_chunk``, the entry of
  one chunk of a fanned-out job;
* the task bodies, one module a kind: :mod:`.simulation`, :mod:`.optimisation`,
  :mod:`.calibration`, :mod:`.estimate`;
* what they share: :mod:`.channels` (progress and the cancel flag), :mod:`.outcomes` (a
  run's row and archive), :mod:`.rows`, :mod:`.phases`, :mod:`.limits` (the stop watch,
  the deadline, memory), :mod:`.warm` (a worker's first imports, paid at start).
"""
