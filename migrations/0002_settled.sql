-- simcore.Summary.settled: FALSE when a run ended too soon to trust its regime (a
-- stick_slip verdict without two break-aways in the settled window; stuck and smooth runs
-- are always settled, see simcore/metrics.py). Stored for runs and optimisation cells.
--
-- Rows stored before this migration get NULL (unknown): their summaries did not record it
-- and it is not rebuilt from them. Recommendations (service/recommend.py) leave out only
-- rows known to be unsettled (settled = FALSE) and keep NULL ones as they did before this
-- migration. That is the conservative choice: only a stick_slip result can be unsettled,
-- and a stick_slip result can only stop a point from qualifying, never make one qualify,
-- so an unknown row may withhold a recommendation but cannot produce a wrong one.
ALTER TABLE runs ADD COLUMN settled BOOLEAN;
ALTER TABLE optimisation_cells ADD COLUMN settled BOOLEAN;
