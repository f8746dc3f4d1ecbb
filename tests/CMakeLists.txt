# Multi-process tests (real workers, real PostgreSQL) are added here.
