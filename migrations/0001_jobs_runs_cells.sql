-- Jobs as data: a status, the spec as accepted, the outcome; runs and optimisation cells
-- keyed by server-generated ids, so that a re-run after a crash cannot duplicate them.
CREATE TABLE jobs (
    id              VARCHAR PRIMARY KEY,
    kind            VARCHAR NOT NULL CHECK (kind IN ('simulation', 'optimisation')),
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
    finished_at     TIMESTAMPTZ
);

CREATE TABLE runs (
    id                     VARCHAR PRIMARY KEY,
    job_id                 VARCHAR NOT NULL,
    cell_index             INTEGER NOT NULL,
    status                 VARCHAR NOT NULL,
    message                VARCHAR,
    -- every field of simcore.Summary
    regime                 VARCHAR NOT NULL CHECK (regime IN ('stuck', 'stick_slip', 'smooth')),
    first_slip_s           DOUBLE,
    stick_slip_ended_s     DOUBLE,
    bit_speed_mean_rad_s   DOUBLE,
    bit_speed_max_rad_s    DOUBLE,
    ssi                    DOUBLE,
    stick_fraction         DOUBLE,
    period_s               DOUBLE,
    drive_bit_lag_rad      DOUBLE,
    rop_mean_m_per_h       DOUBLE,
    rop_peak_m_per_h       DOUBLE,
    settled_window_start_s DOUBLE,
    settled_window_end_s   DOUBLE,
    n_events               INTEGER,
    -- the operating point
    drive_kind             VARCHAR NOT NULL,
    torque_nm              DOUBLE,
    speed_rad_s            DOUBLE,
    wob_n                  DOUBLE NOT NULL,
    duration_s             DOUBLE NOT NULL,
    sample_hz              DOUBLE NOT NULL,
    initial_state          VARCHAR,
    -- what ran
    formation              VARCHAR NOT NULL,
    formation_spec         JSON NOT NULL,
    string_name            VARCHAR NOT NULL,
    string_spec            JSON NOT NULL,
    drive                  JSON NOT NULL,
    model_version          VARCHAR NOT NULL,
    archive_path           VARCHAR,
    archive_bytes          BIGINT,
    result                 JSON NOT NULL,
    created_at             TIMESTAMPTZ NOT NULL DEFAULT current_timestamp,
    UNIQUE (job_id, cell_index)
);
CREATE INDEX runs_formation ON runs (formation);
CREATE INDEX runs_job ON runs (job_id);

CREATE TABLE optimisation_cells (
    job_id           VARCHAR NOT NULL,
    cell_index       INTEGER NOT NULL,
    run_id           VARCHAR,
    status           VARCHAR NOT NULL,
    formation        VARCHAR NOT NULL,
    drive_kind       VARCHAR NOT NULL,
    torque_nm        DOUBLE,
    speed_rad_s      DOUBLE,
    wob_n            DOUBLE NOT NULL,
    regime           VARCHAR,
    stick_slip       BOOLEAN,
    robust           BOOLEAN,
    rop_mean_m_per_h DOUBLE,
    ssi              DOUBLE,
    model_version    VARCHAR NOT NULL,
    cell             JSON NOT NULL,
    PRIMARY KEY (job_id, cell_index)
);
CREATE INDEX cells_formation ON optimisation_cells (formation);

-- Formations seen in accepted jobs: the presets and any custom one, with its coefficients.
CREATE TABLE formations (
    name       VARCHAR PRIMARY KEY,
    custom     BOOLEAN NOT NULL,
    spec       JSON NOT NULL,
    first_seen TIMESTAMPTZ NOT NULL DEFAULT current_timestamp
);
