# The coordinator: one replica (studies are resumed from PostgreSQL when it restarts).
apiVersion: apps/v1
kind: Deployment
metadata:
  name: sprung-coordinator
  labels: {app.kubernetes.io/name: sprung-coordinator, app.kubernetes.io/part-of: sprung}
spec:
  replicas: 1
  strategy: {type: Recreate}
  selector:
    matchLabels: {app.kubernetes.io/name: sprung-coordinator}
  template:
    metadata:
      labels: {app.kubernetes.io/name: sprung-coordinator, app.kubernetes.io/part-of: sprung}
    spec:
      securityContext: {runAsNonRoot: true, runAsUser: 10001}
      containers:
        - name: coordinator
          image: sprung-coordinator:latest
          # HTTP: probes, Prometheus /metrics and the dashboard (docs/dashboard.md). Keep the
          # Service internal; with --token-file the HTTP port must stay on loopback behind a TLS
          # proxy sidecar (docs/security.md).
          args: ["--listen", "0.0.0.0:7070", "--http-listen", "0.0.0.0:8080"]
          env:
            - name: SPRUNG_WORKERS
              value: "dns:///sprung-worker:7071"
            - name: SPRUNG_DB
              valueFrom:
                secretKeyRef: {name: sprung-db, key: url}
            - name: SPRUNG_DB_PASSWORD_FILE
              value: /var/run/secrets/sprung-db/password
          volumeMounts:
            - {name: db-secret, mountPath: /var/run/secrets/sprung-db, readOnly: true}
          ports:
            - {name: grpc, containerPort: 7070}
            - {name: http, containerPort: 8080}
          resources:
            requests: {cpu: 500m, memory: 256Mi}
            limits: {cpu: "2", memory: 2Gi}
          # Ready: the database answers and at least one worker connects (/readyz); alive: the
          # process serves (/healthz), so a database outage does not get it restarted.
          readinessProbe:
            httpGet: {path: /readyz, port: http}
            periodSeconds: 5
          livenessProbe:
            httpGet: {path: /healthz, port: http}
            periodSeconds: 10
            failureThreshold: 6
      volumes:
        - name: db-secret
          secret: {secretName: sprung-db}
---
apiVersion: v1
kind: Service
metadata:
  name: sprung-coordinator
  labels: {app.kubernetes.io/name: sprung-coordinator, app.kubernetes.io/part-of: sprung}
spec:
  selector: {app.kubernetes.io/name: sprung-coordinator}
  ports:
    - {name: grpc, port: 7070, targetPort: grpc}
    - {name: http, port: 8080, targetPort: http}
