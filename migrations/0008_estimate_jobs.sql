-- Estimate jobs: a fourth job kind. DuckDB cannot drop a CHECK constraint, so
-- the jobs table is rebuilt with the wider one, rows copied unchanged (as 0004 did; no other
-- table references it by a foreign key).
CREATE TABLE jobs_v8 (
    id              VARCHAR PRIMARY KEY,
    kind            VARCHAR NOT NULL
                    CHECK (kind IN ('simulation', 'optimisation', 'calibration', 'estimate')),
    status          VARCHAR NOT NULL
                    CHECK (status IN ('queued', 'running', 'succeeded', 'failed', 'cancelled')),
    spec            JSON NOT NULL,
    spec_sha256     VARCHAR NOT NULL,
    idempotency_key VARCHAR UNIQUE,
    epoch_ns        BIGINT NOT NULL,
    progress        DOUBLE NOT NULL DEFAULT 0,
    error           VARCHAR,
    result          JSON,
    attempts        INTEGER NOT NULL DEFAULT 0,
    created_at      TIMESTAMPTZ NOT NULL DEFAULT current_timestamp,
    started_at      TIMESTAMPTZ,
    finished_at     TIMESTAMPTZ,
    interruptions   INTEGER NOT NULL DEFAULT 0
);
INSERT INTO jobs_v8 SELECT id, kind, status, spec, spec_sha256, idempotency_key, epoch_ns,
    progress, error, result, attempts, created_at, started_at, finished_at, interruptions
    FROM jobs;
DROP TABLE jobs;
ALTER TABLE jobs_v8 RENAME TO jobs;
