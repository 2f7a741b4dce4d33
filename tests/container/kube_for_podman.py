#!/usr/bin/python3
"""deploy/k8s as `podman kube play` (podman 4.3, Debian 12) runs it, for tests/container/test_kube_play.sh.

    kube_for_podman.py K8S_DIR SECRETS_YAML EXPERIMENT_TEXTPROTO OUT_DIR

Reads the resources of K8S_DIR/kustomization.yaml in order, plus the Secrets printed by
deploy/k8s/make-secret.sh, applies the kustomization's labels (as `kubectl apply -k` would) and
writes into OUT_DIR:

  secret-NAME.yaml  each Secret as podman 4.3 mounts it right: `podman secret create NAME FILE` of
               the Secret with its `data` decoded (podman 4.3 mounts a Secret's `data` values still
               base64-encoded and ignores `stringData`, but mounts a podman secret's decoded values as
               they are: the bytes Kubernetes mounts);
  all.yaml     every other object podman runs: ConfigMap, PVC, the master Job's pod template as a
               Pod named after the Job, the workers' Deployment;
  master.yaml  ConfigMap + the master Pod again: what the Job controller does when a pod ends with an
               exit code its podFailurePolicy ignores (a new pod of the same template);
  changes.txt  one line per object or field podman 4.3 does not run, and what the test does instead.

The only edit to an object is the ConfigMap's experiment (EXPERIMENT_TEXTPROTO: the test's smoke
experiment, as a user edits configmap.yaml). Everything else is as written in deploy/k8s: this
script only re-packages what podman has no kind for (Job) and leaves out what it ignores (Service).
"""
import base64
import copy
import os
import sys

import yaml

# Kinds podman 4.3 `kube play` runs. It creates nothing for the others and says so only at info level.
PLAYED_KINDS = {"Pod", "Deployment", "PersistentVolumeClaim", "ConfigMap"}

# Fields podman 4.3 reads but does not apply, found by playing the manifests and inspecting the
# containers (test_kube_play.sh checks the fields it does apply). (kind, path) -> what instead.
NOT_APPLIED = [
    ("Job", "spec.podFailurePolicy, backoffLimit, completions, parallelism",
     "no Job controller: the test plays the pod template as a Pod and, after the exit code the "
     "policy ignores (75), plays a new pod as the controller would (master.yaml)"),
    ("Pod", "terminationGracePeriodSeconds",
     "podman stops with its own 10 s; the test stops the master with the manifest's 60 s (podman stop "
     "-t 60 on its container, then the pod: podman pod stop would take the network down under it)"),
    ("Pod", "securityContext.fsGroup",
     "podman chowns a new named volume to the container's user instead (the run directory is writable either way)"),
    ("Container", "readinessProbe", "not run (podman 4.3 turns only livenessProbe into a healthcheck)"),
    ("Container", "resources.requests", "no scheduler: requests are ignored (limits are applied)"),
    ("Secret", "data",
     "podman 4.3 would mount the base64 text itself, not the bytes it encodes (and ignores stringData): "
     "the test stores each Secret decoded as a podman secret (secret-NAME.yaml)"),
    ("Volume", "secret.defaultMode",
     "the Secret's files are mounted 0644 root-owned instead of 0440 (read-only mount; readable by user 10001 either way)"),
]


def load_all(path):
    with open(path) as f:
        return [d for d in yaml.safe_load_all(f) if d]


def main(k8s_dir, secrets_yaml, experiment, out_dir):
    kustomization = load_all(os.path.join(k8s_dir, "kustomization.yaml"))[0]
    labels = {}
    for entry in kustomization.get("labels") or []:
        labels.update(entry.get("pairs") or {})
    objects = []
    for resource in kustomization["resources"]:
        objects += load_all(os.path.join(k8s_dir, resource))
    objects = load_all(secrets_yaml) + objects
    with open(experiment) as f:
        experiment_text = f.read()

    os.makedirs(out_dir, exist_ok=True)
    played, changes, master_pod, config_map = [], [], None, None
    for obj in objects:
        obj = copy.deepcopy(obj)
        kind, name = obj["kind"], obj["metadata"]["name"]
        obj["metadata"].setdefault("labels", {}).update(labels)
        if kind == "ConfigMap" and name == "evosig-config":
            obj["data"]["experiment.textproto"] = experiment_text
            changes.append(f"ConfigMap {name}: experiment.textproto replaced by the test's experiment")
            config_map = obj
        if kind == "Job":
            template = obj["spec"]["template"]
            pod = {"apiVersion": "v1", "kind": "Pod",
                   "metadata": {"name": name, "labels": dict(template["metadata"].get("labels") or {}, **labels)},
                   "spec": template["spec"]}
            played.append(pod)
            master_pod = pod
            changes.append(f"Job {name}: its pod template played as Pod {name} (podman 4.3 runs no Job)")
            continue
        if kind == "Secret":
            decoded = dict(obj.get("stringData") or {})
            for key, value in (obj.get("data") or {}).items():
                decoded[key] = base64.b64decode(value).decode("ascii")  # z85 key files: text
            obj.pop("stringData", None)
            obj["data"] = decoded
            with open(os.path.join(out_dir, f"secret-{name}.yaml"), "w") as f:
                yaml.safe_dump(obj, f, sort_keys=False)
            changes.append(f"Secret {name}: stored decoded as podman secret {name} (secret-{name}.yaml)")
            continue
        if kind == "Service":
            changes.append(f"Service {name}: left out (podman 4.3 runs no Service); the master Pod is named "
                           f"{name} and the network's DNS (aardvark) resolves that name for the workers")
            continue
        if kind not in PLAYED_KINDS:
            changes.append(f"{kind} {name}: left out (podman 4.3 runs no {kind})")
            continue
        played.append(obj)
    if master_pod is None or config_map is None:
        sys.exit("kube_for_podman: need the Job evosig-master and the ConfigMap evosig-config")
    for kind, field, instead in NOT_APPLIED:
        changes.append(f"{kind} {field}: not applied by podman 4.3; {instead}")

    with open(os.path.join(out_dir, "all.yaml"), "w") as f:
        yaml.safe_dump_all(played, f, sort_keys=False)
    with open(os.path.join(out_dir, "master.yaml"), "w") as f:
        yaml.safe_dump_all([config_map, master_pod], f, sort_keys=False)
    with open(os.path.join(out_dir, "changes.txt"), "w") as f:
        f.write("\n".join(changes) + "\n")


if __name__ == "__main__":
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    main(*sys.argv[1:])
