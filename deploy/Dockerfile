# Sprung images: one multi-stage build, three targets.
#   docker build -f deploy/Dockerfile --target worker      -t sprung-worker .
#   docker build -f deploy/Dockerfile --target coordinator -t sprung-coordinator .
#   docker build -f deploy/Dockerfile --target cli         -t sprung-cli .
# The build stage installs exactly scripts/packages.txt (the same list scripts/bootstrap uses).

FROM debian:bookworm AS build
WORKDIR /src
COPY scripts/packages.txt scripts/packages.txt
RUN apt-get update \
 && grep -v '^\s*#' scripts/packages.txt | sed '/^\s*$/d' \
    | xargs apt-get install -y --no-install-recommends \
 && (command -v npm || apt-get install -y --no-install-recommends npm) \
 && rm -rf /var/lib/apt/lists/*
COPY . .
RUN cmake -S . -B /build -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF \
 && cmake --build /build -j"$(nproc)" --target sprung-worker sprung-coordinator sprung sprung_web \
 && strip /build/worker/sprung-worker /build/coordinator/sprung-coordinator /build/cli/sprung

# Shared runtime: the shared libraries the binaries link against, and an unprivileged user.
FROM debian:bookworm-slim AS runtime
RUN apt-get update \
 && apt-get install -y --no-install-recommends \
      libgrpc++1.51 libprotobuf32 libabsl20220623 libpq5 libyaml-cpp0.7 libspdlog1.10 ca-certificates \
 && rm -rf /var/lib/apt/lists/* \
 && useradd --system --uid 10001 --no-create-home --shell /usr/sbin/nologin sprung
USER 10001:10001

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
