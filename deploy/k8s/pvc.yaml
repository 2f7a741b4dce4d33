# The run directory (config, checkpoints, results, logs, keys). Only the master mounts it; workers
# are stateless. ReadWriteOnce is enough because the master is a single pod.
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: evosig-run
  labels:
    app.kubernetes.io/name: evosig
spec:
  accessModes: ["ReadWriteOnce"]
  resources:
    requests:
      storage: 5Gi
