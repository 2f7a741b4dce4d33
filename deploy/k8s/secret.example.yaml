# CURVE keys: a TEMPLATE only. Generate the real Secrets with deploy/k8s/make-secret.sh (it runs
# `evosig-worker keygen` for the master and the workers) and apply its output; never commit real keys.
# Two Secrets so that each pod mounts only what it needs:
#   evosig-master-curve: master.key (the master's secret key), master.pub, and one
#                        authorized-NAME.pub per worker key the master accepts (copied by the master
#                        pod into RUN_DIR/keys/authorized/NAME.pub)
#   evosig-worker-curve: master.pub (whom to trust) and worker.key (the workers' secret key)
# Values are the files' contents (z85 text); under `data:` they would be base64 of the same bytes.
apiVersion: v1
kind: Secret
metadata:
  name: evosig-master-curve
  labels:
    app.kubernetes.io/name: evosig
type: Opaque
stringData:
  master.key: "REPLACE-with-make-secret.sh"
  master.pub: "REPLACE-with-make-secret.sh"
  authorized-worker.pub: "REPLACE-with-make-secret.sh"
---
apiVersion: v1
kind: Secret
metadata:
  name: evosig-worker-curve
  labels:
    app.kubernetes.io/name: evosig
type: Opaque
stringData:
  master.pub: "REPLACE-with-make-secret.sh"
  worker.key: "REPLACE-with-make-secret.sh"
