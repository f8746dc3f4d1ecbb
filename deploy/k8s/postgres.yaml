# PostgreSQL for clusters without a managed database. Point the sprung-db Secret's url at your
# own server instead and skip this file when you have one.
apiVersion: v1
kind: Secret
metadata:
  name: sprung-db
type: Opaque
stringData:
  url: "postgresql://sprung@sprung-postgres:5432/sprung"
  password: "change-me"
---
apiVersion: apps/v1
kind: StatefulSet
metadata:
  name: sprung-postgres
  labels: {app.kubernetes.io/name: sprung-postgres, app.kubernetes.io/part-of: sprung}
spec:
  serviceName: sprung-postgres
  replicas: 1
  selector:
    matchLabels: {app.kubernetes.io/name: sprung-postgres}
  template:
    metadata:
      labels: {app.kubernetes.io/name: sprung-postgres, app.kubernetes.io/part-of: sprung}
    spec:
      containers:
        - name: postgres
          image: postgres:15
          env:
            - {name: POSTGRES_USER, value: sprung}
            - {name: POSTGRES_DB, value: sprung}
            - name: POSTGRES_PASSWORD
              valueFrom:
                secretKeyRef: {name: sprung-db, key: password}
            - {name: PGDATA, value: /var/lib/postgresql/data/pgdata}
          ports:
            - {name: postgres, containerPort: 5432}
          resources:
            requests: {cpu: 500m, memory: 512Mi}
            limits: {cpu: "2", memory: 2Gi}
          readinessProbe:
            exec: {command: ["pg_isready", "-U", "sprung", "-d", "sprung"]}
            periodSeconds: 5
          livenessProbe:
            exec: {command: ["pg_isready", "-U", "sprung", "-d", "sprung"]}
            periodSeconds: 20
          volumeMounts:
            - {name: data, mountPath: /var/lib/postgresql/data}
  volumeClaimTemplates:
    - metadata: {name: data}
      spec:
        accessModes: ["ReadWriteOnce"]
        resources:
          requests: {storage: 10Gi}
---
apiVersion: v1
kind: Service
metadata:
  name: sprung-postgres
spec:
  clusterIP: None
  selector: {app.kubernetes.io/name: sprung-postgres}
  ports:
    - {name: postgres, port: 5432, targetPort: postgres}
