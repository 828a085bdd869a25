-- A job re-run because the service stopped under it (a restart, a kill of the API) was
-- charged an attempt as if it had failed: three restarts during one long job failed it.
-- `interruptions` counts those re-runs apart, so the attempt limit counts only the job's own
-- failures (attempts - interruptions), and a separate, larger limit stops a job that keeps
-- taking the service down with it (service/jobs/runner.py MAX_INTERRUPTIONS).
ALTER TABLE jobs ADD COLUMN interruptions INTEGER NOT NULL DEFAULT 0;
