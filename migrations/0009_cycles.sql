-- simcore.Summary gained the oscillation's cycle counts and how its stick threshold was
-- chosen (docs/model.md section 5): `cycles` (peak-to-peak cycles of the bit speed in the
-- settled window), `cycles_stuck` (those holding a stick), `noise_floor_rad_s` (the
-- sampled speed's noise floor, behind the default threshold) and `stick_threshold_rule`
-- (fixed, noise or floor). A run's row has one column per summary field
-- (service/jobs/rows.py SUMMARY_COLUMNS).
--
-- Rows stored before this migration get NULL: their summaries did not record them.
ALTER TABLE runs ADD COLUMN cycles INTEGER;
ALTER TABLE runs ADD COLUMN cycles_stuck INTEGER;
ALTER TABLE runs ADD COLUMN noise_floor_rad_s DOUBLE;
ALTER TABLE runs ADD COLUMN stick_threshold_rule VARCHAR;
