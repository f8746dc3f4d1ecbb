# Sprung on one machine with containers:
#   docker compose -f deploy/docker-compose.yml up -d --scale worker=4
#   docker compose -f deploy/docker-compose.yml run --rm cli submit /examples/zdt1-nsga2.yaml --watch
# The coordinator finds the workers through Docker's DNS (dns:///worker:7071 resolves to every
# replica) and balances over them with gRPC's round_robin policy.

services:
  postgres:
    image: postgres:15
    environment:
      POSTGRES_USER: sprung
      POSTGRES_PASSWORD_FILE: /run/secrets/postgres_password
      POSTGRES_DB: sprung
    secrets: [postgres_password]
    volumes:
      - pgdata:/var/lib/postgresql/data
    healthcheck:
      test: ["CMD-SHELL", "pg_isready -U sprung -d sprung"]
      interval: 5s
      timeout: 3s
      retries: 20

  worker:
    build: {context: .., dockerfile: deploy/Dockerfile, target: worker}
    image: sprung-worker
    command: ["--listen", "0.0.0.0:7071"]
    deploy:
      replicas: 2
    restart: unless-stopped

  coordinator:
    build: {context: .., dockerfile: deploy/Dockerfile, target: coordinator}
    image: sprung-coordinator
    command: ["--listen", "0.0.0.0:7070", "--http-listen", "0.0.0.0:8080"]
    environment:
      SPRUNG_DB: "postgresql://sprung@postgres:5432/sprung"
      # Read once at start and handed to libpq; never logged.
      SPRUNG_DB_PASSWORD_FILE: /run/secrets/postgres_password
      SPRUNG_WORKERS: "dns:///worker:7071"
    secrets: [postgres_password]
    depends_on:
      postgres: {condition: service_healthy}
      worker: {condition: service_started}
    ports:
      - "7070:7070"
      - "127.0.0.1:8080:8080"   # dashboard and /metrics, on the host's loopback only
    restart: unless-stopped

  cli:
    build: {context: .., dockerfile: deploy/Dockerfile, target: cli}
    image: sprung-cli
    environment:
      SPRUNG_COORDINATOR: "coordinator:7070"
    depends_on: [coordinator]
    profiles: [cli]

volumes:
  pgdata: {}

secrets:
  postgres_password:
    file: ./postgres_password.txt
