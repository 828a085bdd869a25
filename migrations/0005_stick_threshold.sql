-- simcore.Summary gained stick_threshold_rad_s (the speed below which the bit counts as
-- stuck, the same rule for measured and simulated runs; 0 = only an exact stick counts)
-- and oscillation_period_s (the period of an oscillation that need not stick). A run's
-- row has one column per summary field (service/jobs/rows.py SUMMARY_COLUMNS).
--
-- Rows stored before this migration get NULL: their summaries did not record them.
ALTER TABLE runs ADD COLUMN stick_threshold_rad_s DOUBLE;
ALTER TABLE runs ADD COLUMN oscillation_period_s DOUBLE;
