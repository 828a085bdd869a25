-- The finished chunks of a fanned-out job (issue 16), so that an API restarted in the
-- middle of the job resumes from them instead of computing them again. One row per chunk,
-- keyed by the job and the chunk's place and content (service/jobs/ledger.py); the outcome
-- is the pickled cell outcomes and run rows the coordinator would have kept in memory
-- (written and read only by the service itself). The archives those runs point to are
-- already on disk; the start-up sweep keeps them (run_ids). The rows of a job go when the
-- job finishes, whatever its status.
CREATE TABLE job_chunks (
    job_id     VARCHAR NOT NULL,
    chunk_key  VARCHAR NOT NULL,
    outcome    BLOB NOT NULL,
    run_ids    VARCHAR[] NOT NULL,
    created_at TIMESTAMPTZ NOT NULL DEFAULT current_timestamp,
    PRIMARY KEY (job_id, chunk_key)
);
