# Sprung on one machine with containers: PostgreSQL, a pool of workers, two coordinator
# replicas sharing the database, and a TLS proxy in front of them.
#   cp deploy/postgres_password.txt.example deploy/postgres_password.txt   # then edit it
#   deploy/make-proxy-cert deploy/proxy-tls                                # or bring your own
#   docker compose -f deploy/docker-compose.yml up -d --scale worker=4 --scale coordinator=3
#   docker compose -f deploy/docker-compose.yml run --rm cli submit /examples/zdt1-nsga2.yaml --watch
# From the host: gRPC over TLS on 7443
#   SPRUNG_TLS_CA=deploy/proxy-tls/ca.crt sprung studies --coordinator 127.0.0.1:7443
# and the dashboard on https://localhost:8443 (the browser must trust ca.crt).
# The coordinators find the workers through Docker's DNS (dns:///worker:7071 resolves to every
# replica) and balance over them with gRPC's round_robin policy. Each study runs on the
# coordinator holding its lease; when one dies, another resumes its studies within
# --lease-ttl seconds (docs/operations.md, "Several coordinators").
# Every image builds from deploy/Dockerfile on a Debian base; no registry image is needed.

services:
  postgres:
    build: {context: .., dockerfile: deploy/Dockerfile, target: postgres}
    image: sprung-postgres
    environment:
      POSTGRES_USER: sprung
      POSTGRES_PASSWORD_FILE: /run/secrets/postgres_password
      POSTGRES_DB: sprung
    secrets: [postgres_password]
    volumes:
      - pgdata:/var/lib/postgresql/data
    healthcheck:
      test: ["CMD-SHELL", "pg_isready -h 127.0.0.1 -U sprung -d sprung"]
      interval: 5s
      timeout: 3s
      retries: 20
    restart: unless-stopped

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
    # No host ports: the replicas are reached through the proxy (or as coordinator:7070 from
    # inside the network). The replica id defaults to the container's host name.
    command: ["--listen", "0.0.0.0:7070", "--http-listen", "0.0.0.0:8080", "--lease-ttl", "15"]
    environment:
      SPRUNG_DB: "postgresql://sprung@postgres:5432/sprung"
      # Read once at start and handed to libpq; never logged.
      SPRUNG_DB_PASSWORD_FILE: /run/secrets/postgres_password
      SPRUNG_WORKERS: "dns:///worker:7071"
    secrets: [postgres_password]
    depends_on:
      postgres: {condition: service_healthy}
      worker: {condition: service_started}
    deploy:
      replicas: 2
    # SIGTERM stops the runners and releases their leases, so another replica takes the
    # studies at once instead of after --lease-ttl.
    stop_grace_period: 30s
    restart: unless-stopped

  proxy:
    build: {context: .., dockerfile: deploy/Dockerfile, target: proxy}
    image: sprung-proxy
    secrets: [proxy_cert, proxy_key]
    ports:
      - "7443:7443"             # gRPC over TLS: the Studies API
      - "127.0.0.1:8443:8443"   # HTTPS: dashboard, JSON API, probes and /metrics
    depends_on: [coordinator]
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
  proxy_cert:
    file: ./proxy-tls/server.crt
  proxy_key:
    file: ./proxy-tls/server.key
