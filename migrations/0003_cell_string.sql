-- Recommendations are per formation AND string (service/recommend.py): an optimisation cell
-- records which string it ran with, by content (simcore's DrillString.content_key, a hash
-- of the string's parameters, so two strings with one name but different values never
-- pool) and by name (for people).
--
-- Rows stored before this migration get NULL and are never recommended from: they were
-- made by an older model version (a constant 'stickslip-model/1'), which recommendations
-- leave out anyway, since they never mix model versions.
ALTER TABLE optimisation_cells ADD COLUMN string_key VARCHAR;
ALTER TABLE optimisation_cells ADD COLUMN string_name VARCHAR;
CREATE INDEX cells_formation_string ON optimisation_cells (formation, string_key, model_version);
