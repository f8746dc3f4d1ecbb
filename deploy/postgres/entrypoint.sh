#!/bin/sh
# Debian's PostgreSQL 15 in a container, configured from the environment the official image
# reads, so deploy/docker-compose.yml works with either: POSTGRES_USER (default sprung),
# POSTGRES_DB (default: the user's name) and POSTGRES_PASSWORD_FILE (required: the password of
# that user). On an empty $PGDATA it runs initdb once; connections from the network need the
# password (scram-sha-256), from inside the container they do not.
set -eu
bin=/usr/lib/postgresql/15/bin
user="${POSTGRES_USER:-sprung}"
db="${POSTGRES_DB:-$user}"
: "${PGDATA:?PGDATA must be set}"
if [ ! -s "$PGDATA/PG_VERSION" ]; then
  password_file="${POSTGRES_PASSWORD_FILE:?POSTGRES_PASSWORD_FILE must name the password file}"
  if [ ! -s "$password_file" ]; then
    echo "sprung-postgres: POSTGRES_PASSWORD_FILE: $password_file is missing or empty" >&2
    exit 2
  fi
  "$bin/initdb" -D "$PGDATA" -U "$user" --pwfile="$password_file" \
    --auth-local=trust --auth-host=scram-sha-256 --encoding=UTF8 >/dev/null
  echo "host all all 0.0.0.0/0 scram-sha-256" >> "$PGDATA/pg_hba.conf"
  echo "host all all ::/0 scram-sha-256" >> "$PGDATA/pg_hba.conf"
  # Started on a socket only while the database is made, so nobody connects half-way.
  "$bin/pg_ctl" -D "$PGDATA" -w -o "-c listen_addresses='' -c unix_socket_directories=/tmp" start >/dev/null
  if [ "$db" != "postgres" ]; then "$bin/createdb" -h /tmp -U "$user" "$db"; fi
  "$bin/pg_ctl" -D "$PGDATA" -w stop >/dev/null
fi
exec "$bin/postgres" -D "$PGDATA" -c listen_addresses='*' -c unix_socket_directories=/tmp
