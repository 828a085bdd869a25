"""stickslip service: HTTP jobs, worker pool, DuckDB summaries and MCAP run archives."""
