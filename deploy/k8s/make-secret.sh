#!/usr/bin/env bash
# Generates the CURVE key pairs and prints the two Kubernetes Secrets (see secret.example.yaml):
#   deploy/k8s/make-secret.sh [path/to/evosig-worker] | kubectl apply -f -
# Keep a copy of the output somewhere safe (it holds secret keys) if you want to re-create them.
# With an existing key directory (KEY_DIR holding master.key, master.pub, worker.key, worker.pub,
# e.g. from an earlier run) the keys are reused instead of generated.
set -euo pipefail
worker_bin=${1:-$(command -v evosig-worker || echo build/worker/evosig-worker)}
dir=${KEY_DIR:-}
if [ -z "$dir" ]; then
  dir=$(mktemp -d)
  trap 'rm -rf "$dir"' EXIT
  "$worker_bin" keygen --out "$dir/master" >&2
  "$worker_bin" keygen --out "$dir/worker" >&2
fi
for f in master.key master.pub worker.key worker.pub; do
  [ -s "$dir/$f" ] || { echo "make-secret: $dir/$f missing" >&2; exit 1; }
done
b64() { base64 -w0 < "$1"; }
cat <<YAML
apiVersion: v1
kind: Secret
metadata:
  name: evosig-master-curve
  labels:
    app.kubernetes.io/name: evosig
type: Opaque
data:
  master.key: $(b64 "$dir/master.key")
  master.pub: $(b64 "$dir/master.pub")
  authorized-worker.pub: $(b64 "$dir/worker.pub")
---
apiVersion: v1
kind: Secret
metadata:
  name: evosig-worker-curve
  labels:
    app.kubernetes.io/name: evosig
type: Opaque
data:
  master.pub: $(b64 "$dir/master.pub")
  worker.key: $(b64 "$dir/worker.key")
YAML
