-- A run's kind: 'simulation' (every run a job stored so far) or 'stream' (a live stream's
-- archive, recorded when the stream closes or when a restart closes it; its job_id is the
-- stream's id, no job row). Existing rows take the default.
ALTER TABLE runs ADD COLUMN kind VARCHAR DEFAULT 'simulation';
