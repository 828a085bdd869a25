"""stickslip service: HTTP jobs, worker pool, DuckDB summaries and MCAP run archives."""

import os

# One BLAS thread per process unless the environment says otherwise, set before numpy is
# imported (OpenBLAS reads it once). The service's matrices are small (a lumped chain's
# 5-30 states) and its parallelism is processes (the pool's workers) and the event loop:
# OpenBLAS's own threads only spin against them. Measured on this 2-core machine under load:
# a live stream's filter design (open_filter, the rig) 24 ms with one thread, 320-510 ms with
# OpenBLAS's default (docs/benchmarks.md, streams).
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
