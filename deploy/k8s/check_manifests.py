#!/usr/bin/python3
"""Static checks of evosig's Kubernetes manifests and Dockerfile (no cluster, no Docker engine needed).

    /usr/bin/python3 deploy/k8s/check_manifests.py [--build BUILD_DIR]

Manifests (every deploy/k8s/*.yaml, all documents): valid YAML; apiVersion/kind known and matching;
metadata.name a DNS-1123 name; per kind the fields the API server requires (pod templates:
containers with name and image, container ports, volumeMounts that name declared volumes, one
source per volume, restartPolicy allowed for the controller, podFailurePolicy only with Never;
Deployment selector matching the template labels; Service ports, a selector that matches a pod
template and a targetPort the pod declares; PVC access modes and storage request; ConfigMap keys and
Secret items that exist; kustomization resources that exist) and evosig's own contract (master
grace period >= 60 s and run-or-resume, workers connecting to the master Service's port).

Dockerfile (deploy/docker/Dockerfile): the stages build and runtime start from debian:12-slim
(directly or as the default of ARG BASE); the two targets, prebuilt and the last (default) one, are
the runtime stage plus only a COPY of the programs (from a build context, from the build stage); the
build stage runs
deploy/install-deps.sh, no package list of its own in the build stage; with --build, the runtime
stage's RUNTIME_PACKAGES equals the Debian packages providing the libraries the binaries link
directly (objdump NEEDED -> ldd path -> dpkg -S), plus the report's Python packages.

Prints one line per problem and exits 1 if there is any, else prints OK lines and exits 0.
"""
import argparse
import os
import re
import shlex
import subprocess
import sys

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
API_VERSIONS = {
    "ConfigMap": "v1", "Secret": "v1", "Service": "v1", "PersistentVolumeClaim": "v1", "Namespace": "v1",
    "Job": "batch/v1", "Deployment": "apps/v1", "Kustomization": "kustomize.config.k8s.io/v1beta1",
}
DNS1123_SUBDOMAIN = re.compile(r"^[a-z0-9]([-a-z0-9.]*[a-z0-9])?$")
DNS1123_LABEL = re.compile(r"^[a-z0-9]([-a-z0-9]*[a-z0-9])?$")
CONFIG_KEY = re.compile(r"^[-._a-zA-Z0-9]+$")
VOLUME_SOURCES = {"persistentVolumeClaim", "configMap", "secret", "emptyDir", "hostPath", "projected",
                  "downwardAPI", "nfs", "csi", "ephemeral"}
# What the report needs besides the binaries' libraries: its interpreter and modules, and three.js;
# python3-munkres settles fonttools' `python3-scipy | python3-munkres` without scipy (and the g++
# that scipy's pythran brings).
REPORT_PYTHON = {"python3", "python3-numpy", "python3-matplotlib", "python3-munkres", "libjs-three"}

problems = []


def problem(where, msg):
    problems.append(f"{where}: {msg}")


def load_manifests():
    docs = []
    for name in sorted(os.listdir(HERE)):
        if not name.endswith((".yaml", ".yml")):
            continue
        path = os.path.join(HERE, name)
        try:
            with open(path) as f:
                for i, doc in enumerate(yaml.safe_load_all(f)):
                    if doc is None:
                        continue
                    if not isinstance(doc, dict):
                        problem(f"{name}#{i}", "a document is not a mapping")
                        continue
                    docs.append((f"{name}#{i}", name, doc))
        except yaml.YAMLError as e:
            problem(name, f"invalid YAML: {e}")
    return docs


def req(obj, path, where, kind=None):
    """Returns obj[path...] or records a problem."""
    cur = obj
    for key in path.split("."):
        if not isinstance(cur, dict) or key not in cur:
            problem(where, f"missing {path}")
            return None
        cur = cur[key]
    if kind is not None and not isinstance(cur, kind):
        problem(where, f"{path} must be a {kind.__name__ if isinstance(kind, type) else kind}")
        return None
    return cur


def check_metadata(where, doc):
    kind = doc.get("kind")
    api = doc.get("apiVersion")
    if kind not in API_VERSIONS:
        problem(where, f"unknown kind {kind!r}")
        return False
    if api != API_VERSIONS[kind]:
        problem(where, f"{kind} needs apiVersion {API_VERSIONS[kind]}, got {api!r}")
    if kind == "Kustomization":
        return True
    name = req(doc, "metadata.name", where, str)
    if name is not None and (not DNS1123_SUBDOMAIN.match(name) or len(name) > 253):
        problem(where, f"metadata.name {name!r} is not a DNS-1123 name")
    if kind in ("Service", "Job", "Deployment") and name and (not DNS1123_LABEL.match(name) or len(name) > 63):
        problem(where, f"{kind} name {name!r} must be a DNS-1123 label (<= 63)")
    labels = doc.get("metadata", {}).get("labels", {}) or {}
    if not isinstance(labels, dict) or not all(isinstance(v, str) for v in labels.values()):
        problem(where, "metadata.labels values must be strings")
    return True


def check_pod_template(where, controller, spec, objects):
    """spec = the controller's .spec; returns the pod spec (or None)."""
    tmpl = req(spec, "template", where, dict)
    if tmpl is None:
        return None
    labels = (tmpl.get("metadata") or {}).get("labels") or {}
    pod = req(tmpl, "spec", where, dict)
    if pod is None:
        return None
    containers = req(pod, "containers", where, list)
    if not containers:
        problem(where, "spec.template.spec.containers must be a non-empty list")
        return pod
    volumes = pod.get("volumes") or []
    vol_names = set()
    for v in volumes:
        vname = v.get("name")
        if not vname or not DNS1123_LABEL.match(vname):
            problem(where, f"volume without a valid name: {v}")
            continue
        if vname in vol_names:
            problem(where, f"volume {vname} declared twice")
        vol_names.add(vname)
        sources = [k for k in v if k != "name"]
        if len(sources) != 1 or sources[0] not in VOLUME_SOURCES:
            problem(where, f"volume {vname} needs exactly one known source, has {sources}")
            continue
        src = sources[0]
        body = v[src] or {}
        if src == "persistentVolumeClaim":
            claim = body.get("claimName")
            if ("PersistentVolumeClaim", claim) not in objects:
                problem(where, f"volume {vname}: no PersistentVolumeClaim {claim!r} in the manifests")
        elif src in ("configMap", "secret"):
            ref_kind = "ConfigMap" if src == "configMap" else "Secret"
            ref = body.get("name") if src == "configMap" else body.get("secretName")
            target = objects.get((ref_kind, ref))
            if target is None:
                problem(where, f"volume {vname}: no {ref_kind} {ref!r} in the manifests")
            else:
                keys = set((target.get("data") or {}).keys()) | set((target.get("stringData") or {}).keys())
                for item in body.get("items") or []:
                    if item.get("key") not in keys:
                        problem(where, f"volume {vname}: {ref_kind} {ref} has no key {item.get('key')!r}")
                    if not item.get("path") or item["path"].startswith("/") or ".." in item["path"].split("/"):
                        problem(where, f"volume {vname}: item path {item.get('path')!r} must be relative")
            mode = body.get("defaultMode")
            if mode is not None and not (isinstance(mode, int) and 0 <= mode <= 0o777):
                problem(where, f"volume {vname}: defaultMode {mode!r} must be an int in [0, 0777]")
    names = set()
    for c in containers:
        cname = c.get("name")
        if not isinstance(cname, str) or not DNS1123_LABEL.match(cname):
            problem(where, f"container without a valid name: {cname!r}")
        elif cname in names:
            problem(where, f"container name {cname} used twice")
        names.add(cname)
        if not isinstance(c.get("image"), str) or not c["image"]:
            problem(where, f"container {cname}: missing image")
        for key in ("command", "args"):
            if key in c and not (isinstance(c[key], list) and all(isinstance(a, str) for a in c[key])):
                problem(where, f"container {cname}: {key} must be a list of strings (quote numbers)")
        port_names = set()
        for p in c.get("ports") or []:
            cp = p.get("containerPort")
            if not isinstance(cp, int) or not 1 <= cp <= 65535:
                problem(where, f"container {cname}: containerPort {cp!r} must be an int in 1..65535")
            if "name" in p:
                if not re.match(r"^[a-z0-9]([-a-z0-9]*[a-z0-9])?$", p["name"]) or len(p["name"]) > 15:
                    problem(where, f"container {cname}: port name {p['name']!r} invalid (<= 15 chars)")
                port_names.add(p["name"])
            if p.get("protocol", "TCP") not in ("TCP", "UDP", "SCTP"):
                problem(where, f"container {cname}: bad protocol {p.get('protocol')!r}")
        mounts = set()
        for m in c.get("volumeMounts") or []:
            if m.get("name") not in vol_names:
                problem(where, f"container {cname}: volumeMount {m.get('name')!r} names no declared volume")
            mp = m.get("mountPath")
            if not isinstance(mp, str) or not mp.startswith("/"):
                problem(where, f"container {cname}: mountPath {mp!r} must be absolute")
            elif mp in mounts:
                problem(where, f"container {cname}: mountPath {mp} used twice")
            mounts.add(mp)
        for e in c.get("env") or []:
            if not isinstance(e.get("name"), str):
                problem(where, f"container {cname}: env entry without name")
            if "value" in e and not isinstance(e["value"], str):
                problem(where, f"container {cname}: env {e.get('name')} value must be a string")
        for probe in ("readinessProbe", "livenessProbe", "startupProbe"):
            if probe in c:
                handlers = [k for k in ("exec", "httpGet", "tcpSocket", "grpc") if k in c[probe]]
                if len(handlers) != 1:
                    problem(where, f"container {cname}: {probe} needs exactly one handler")
        c["_port_names"] = port_names
    used = {m.get("name") for c in containers for m in c.get("volumeMounts") or []}
    for unused in vol_names - used:
        problem(where, f"volume {unused} is declared but mounted by no container")
    restart = pod.get("restartPolicy", "Always")
    allowed = {"Deployment": {"Always"}, "Job": {"Never", "OnFailure"}}[controller]
    if restart not in allowed:
        problem(where, f"{controller} pods need restartPolicy in {sorted(allowed)}, got {restart}")
    grace = pod.get("terminationGracePeriodSeconds")
    if grace is not None and (not isinstance(grace, int) or grace < 0):
        problem(where, "terminationGracePeriodSeconds must be a non-negative int")
    pod["_labels"] = labels
    return pod


def selector_matches(selector, labels):
    return bool(selector) and all(labels.get(k) == v for k, v in selector.items())


def check_all(docs):
    objects = {}
    for where, _, doc in docs:
        key = (doc.get("kind"), (doc.get("metadata") or {}).get("name"))
        if key in objects and key[0] != "Kustomization":
            problem(where, f"{key[0]} {key[1]} defined twice")
        objects[key] = doc
    pods = {}  # (kind, name) -> pod spec
    for where, fname, doc in docs:
        if not check_metadata(where, doc):
            continue
        kind = doc["kind"]
        name = (doc.get("metadata") or {}).get("name")
        if kind == "Deployment":
            spec = req(doc, "spec", where, dict) or {}
            if "replicas" in spec and (not isinstance(spec["replicas"], int) or spec["replicas"] < 0):
                problem(where, "spec.replicas must be a non-negative int")
            pod = check_pod_template(where, "Deployment", spec, objects)
            sel = (spec.get("selector") or {}).get("matchLabels")
            if not sel:
                problem(where, "spec.selector.matchLabels is required")
            elif pod is not None and not selector_matches(sel, pod["_labels"]):
                problem(where, "spec.selector.matchLabels does not match spec.template.metadata.labels")
            if pod is not None:
                pods[(kind, name)] = pod
        elif kind == "Job":
            spec = req(doc, "spec", where, dict) or {}
            if "selector" in spec and not spec.get("manualSelector"):
                problem(where, "a Job sets no selector unless manualSelector is true (the API generates it)")
            for k in ("completions", "parallelism", "backoffLimit"):
                if k in spec and (not isinstance(spec[k], int) or spec[k] < 0):
                    problem(where, f"spec.{k} must be a non-negative int")
            pod = check_pod_template(where, "Job", spec, objects)
            pfp = spec.get("podFailurePolicy")
            if pfp is not None and pod is not None:
                if pod.get("restartPolicy") != "Never":
                    problem(where, "podFailurePolicy requires restartPolicy: Never")
                cnames = {c.get("name") for c in pod.get("containers", [])}
                for rule in pfp.get("rules") or []:
                    if rule.get("action") not in ("FailJob", "Ignore", "Count", "FailIndex"):
                        problem(where, f"podFailurePolicy action {rule.get('action')!r} unknown")
                    if ("onExitCodes" in rule) == ("onPodConditions" in rule):
                        problem(where, "a podFailurePolicy rule needs exactly one of onExitCodes / onPodConditions")
                    oec = rule.get("onExitCodes")
                    if oec:
                        if oec.get("containerName") and oec["containerName"] not in cnames:
                            problem(where, f"podFailurePolicy names unknown container {oec['containerName']}")
                        if oec.get("operator") not in ("In", "NotIn") or not oec.get("values"):
                            problem(where, "onExitCodes needs operator In/NotIn and values")
                        elif oec["operator"] == "In" and 0 in oec["values"]:
                            problem(where, "onExitCodes with operator In must not list 0")
            if pod is not None:
                pods[(kind, name)] = pod
        elif kind == "Service":
            spec = req(doc, "spec", where, dict) or {}
            ports = spec.get("ports")
            if not ports:
                problem(where, "spec.ports is required")
            sel = spec.get("selector") or {}
            doc["_ports"] = ports or []
            doc["_selector"] = sel
        elif kind == "PersistentVolumeClaim":
            spec = req(doc, "spec", where, dict) or {}
            modes = spec.get("accessModes") or []
            if not modes or any(m not in ("ReadWriteOnce", "ReadOnlyMany", "ReadWriteMany", "ReadWriteOncePod") for m in modes):
                problem(where, f"spec.accessModes invalid: {modes}")
            storage = (((spec.get("resources") or {}).get("requests")) or {}).get("storage")
            if not isinstance(storage, str) or not re.match(r"^\d+(\.\d+)?(Ki|Mi|Gi|Ti|Pi|k|M|G|T|P)?$", storage):
                problem(where, f"spec.resources.requests.storage invalid: {storage!r}")
        elif kind in ("ConfigMap", "Secret"):
            for section in ("data", "stringData", "binaryData"):
                for k, v in (doc.get(section) or {}).items():
                    if not CONFIG_KEY.match(k):
                        problem(where, f"{section} key {k!r} invalid")
                    if not isinstance(v, str):
                        problem(where, f"{section}.{k} must be a string")
            if kind == "ConfigMap" and "stringData" in doc:
                problem(where, "ConfigMap has no stringData (use data)")
        elif kind == "Kustomization":
            for r in doc.get("resources") or []:
                if not os.path.exists(os.path.join(HERE, r)):
                    problem(where, f"resource {r} does not exist")

    # Services: selector matches a pod template; targetPort exists there.
    for where, _, doc in docs:
        if doc.get("kind") != "Service":
            continue
        selected = [(k, p) for k, p in pods.items() if selector_matches(doc.get("_selector"), p["_labels"])]
        if not selected:
            problem(where, f"selector {doc.get('_selector')} matches no pod template")
        for p in doc.get("_ports", []):
            if not isinstance(p.get("port"), int) or not 1 <= p["port"] <= 65535:
                problem(where, f"port {p.get('port')!r} must be an int in 1..65535")
            tp = p.get("targetPort", p.get("port"))
            for _, pod in selected:
                if isinstance(tp, str):
                    ok = any(tp in c["_port_names"] for c in pod["containers"])
                else:
                    ok = any(tp == cp.get("containerPort") for c in pod["containers"] for cp in c.get("ports") or [])
                if not ok:
                    problem(where, f"targetPort {tp!r} is not a port of the selected pods")
    return objects, pods


def check_evosig_contract(objects, pods):
    master = pods.get(("Job", "evosig-master"))
    workers = pods.get(("Deployment", "evosig-worker"))
    service = objects.get(("Service", "evosig-master"))
    if master is None or workers is None or service is None:
        problem("contract", "need Job evosig-master, Deployment evosig-worker and Service evosig-master")
        return
    if (master.get("terminationGracePeriodSeconds") or 30) < 60:
        problem("contract", "the master needs terminationGracePeriodSeconds >= 60 (it checkpoints on SIGTERM)")
    script = " ".join(sum((c.get("command", []) + c.get("args", []) for c in master["containers"]), []))
    for needle in ("resume", "run --config", "config.textproto", "--curve", "trap", "exit 75"):
        if needle not in script:
            problem("contract", f"the master's command lacks {needle!r} (run-or-resume, CURVE, signal forwarding)")
    for c in master["containers"]:
        if c.get("command", [])[:2] == ["/bin/bash", "-c"] and c.get("args"):
            r = subprocess.run(["bash", "-n"], input=c["args"][0], capture_output=True, text=True)
            if r.returncode != 0:
                problem("contract", f"the master's bash script does not parse: {r.stderr.strip()}")
    job = objects[("Job", "evosig-master")]
    codes = [v for r in (job["spec"].get("podFailurePolicy") or {}).get("rules", [])
             for v in (r.get("onExitCodes") or {}).get("values", []) if r.get("action") == "Ignore"]
    if 75 not in codes:
        problem("contract", "the Job's podFailurePolicy must Ignore exit code 75 (checkpointed, unfinished)")
    ports = {p.get("port") for p in service.get("spec", {}).get("ports", [])}
    wargs = workers["containers"][0].get("args", [])
    if "--connect" not in wargs:
        problem("contract", "workers need --connect")
    else:
        ep = wargs[wargs.index("--connect") + 1]
        m = re.match(r"^tcp://([^:/]+):(\d+)$", ep)
        if not m or m.group(1) != "evosig-master" or int(m.group(2)) not in ports:
            problem("contract", f"workers connect to {ep}, not to the Service evosig-master on {sorted(ports)}")
    for flag in ("--master-key", "--key"):
        if flag not in wargs:
            problem("contract", f"workers need {flag} (CURVE)")
    mounts = {m["mountPath"] + "/" for c in workers["containers"] for m in c.get("volumeMounts", [])}
    for flag in ("--master-key", "--key"):
        if flag in wargs:
            path = wargs[wargs.index(flag) + 1]
            if not any(path.startswith(mp) for mp in mounts):
                problem("contract", f"worker {flag} {path} is on no mounted volume")
    if any("/data" in (m.get("mountPath") or "") for c in workers["containers"] for m in c.get("volumeMounts", [])):
        problem("contract", "workers are stateless: they must not mount the run directory")


def dockerfile_runtime_packages(text):
    m = re.search(r'ARG RUNTIME_PACKAGES="([^"]*)"', text)
    return set(m.group(1).split()) if m else None


def check_dockerfile(build_dir):
    path = os.path.join(REPO, "deploy", "docker", "Dockerfile")
    where = "deploy/docker/Dockerfile"
    try:
        text = open(path).read()
    except OSError as e:
        problem(where, f"cannot read: {e}")
        return
    preamble, *stages = re.split(r"(?m)^FROM ", text)
    named = {}
    for s in stages:
        m = re.match(r"(\S+)(?: AS (\S+))?", s)
        named[m.group(2) or "(the image)"] = (m.group(1), s)
    if [n for n in named if n not in ("build", "runtime", "prebuilt", "(the image)")] or len(named) != len(stages) \
            or set(named) != {"build", "runtime", "prebuilt", "(the image)"} or "AS" in stages[-1].split("\n")[0]:
        problem(where, "needs the stages build, runtime, prebuilt and an unnamed last one (the default target), "
                       f"has {[s.splitlines()[0] for s in stages]}")
        return
    # build and runtime start from the same Debian 12: debian:12-slim, or ${BASE} defaulting to it (the
    # base build-image.sh makes with debootstrap when no registry is reachable).
    base_default = re.search(r"(?m)^ARG BASE=(\S+)$", preamble)
    if base_default and base_default.group(1) != "debian:12-slim":
        problem(where, f"ARG BASE must default to debian:12-slim, not {base_default.group(1)}")
    for name in ("build", "runtime"):
        image = named[name][0]
        if image != "debian:12-slim" and not (image == "${BASE}" and base_default):
            problem(where, f"stage {name} does not start FROM debian:12-slim (or ${{BASE}} defaulting to it)")
    build, runtime = named["build"][1], named["runtime"][1]
    # Both targets are the runtime stage plus the programs: compiled (the default), or a build tree's.
    for name, source in (("(the image)", "build"), ("prebuilt", "binaries")):
        image, text_of = named[name]
        body = [l for l in text_of.splitlines()[1:] if l.strip() and not l.startswith("#")]
        if image != "runtime" or body != [f"COPY --from={source} {'/out/' if source == 'build' else '/'} /"]:
            problem(where, f"stage {name} must be FROM runtime with only COPY --from={source}")
    if "install-deps.sh" not in build or not re.search(r"(?m)^RUN .*install-deps\.sh", build):
        problem(where, "the build stage must RUN deploy/install-deps.sh")
    if re.search(r"apt-get install", build):
        problem(where, "the build stage installs packages itself; keep them in deploy/install-deps.sh")
    for target in ("evosig-master", "evosig-worker"):
        if target not in build:
            problem(where, f"the build stage does not build {target}")
    pkgs = dockerfile_runtime_packages(runtime)
    if pkgs is None:
        problem(where, 'the runtime stage needs ARG RUNTIME_PACKAGES="..."')
        return
    if "$RUNTIME_PACKAGES" not in runtime:
        problem(where, "RUNTIME_PACKAGES is not installed")
    missing_py = REPORT_PYTHON - pkgs
    if missing_py:
        problem(where, f"runtime lacks the report's {sorted(missing_py)}")
    # The build stage's packages must come from install-deps.sh, which must be a list we can read.
    deps = open(os.path.join(REPO, "deploy", "install-deps.sh")).read()
    if "PACKAGES=(" not in deps:
        problem("deploy/install-deps.sh", "no PACKAGES=( ... ) list")
    if build_dir:
        check_linked_packages(build_dir, pkgs, where)


def check_linked_packages(build_dir, pkgs, where):
    binaries = [os.path.join(build_dir, "master", "evosig-master"), os.path.join(build_dir, "worker", "evosig-worker")]
    needed_pkgs = {}
    for b in binaries:
        if not os.access(b, os.X_OK):
            problem(where, f"--build: {b} missing")
            return
        dyn = subprocess.run(["objdump", "-p", b], capture_output=True, text=True).stdout
        needed = set(re.findall(r"NEEDED\s+(\S+)", dyn))
        paths = {}
        for line in subprocess.run(["ldd", b], capture_output=True, text=True).stdout.splitlines():
            m = re.match(r"\s*(\S+) => (\S+)", line)
            if m:
                paths[m.group(1)] = m.group(2)
        for so in needed:
            if so not in paths:
                problem(where, f"{os.path.basename(b)} needs {so}, which ldd does not resolve")
                continue
            pkg = dpkg_owner(paths[so])
            if pkg is None:
                problem(where, f"no Debian package owns {paths[so]} ({so})")
                continue
            needed_pkgs.setdefault(pkg, set()).add(so)
    for pkg, sos in sorted(needed_pkgs.items()):
        if pkg not in pkgs:
            problem(where, f"RUNTIME_PACKAGES lacks {pkg} (provides {', '.join(sorted(sos))})")
    extra = pkgs - set(needed_pkgs) - REPORT_PYTHON
    if extra:
        problem(where, f"RUNTIME_PACKAGES lists {sorted(extra)}, which the binaries do not link")
    if not any(p.startswith("FAIL") for p in problems):
        print(f"OK: runtime packages match the linked libraries: {', '.join(sorted(needed_pkgs))}")


def dpkg_owner(path):
    real = os.path.realpath(path)
    candidates = [path, real]
    for p in list(candidates):  # merged /usr: dpkg may know either spelling
        candidates.append(p[4:] if p.startswith("/usr/") else "/usr" + p)
    for c in candidates:
        r = subprocess.run(["dpkg", "-S", c], capture_output=True, text=True)
        if r.returncode == 0 and r.stdout:
            return r.stdout.split(":")[0].strip()
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", help="build dir with master/evosig-master and worker/evosig-worker: "
                                    "also compare RUNTIME_PACKAGES with the linked libraries")
    ap.add_argument("--manifests", help="check the manifests in this directory instead (tests of this script)")
    args = ap.parse_args()
    if args.manifests:
        global HERE
        HERE = os.path.abspath(args.manifests)
    docs = load_manifests()
    if not docs:
        problem("deploy/k8s", "no manifests")
    objects, pods = check_all(docs)
    check_evosig_contract(objects, pods)
    check_dockerfile(args.build)
    for p in problems:
        print(f"FAIL: {p}")
    if problems:
        print(f"FAIL: check_manifests ({len(problems)} problems)")
        return 1
    kinds = sorted({f"{d.get('kind')}/{(d.get('metadata') or {}).get('name', '-')}" for _, _, d in docs})
    print(f"OK: {len(docs)} documents: {', '.join(kinds)}")
    print("PASS: check_manifests")
    return 0


if __name__ == "__main__":
    sys.exit(main())
