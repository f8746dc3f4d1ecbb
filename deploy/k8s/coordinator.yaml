# The coordinator: two or more replicas on one PostgreSQL. Each study runs on the replica that
# holds its lease; when a pod dies its studies are resumed by another replica within
# --lease-ttl seconds, and a rolling update or a drained node moves them at once (SIGTERM
# releases the leases). docs/operations.md, "Several coordinators".
# The HTTP port (dashboard, JSON API, probes, /metrics) listens on the pod's loopback only and
# is served over TLS by the tls-proxy sidecar on 8443. Its certificate is the Secret
# sprung-coordinator-tls:
#   kubectl create secret tls sprung-coordinator-tls --cert=server.crt --key=server.key
apiVersion: apps/v1
kind: Deployment
metadata:
  name: sprung-coordinator
  labels: {app.kubernetes.io/name: sprung-coordinator, app.kubernetes.io/part-of: sprung}
spec:
  replicas: 2
  # One pod at a time, the new one ready before an old one goes: studies never wait for a
  # lease to expire during an update.
  strategy:
    type: RollingUpdate
    rollingUpdate: {maxUnavailable: 0, maxSurge: 1}
  selector:
    matchLabels: {app.kubernetes.io/name: sprung-coordinator}
  template:
    metadata:
      labels: {app.kubernetes.io/name: sprung-coordinator, app.kubernetes.io/part-of: sprung}
    spec:
      securityContext: {runAsNonRoot: true, runAsUser: 10001, fsGroup: 10001}
      # Time to stop the runners and release the leases after SIGTERM.
      terminationGracePeriodSeconds: 30
      containers:
        - name: coordinator
          image: sprung-coordinator:latest
          # The pod's name is the replica id: unique among the replicas, stable for its life.
          args: ["--listen", "0.0.0.0:7070", "--http-listen", "127.0.0.1:8080",
                 "--replica-id", "$(POD_NAME)", "--lease-ttl", "15"]
          env:
            - name: POD_NAME
              valueFrom:
                fieldRef: {fieldPath: metadata.name}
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
          resources:
            requests: {cpu: 500m, memory: 256Mi}
            limits: {cpu: "2", memory: 2Gi}
          # Asked through the sidecar (the HTTP port is on loopback). Ready: the database
          # answers and at least one worker connects (/readyz); alive: the process serves
          # (/healthz), so a database outage does not get it restarted.
          readinessProbe:
            httpGet: {path: /readyz, port: https, scheme: HTTPS}
            periodSeconds: 5
          livenessProbe:
            httpGet: {path: /healthz, port: https, scheme: HTTPS}
            periodSeconds: 10
            failureThreshold: 6
        - name: tls-proxy
          image: sprung-proxy:latest
          args: ["-c", "/etc/sprung/proxy/nginx.conf"]
          ports:
            - {name: https, containerPort: 8443}
          volumeMounts:
            - {name: proxy-config, mountPath: /etc/sprung/proxy, readOnly: true}
            - {name: proxy-tls, mountPath: /etc/sprung/tls, readOnly: true}
          resources:
            requests: {cpu: 50m, memory: 32Mi}
            limits: {cpu: 500m, memory: 128Mi}
          readinessProbe:
            tcpSocket: {port: https}
            periodSeconds: 5
          livenessProbe:
            tcpSocket: {port: https}
            periodSeconds: 10
      volumes:
        - name: db-secret
          secret: {secretName: sprung-db}
        - name: proxy-config
          configMap: {name: sprung-coordinator-proxy}
        - name: proxy-tls
          secret: {secretName: sprung-coordinator-tls, defaultMode: 0440}
---
# At most one coordinator down at a time for voluntary disruptions (drains, upgrades).
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: sprung-coordinator
  labels: {app.kubernetes.io/name: sprung-coordinator, app.kubernetes.io/part-of: sprung}
spec:
  minAvailable: 1
  selector:
    matchLabels: {app.kubernetes.io/name: sprung-coordinator}
---
# The sidecar's configuration: TLS on 8443 in front of the coordinator's loopback HTTP port.
apiVersion: v1
kind: ConfigMap
metadata:
  name: sprung-coordinator-proxy
  labels: {app.kubernetes.io/name: sprung-coordinator, app.kubernetes.io/part-of: sprung}
data:
  nginx.conf: |
    worker_processes 1;
    pid /tmp/nginx.pid;
    error_log /dev/stderr warn;
    events { worker_connections 1024; }
    http {
      access_log /dev/stdout;
      client_body_temp_path /tmp/nginx-body;
      proxy_temp_path /tmp/nginx-proxy;
      fastcgi_temp_path /tmp/nginx-fastcgi;
      uwsgi_temp_path /tmp/nginx-uwsgi;
      scgi_temp_path /tmp/nginx-scgi;
      server {
        listen 8443 ssl;
        ssl_certificate /etc/sprung/tls/tls.crt;
        ssl_certificate_key /etc/sprung/tls/tls.key;
        ssl_protocols TLSv1.2 TLSv1.3;
        location / {
          proxy_pass http://127.0.0.1:8080;
          proxy_http_version 1.1;
          proxy_buffering off;
          proxy_read_timeout 1h;
          proxy_set_header Host $host;
          proxy_set_header X-Forwarded-Proto https;
        }
      }
    }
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
    - {name: https, port: 8443, targetPort: https}
