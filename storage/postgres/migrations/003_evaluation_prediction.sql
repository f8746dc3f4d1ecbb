-- 003: evaluations.predicted_mean and predicted_sd, what a surrogate model (the bayesian
-- algorithm) forecast for each objective when it proposed the point, in the objectives' raw
-- units; NULL for every evaluation no model chose (issue 21). Both are set or neither.
--
-- Safe to run again and on an empty database: the columns are added only when missing, and
-- no stored row changes (no earlier evaluation had a forecast).

ALTER TABLE evaluations ADD COLUMN IF NOT EXISTS predicted_mean float8[];
ALTER TABLE evaluations ADD COLUMN IF NOT EXISTS predicted_sd float8[];
