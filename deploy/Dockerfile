# Sprung images: one multi-stage build, six targets.
#   docker build -f deploy/Dockerfile --target worker      -t sprung-worker .
#   docker build -f deploy/Dockerfile --target coordinator -t sprung-coordinator .
#   docker build -f deploy/Dockerfile --target cli         -t sprung-cli .
#   docker build -f deploy/Dockerfile --target proxy       -t sprung-proxy .
#   docker build -f deploy/Dockerfile --target postgres    -t sprung-postgres .
#   docker build -f deploy/Dockerfile --target runtime     -t sprung-runtime .
# The stages that compile nothing come first: Docker's classic builder builds every stage
# before its target, so proxy, postgres and runtime never wait for the compile. The build
# stage installs exactly scripts/packages.txt (the same list scripts/bootstrap uses), the
# runtime stage deploy/runtime-packages.txt. deploy/Dockerfile.prebuilt puts binaries built
# on the host onto the runtime image (scripts/engine-test).

# PostgreSQL 15 from Debian, so the deploy needs no image registry (deploy/postgres/).
FROM debian:bookworm-slim AS postgres
RUN apt-get update \
 && apt-get install -y --no-install-recommends postgresql-15 \
 && rm -rf /var/lib/apt/lists/* \
 && install -d -o postgres -g postgres -m 0700 /var/lib/postgresql/data
COPY deploy/postgres/entrypoint.sh /usr/local/bin/sprung-postgres
USER postgres
ENV PGDATA=/var/lib/postgresql/data
EXPOSE 5432
ENTRYPOINT ["/usr/local/bin/sprung-postgres"]

# The TLS-terminating proxy in front of the coordinators (deploy/proxy/nginx.conf).
FROM debian:bookworm-slim AS proxy
RUN apt-get update \
 && apt-get install -y --no-install-recommends nginx \
 && rm -rf /var/lib/apt/lists/* \
 && useradd --system --uid 10001 --no-create-home --shell /usr/sbin/nologin sprung
COPY deploy/proxy/nginx.conf /etc/sprung/nginx.conf
USER 10001:10001
EXPOSE 7443 8443
ENTRYPOINT ["nginx", "-g", "daemon off;"]
CMD ["-c", "/etc/sprung/nginx.conf"]

# Shared runtime: the shared libraries the binaries link against, and an unprivileged user.
FROM debian:bookworm-slim AS runtime
COPY deploy/runtime-packages.txt /tmp/runtime-packages.txt
RUN apt-get update \
 && grep -v '^\s*#' /tmp/runtime-packages.txt | sed '/^\s*$/d' \
    | xargs apt-get install -y --no-install-recommends \
 && rm -rf /var/lib/apt/lists/* /tmp/runtime-packages.txt \
 && useradd --system --uid 10001 --no-create-home --shell /usr/sbin/nologin sprung
USER 10001:10001

FROM debian:bookworm AS build
WORKDIR /src
COPY scripts/packages.txt scripts/packages.txt
# Extra CAs of the build's network (deploy/build-ca/README.md), for this stage only.
COPY deploy/build-ca/ /usr/local/share/ca-certificates/sprung-build/
ENV NODE_EXTRA_CA_CERTS=/etc/ssl/certs/ca-certificates.crt
RUN apt-get update \
 && apt-get install -y --no-install-recommends ca-certificates \
 && update-ca-certificates \
 && grep -v '^\s*#' scripts/packages.txt | sed '/^\s*$/d' \
    | xargs apt-get install -y --no-install-recommends \
 && (command -v npm || apt-get install -y --no-install-recommends npm) \
 && rm -rf /var/lib/apt/lists/*
COPY . .
# The dashboard first: its download fails in seconds where the C++ compile takes minutes.
RUN cmake -S . -B /build -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF \
 && cmake --build /build --target sprung_web
RUN cmake --build /build -j"$(nproc)" --target sprung-worker sprung-coordinator sprung \
 && strip /build/worker/sprung-worker /build/coordinator/sprung-coordinator /build/cli/sprung

FROM runtime AS worker
COPY --from=build /build/worker/sprung-worker /usr/local/bin/sprung-worker
EXPOSE 7071
ENTRYPOINT ["/usr/local/bin/sprung-worker"]
CMD ["--listen", "0.0.0.0:7071"]

FROM runtime AS coordinator
COPY --from=build /build/coordinator/sprung-coordinator /usr/local/bin/sprung-coordinator
# The dashboard (--web-root default: <binary>/../share/sprung/web); HTTP with --http-listen.
COPY --from=build /build/share/sprung/web /usr/local/share/sprung/web
EXPOSE 7070
# SPRUNG_DB and SPRUNG_WORKERS come from the environment (see docker-compose.yml).
ENTRYPOINT ["/usr/local/bin/sprung-coordinator"]
CMD ["--listen", "0.0.0.0:7070"]

FROM runtime AS cli
COPY --from=build /build/cli/sprung /usr/local/bin/sprung
COPY --from=build /build/share/sprung/web /usr/local/share/sprung/web
COPY examples /examples
ENTRYPOINT ["/usr/local/bin/sprung"]
