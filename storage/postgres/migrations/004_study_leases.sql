-- 004: study_leases, which coordinator replica runs which study (issue 19; docs/storage.md,
-- "Leases"). One row a study once it was ever leased; `epoch` is the fencing token and only
-- grows, so a released or expired lease keeps its row.
--
-- Safe to run again and on an empty database: the table is created only when missing.

CREATE TABLE IF NOT EXISTS study_leases (
  study_id   text PRIMARY KEY REFERENCES studies (id) ON DELETE CASCADE,
  holder     text NOT NULL CHECK (holder <> ''),
  epoch      bigint NOT NULL CHECK (epoch >= 1),
  expires_at timestamptz NOT NULL
);
