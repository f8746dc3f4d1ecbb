-- 001: the initial Sprung schema. Applied once inside a transaction by
-- PostgresStudyStore::Connect and recorded in schema_migrations. Never edit a migration that
-- has shipped: add a new NNN_name.sql instead (docs/storage.md, "Migration policy").

CREATE TABLE studies (
  id                 text PRIMARY KEY,
  -- Monotonic creation order: "newest first" must not depend on clock resolution.
  created_seq        bigint GENERATED ALWAYS AS IDENTITY UNIQUE,
  name               text NOT NULL,
  owner              text NOT NULL,
  spec               bytea NOT NULL,
  spec_json          jsonb,
  status             text NOT NULL CHECK (status IN
                       ('pending', 'running', 'waiting', 'completed', 'failed', 'cancelled')),
  message            text NOT NULL DEFAULT '',
  evaluations_total  bigint NOT NULL DEFAULT 0,
  -- Maintained by CommitGeneration in the same transaction as the rows they count, so that
  -- GetStudy never has to count a large evaluations table.
  evaluations_done   bigint NOT NULL DEFAULT 0,
  evaluations_failed bigint NOT NULL DEFAULT 0,
  last_generation    integer NOT NULL DEFAULT -1,
  created_at         timestamptz NOT NULL DEFAULT now(),
  started_at         timestamptz,
  finished_at        timestamptz
);
CREATE INDEX studies_owner_idx ON studies (owner, created_seq);
-- Only unfinished studies are looked up by state (at coordinator start), so index just those.
CREATE INDEX studies_unfinished_idx ON studies (created_seq)
  WHERE status IN ('pending', 'running', 'waiting');

CREATE TABLE evaluations (
  study_id    text NOT NULL REFERENCES studies (id) ON DELETE CASCADE,
  eval_id     bigint NOT NULL,
  generation  integer NOT NULL,
  island      integer NOT NULL DEFAULT 0,
  -- Parameter and metric maps; non-finite values are stored as the strings "NaN",
  -- "Infinity", "-Infinity" because JSON has no such numbers.
  params      jsonb NOT NULL,
  -- float8[] keeps NaN and infinities and round-trips every double exactly.
  objectives  double precision[] NOT NULL,
  constraints double precision[] NOT NULL,
  metrics     jsonb NOT NULL,
  status      text NOT NULL,
  error       text NOT NULL DEFAULT '',
  worker      text NOT NULL DEFAULT '',
  sim_ms      double precision NOT NULL DEFAULT 0,
  created_at  timestamptz NOT NULL DEFAULT now(),
  PRIMARY KEY (study_id, eval_id)
);
CREATE INDEX evaluations_generation_idx ON evaluations (study_id, generation, eval_id);
CREATE INDEX evaluations_not_ok_idx ON evaluations (study_id, status, eval_id)
  WHERE status <> 'ok';

CREATE TABLE fronts (
  study_id    text NOT NULL REFERENCES studies (id) ON DELETE CASCADE,
  generation  integer NOT NULL,
  eval_ids    bigint[] NOT NULL,
  hypervolume double precision NOT NULL,
  created_at  timestamptz NOT NULL DEFAULT now(),
  PRIMARY KEY (study_id, generation)
);

CREATE TABLE checkpoints (
  study_id   text NOT NULL REFERENCES studies (id) ON DELETE CASCADE,
  generation integer NOT NULL,
  state      bytea NOT NULL,
  created_at timestamptz NOT NULL DEFAULT now(),
  PRIMARY KEY (study_id, generation)
);

CREATE TABLE decisions (
  id         bigint GENERATED ALWAYS AS IDENTITY PRIMARY KEY,
  study_id   text NOT NULL REFERENCES studies (id) ON DELETE CASCADE,
  method     text NOT NULL,
  spec       jsonb NOT NULL,
  ranking    jsonb NOT NULL,
  created_at timestamptz NOT NULL DEFAULT now()
);
CREATE INDEX decisions_study_idx ON decisions (study_id, id);

CREATE TABLE analyses (
  id         bigint GENERATED ALWAYS AS IDENTITY PRIMARY KEY,
  study_id   text NOT NULL REFERENCES studies (id) ON DELETE CASCADE,
  kind       text NOT NULL,
  result     jsonb NOT NULL,
  created_at timestamptz NOT NULL DEFAULT now()
);
CREATE INDEX analyses_study_idx ON analyses (study_id, id);
