"""The coordinator side of jobs, in the API process: it decides, the workers compute.

* :mod:`.kinds`: the table of job kinds (schema, serial run, fanned run, cost, result
  rows), read by everything below that depends on a kind;
* :mod:`.submit`, :mod:`.cost`, :mod:`.capacity`: accepting a job (its estimated cost
  within the budgets, room in the queue and on disk);
* :mod:`.interface` and :mod:`.executors`: where a job's task runs (a local process pool,
  a Dask cluster), with the kind's serial run handed down to the worker;
* :mod:`.fanout`, :mod:`.chunk_map`, :mod:`.fanned`, :mod:`.ledger`: a job spread over
  every worker, chunk by chunk, resumable from its finished chunks;
* :mod:`.placing`: a run's archive written into the data folder and its row pointed to it;
* :mod:`.runner`: claims queued jobs, hands them over and stores their outcomes (split by
  duty into its own modules).
"""
