# Workers: a Deployment behind a headless Service, so DNS returns every pod's address and the
# coordinator (dns:///sprung-worker:7071, gRPC round_robin) spreads batches over all of them.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: sprung-worker
  labels: {app.kubernetes.io/name: sprung-worker, app.kubernetes.io/part-of: sprung}
spec:
  replicas: 2
  selector:
    matchLabels: {app.kubernetes.io/name: sprung-worker}
  template:
    metadata:
      labels: {app.kubernetes.io/name: sprung-worker, app.kubernetes.io/part-of: sprung}
    spec:
      securityContext: {runAsNonRoot: true, runAsUser: 10001}
      containers:
        - name: worker
          image: sprung-worker:latest
          args: ["--listen", "0.0.0.0:7071"]
          ports:
            - {name: grpc, containerPort: 7071}
          resources:
            requests: {cpu: "1", memory: 256Mi}
            limits: {cpu: "2", memory: 1Gi}
          readinessProbe:
            grpc: {port: 7071}
            periodSeconds: 5
          livenessProbe:
            grpc: {port: 7071}
            periodSeconds: 10
            failureThreshold: 3
      terminationGracePeriodSeconds: 20
---
apiVersion: v1
kind: Service
metadata:
  name: sprung-worker
  labels: {app.kubernetes.io/name: sprung-worker, app.kubernetes.io/part-of: sprung}
spec:
  clusterIP: None
  selector: {app.kubernetes.io/name: sprung-worker}
  ports:
    - {name: grpc, port: 7071, targetPort: grpc}
---
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: sprung-worker
spec:
  scaleTargetRef: {apiVersion: apps/v1, kind: Deployment, name: sprung-worker}
  minReplicas: 2
  maxReplicas: 32
  metrics:
    - type: Resource
      resource:
        name: cpu
        target: {type: Utilization, averageUtilization: 70}
