-- 002: evaluations.step, the identification loop's step of an evaluation (0: the nominal
-- model), NULL for every other kind of study (issue 18).
--
-- Before it, an identification study kept the step in `island` and wrote a checkpoint per batch
-- whose state was only a label, "identification step N: phase", that nothing read (such a study
-- resumes from its "identification_resume" analysis). Rows stored that way move here: step =
-- island, island = 0, and the label checkpoints go.
--
-- Safe to run again and on an empty database: the column is added only when missing, a row is
-- moved only while its step is NULL, and identification studies write no checkpoints any more.

ALTER TABLE evaluations ADD COLUMN IF NOT EXISTS step integer;

-- An identification study: studies.spec_json is the StudySpec printed with proto field names,
-- so its algorithm oneof reads {"algorithm": {"identification": {...}}}.
UPDATE evaluations e
SET step = e.island, island = 0
FROM studies s
WHERE s.id = e.study_id
  AND jsonb_typeof(s.spec_json #> '{algorithm,identification}') = 'object'
  AND e.step IS NULL;

DELETE FROM checkpoints c
USING studies s
WHERE s.id = c.study_id
  AND jsonb_typeof(s.spec_json #> '{algorithm,identification}') = 'object'
  AND position(convert_to('identification step ', 'UTF8') IN c.state) = 1;
