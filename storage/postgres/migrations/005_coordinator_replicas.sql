-- 005: coordinator_replicas, the coordinator replicas that are up (issue 19; docs/storage.md,
-- "Replicas"). Each replica announces itself every renewal round; new and orphaned studies
-- are placed on the least loaded of the rows that have not expired.
--
-- Safe to run again and on an empty database: the table is created only when missing.

CREATE TABLE IF NOT EXISTS coordinator_replicas (
  holder     text PRIMARY KEY CHECK (holder <> ''),
  expires_at timestamptz NOT NULL
);
