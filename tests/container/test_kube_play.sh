#!/usr/bin/env bash
# The Kubernetes manifests (deploy/k8s), run: `podman kube play` of the Secrets from make-secret.sh,
# the ConfigMap (the smoke experiment), the PVC, the master Job's pod and the workers' Deployment,
# on a podman network of the test's own, with the image of the CTest fixture container_image.
#
#   tests/container/test_kube_play.sh BUILD_DIR
#
# Podman 4.3 runs no Job and no Service, and ignores a few fields (tests/container/kube_for_podman.py
# lists them and what the test does instead; deploy/k8s/check_manifests.py checks them statically).
# The test plays the Job's pod template as a Pod named like the Service, so that the workers'
# tcp://evosig-master:5555 resolves to it, and plays the Job controller's part itself:
#   1. everything played; the fields podman applies are checked on the containers (user, read-only
#      root, no privilege escalation, limits, restart policies, mounts, 4 worker replicas);
#   2. once evolution has written rows, the master pod is stopped (SIGTERM, the manifest's 60 s
#      grace): its wrapper must exit 75 (checkpointed, unfinished), which the Job's podFailurePolicy
#      ignores;
#   3. so a new master pod of the same template is played: it must resume from the PVC, finish,
#      write the report, exit 0; the workers must rejoin it by name by themselves;
#   4. results/ on the PVC (with the files the report's analysis adds) must equal a local run's and
#      its report's byte for byte, with the same number of evaluations.
# Removes every pod, container, volume, network and secret it made, on failure too.
set -uo pipefail
NAME=kube-play
. "$(dirname "$0")/common.sh"
ct_setup "${1:-}"
podman image exists "$CT_IMAGE" || fatal "no image $CT_IMAGE: run tests/container/test_image.sh $build (CTest container_image)"
# The manifests name the image evosig:dev; in the tests' own store that is $CT_IMAGE.
[ "$CT_IMAGE" = localhost/evosig:dev ] || fatal "the manifests' image is evosig:dev, not $CT_IMAGE"
for p in evosig-master evosig-worker-pod-0; do
  podman pod exists "$p" && fatal "a pod $p exists already in the tests' store (another kube test running?)"
done

ct_reference
say "Secrets: deploy/k8s/make-secret.sh (keys from evosig-worker keygen)"
bash "$ct_repo/deploy/k8s/make-secret.sh" "$worker_bin" > "$tmp/secrets.yaml" 2> "$tmp/make-secret.log" \
  || fatal "make-secret.sh failed: $(cat "$tmp/make-secret.log")"
/usr/bin/python3 "$ct_here/kube_for_podman.py" "$ct_repo/deploy/k8s" "$tmp/secrets.yaml" "$tmp/smoke.textproto" "$tmp/play" \
  || fatal "kube_for_podman.py failed"
say "what podman 4.3 does not run, and what the test does instead:"
sed 's/^/  /' "$tmp/play/changes.txt"

net=$ct_id
ct_network "$net"
ct_pods=(evosig-master evosig-worker-pod-0 evosig-worker-pod-1 evosig-worker-pod-2 evosig-worker-pod-3)
# podman 4.3 makes a named volume of each ConfigMap and Secret volume too, and leaves it behind.
ct_volumes=(evosig-run evosig-config evosig-master-curve evosig-worker-curve)
ct_secrets=(evosig-master-curve evosig-worker-curve)

# ---- 1. play everything ----------------------------------------------------------------------------
for name in "${ct_secrets[@]}"; do
  podman secret create "$name" "$tmp/play/secret-$name.yaml" > /dev/null || fatal "podman secret $name not created"
done
say "podman kube play --network $net (ConfigMap, PVC, master, workers; the Secrets stored above)"
podman kube play --network "$net" "$tmp/play/all.yaml" > "$tmp/play.out" 2>&1 \
  || fatal "podman kube play failed: $(tail -5 "$tmp/play.out")"
pass "podman kube play of the manifests"
master=evosig-master-master
workers=()
for i in 0 1 2 3; do podman container exists "evosig-worker-pod-$i-worker" && workers+=("evosig-worker-pod-$i-worker"); done
[ ${#workers[@]} -eq 4 ] && pass "the Deployment's 4 replicas run as 4 worker pods" \
  || fail "${#workers[@]} worker pod(s), the Deployment asks for 4"
mp=$(podman volume inspect --format '{{.Mountpoint}}' evosig-run) || fatal "no volume evosig-run for the PVC"
dir=$mp/run

# What podman applies of each pod spec (user, security context, limits, restart policy, mounts).
inspect() { podman inspect --format "$2" "$1" 2> /dev/null; }
expect() {  # expect WHAT ACTUAL WANTED
  [ "$2" = "$3" ] && pass "$1: $2" || fail "$1: got '$2', the manifest says '$3'"
}
expect "master user" "$(inspect $master '{{.Config.User}}')" 10001:10001
expect "master read-only root" "$(inspect $master '{{.HostConfig.ReadonlyRootfs}}')" true
expect "master no privilege escalation" "$(inspect $master '{{.HostConfig.SecurityOpt}}')" "[no-new-privileges]"
expect "master memory limit" "$(inspect $master '{{.HostConfig.Memory}}')" $((4 * 1024 * 1024 * 1024))
expect "master restart policy" "$(inspect $master '{{.HostConfig.RestartPolicy.Name}}')" no
expect "master mounts" "$(inspect $master '{{range .Mounts}}{{.Destination}} {{end}}' | tr ' ' '\n' | grep . | sort | tr '\n' ' ')" \
  "/data /etc/evosig/config /etc/evosig/keys /tmp "
w=${workers[0]:-evosig-worker-pod-0-worker}
expect "worker user" "$(inspect "$w" '{{.Config.User}}')" 10001:10001
expect "worker read-only root" "$(inspect "$w" '{{.HostConfig.ReadonlyRootfs}}')" true
expect "worker memory limit" "$(inspect "$w" '{{.HostConfig.Memory}}')" $((512 * 1024 * 1024))
expect "worker CPU limit (quota/period)" "$(inspect "$w" '{{.HostConfig.CpuQuota}}/{{.HostConfig.CpuPeriod}}')" 100000/100000
expect "worker restart policy" "$(inspect "$w" '{{.HostConfig.RestartPolicy.Name}}')" always
expect "worker mounts (no run directory)" "$(inspect "$w" '{{range .Mounts}}{{.Destination}} {{end}}')" "/etc/evosig/keys "

# ---- 2. the master pod stopped mid-run --------------------------------------------------------------
wait_for 600 evolution_rows "$dir" 1 || fatal "evolution never wrote rows (master: $(podman logs $master 2>&1 | tail -3))"
joined() { local n; n=$(grep -c joined "$dir/log/master.log" 2> /dev/null); echo "${n:-0}"; }
joined_at_least() { [ "$(joined)" -ge "$1" ]; }
told_to_stop() { podman logs "$1" 2>&1 | grep -q "the master asked this worker to stop"; }
wait_for 120 joined_at_least 4 \
  && pass "4 workers joined the master through tcp://evosig-master:5555 with CURVE" \
  || fail "only $(joined) worker(s) joined"
if [ -s "$dir/results/evolution.csv" ]; then
  fatal "the run finished before the master pod could be stopped mid-run"
fi
# Kubernetes sends SIGTERM to the pod's containers and keeps its network until they have exited, so
# the master's last words (Restarting) reach the workers. `podman pod stop` stops the infra
# container with them and takes the network down under the master: the test stops the master's
# container instead, then the pod.
say "stopping the master pod (SIGTERM, 60 s grace as terminationGracePeriodSeconds)"
podman stop -t 60 $master > /dev/null
podman pod stop evosig-master > /dev/null
code=$(container_exit $master)
podman logs $master > "$tmp/master-1.out" 2>&1
if [ "$code" = 75 ] && grep -q "stopped by a signal after a checkpoint" "$dir/log/master.log" && [ ! -e "$dir/results/evolution.csv" ]; then
  pass "the stopped master checkpointed and its wrapper exited 75 (checkpoint $(newest_checkpoint "$dir"))"
else
  fail "the stopped master pod exited $code: $(tail -3 "$tmp/master-1.out")"
fi
/usr/bin/python3 - "$ct_repo/deploy/k8s/master-job.yaml" "$code" << 'EOF' && pass "the Job's podFailurePolicy ignores exit $code: the Job makes a new pod" || fail "the Job's podFailurePolicy does not ignore exit $code"
import sys, yaml
job = yaml.safe_load(open(sys.argv[1]))
code = int(sys.argv[2])
ignored = any(r["action"] == "Ignore" and r.get("onExitCodes", {}).get("operator") == "In" and code in r["onExitCodes"]["values"]
              for r in job["spec"]["podFailurePolicy"]["rules"])
sys.exit(0 if ignored else 1)
EOF

told_of_restart() { podman logs "$1" 2>&1 | grep -q "the master is restarting"; }
for w in "${workers[@]}"; do  # so they retry every second, not after a backoff of up to 32 s
  wait_for 60 told_of_restart "$w" || fail "$w was not told the master is restarting: $(podman logs "$w" 2>&1 | tail -2)"
done

# ---- 3. a new master pod resumes --------------------------------------------------------------------
joined_before=$(joined)
podman pod rm evosig-master > /dev/null || fatal "the stopped master pod could not be removed"
say "playing a new master pod (what the Job controller does after an ignored exit code)"
podman kube play --network "$net" "$tmp/play/master.yaml" > "$tmp/play-master.out" 2>&1 \
  || fatal "podman kube play of the new master pod failed: $(tail -5 "$tmp/play-master.out")"
wait_for 900 exited $master || fail "the new master pod is still $(container_state $master) after 900 s"
podman logs $master > "$tmp/master-2.out" 2>&1
code=$(container_exit $master)
[ "$code" = 0 ] && pass "the new master pod finished and exited 0" || fail "the new master pod exited $code: $(tail -5 "$tmp/master-2.out")"
grep -q "evosig-master resume /data/run" "$tmp/master-2.out" && grep -q "resuming from checkpoint" "$dir/log/master.log" \
  && pass "the new master pod resumed from the checkpoint on the PVC" || fail "the new master pod did not resume"
# Rejoining by name is the property; how many rejoin before the short resumed run ends depends on the
# machine's speed (a worker in its backoff may find the run finished), so at least one must.
rejoined=$(($(joined) - joined_before))
[ "$rejoined" -ge 1 ] && pass "$rejoined of the 4 workers rejoined the new master pod by name" \
  || fail "no worker rejoined the new master pod"
[ -s "$dir/report/index.html" ] && pass "the master pod wrote the report (read-only root, matplotlib in /tmp)" \
  || fail "no report/index.html on the PVC: $(tail -3 "$tmp/master-2.out")"
count_stopped() { stopped=0; for w in "${workers[@]}"; do told_to_stop "$w" && stopped=$((stopped + 1)); done; }
all_rejoined_stopped() { count_stopped; [ "$stopped" -ge "$rejoined" ]; }
wait_for 120 all_rejoined_stopped && pass "$stopped worker(s) told to stop at the end (every one that rejoined)" \
  || fail "only $stopped worker(s) told to stop at the end, $rejoined rejoined"

# ---- 4. the results ---------------------------------------------------------------------------------
# The master pod also wrote the report, whose analysis adds files to results/ (stats/, kde/, ...): the
# local run gets its report too (host binaries, host Python) and the whole trees are compared.
cp -a "$tmp/reference/." "$tmp/reference-report"
"$master_bin" report "$tmp/reference-report" > "$tmp/reference-report.out" 2>&1 \
  || fail "the local run's report failed: $(tail -3 "$tmp/reference-report.out")"
compare "kube play (with the report's analysis files)" "$dir" "$tmp/reference-report"

say "done with $failures failure(s)"
[ "$failures" -eq 0 ]
