"""Jobs as data (status, spec, outcome), the worker tasks, executors and the runner."""
