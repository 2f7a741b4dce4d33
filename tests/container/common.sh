# Sourced by the container tests (tests/container/test_*.sh): paths, podman of the test's own,
# waits, the local reference run and the comparison of result trees, and the cleanup of everything
# a test makes (containers, pods, networks, secrets, volumes), on failure too.
#
# Every test script sets NAME (its log prefix) before sourcing and calls ct_setup BUILD_DIR.
# EVOSIG_CONTAINER_KEEP=1 keeps the temp dir (logs); the containers are removed whatever it says.

ct_here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ct_repo=$(cd "$ct_here/../.." && pwd)
# shellcheck source=tests/support/shell_test.sh
. "$ct_repo/tests/support/shell_test.sh"

# The image every test runs (built by the CTest fixture container_image, tests/container/test_image.sh);
# EVOSIG_CONTAINER_IMAGE runs the cluster test with another one (by hand).
CT_IMAGE=${EVOSIG_CONTAINER_IMAGE:-localhost/evosig:dev}
CT_BASE_IMAGE=localhost/evosig-base:bookworm

ct_setup() {  # ct_setup BUILD_DIR: podman of our own under BUILD_DIR/container/podman, a temp dir
  build=$(realpath -m "${1:?usage: $0 BUILD_DIR}")
  master_bin=$build/master/evosig-master
  worker_bin=$build/worker/evosig-worker
  require_root "rootful podman"
  require_tools podman runc
  [ -x "$master_bin" ] && [ -x "$worker_bin" ] || fatal "no binaries in $build (build evosig-master and evosig-worker)"
  # shellcheck source=tests/container/podman_env.sh
  . "$ct_here/podman_env.sh"
  evosig_podman_env "$build/container/podman"
  tmp=$(mktemp -d "/tmp/evosig-$NAME.XXXXXX")
  chmod 755 "$tmp"
  # Everything this test makes carries this label (containers, pods, volumes, networks) or is named
  # after it (secrets), so that the cleanup removes exactly that, whatever else the store holds.
  ct_id=evosig-$NAME-$$
  trap ct_cleanup EXIT
  trap 'exit 130' INT TERM
}

ct_secrets=()
ct_networks=()
ct_volumes=()
ct_pods=()  # by name: `podman kube play` gives its pods no label of ours
ct_cleanup() {
  local rc=$?
  set +e
  local ids p
  for p in "${ct_pods[@]}"; do podman pod exists "$p" && podman pod rm -f -t 0 "$p" > /dev/null 2>&1; done
  ids=$(podman pod ps -q --filter "label=evosig-test=$ct_id" 2> /dev/null)
  [ -n "$ids" ] && podman pod rm -f -t 0 $ids > /dev/null 2>&1
  ids=$(podman ps -aq --filter "label=evosig-test=$ct_id" 2> /dev/null)
  [ -n "$ids" ] && podman rm -f -t 0 $ids > /dev/null 2>&1
  for s in "${ct_secrets[@]}"; do podman secret rm "$s" > /dev/null 2>&1; done
  for v in "${ct_volumes[@]}"; do podman volume rm -f "$v" > /dev/null 2>&1; done
  for n in "${ct_networks[@]}"; do podman network rm -f "$n" > /dev/null 2>&1; done
  local left
  left=$(
    podman ps -aq --filter "label=evosig-test=$ct_id"
    podman pod ps -q --filter "label=evosig-test=$ct_id"
    for n in "${ct_networks[@]}"; do podman network exists "$n" && echo "$n"; done
    for p in "${ct_pods[@]}"; do podman pod exists "$p" && echo "$p"; done
    for s in "${ct_secrets[@]}"; do podman secret inspect "$s" > /dev/null 2>&1 && echo "$s"; done
    for v in "${ct_volumes[@]}"; do podman volume exists "$v" && echo "$v"; done
  )
  if [ -n "$left" ]; then
    echo "FAIL: left behind: $left"
    [ "$rc" -eq 0 ] && rc=1
  fi
  if [ "${EVOSIG_CONTAINER_KEEP:-0}" = 1 ] || [ "$rc" -ne 0 ]; then
    echo "$NAME: logs kept in $tmp"
  else
    rm -rf "$tmp"
  fi
  exit "$rc"
}

# A network of the test's own: internal (no route out, no NAT rules on the host), with DNS (aardvark)
# so that containers find each other by name.
ct_network() {  # ct_network NAME
  podman network create --internal --label "evosig-test=$ct_id" "$1" > /dev/null || fatal "network $1 not created"
  ct_networks+=("$1")
}

evolution_rows() {  # evolution_rows RUN_DIR N: some run has written more than N generations
  local f
  for f in "$1"/results/parts/evolution_*.csv; do [ -f "$f" ] && [ "$(wc -l < "$f")" -gt "$2" ] && return 0; done
  return 1
}
newest_checkpoint() { ls "$1/checkpoint" 2> /dev/null | sed -n 's/^ckpt-\([0-9]*\)\.pb$/\1/p' | sort -n | tail -1; }
evaluations() { sed -n 's/.*all stages finished: \([0-9]*\) evaluations.*/\1/p' "$1" | tail -1; }
container_state() { podman inspect --format '{{.State.Status}}' "$1" 2> /dev/null; }
container_exit() { podman inspect --format '{{.State.ExitCode}}' "$1" 2> /dev/null; }
running() { [ "$(container_state "$1")" = running ]; }
exited() { [ "$(container_state "$1")" = exited ]; }

# The experiment every container test runs, and the local run (host binaries, loopback, two local
# workers) its results are compared with.
ct_config() {
  printf 'preset: "smoke"\n' > "$tmp/smoke.textproto"
}
ct_reference() {  # the local run, kept in BUILD_DIR/container/reference-HASH for the same binaries and config
  ct_config
  local key ref
  key=$(cat "$tmp/smoke.textproto" "$master_bin" "$worker_bin" | sha256sum | cut -c1-16)
  ref=$build/container/reference-$key
  (
    flock 9  # the container tests may run at once: one makes the reference, the other waits for it
    if [ ! -s "$ref/results/evolution.csv" ]; then
      rm -rf "$build"/container/reference-* "$build/container/reference.part"
      say "reference: local smoke run with 2 workers"
      "$master_bin" run --config "$tmp/smoke.textproto" --out "$build/container/reference.part" --local-workers 2 \
        --no-report > "$tmp/reference.out" 2>&1 || fatal "the local reference run failed (see $tmp/reference.out)"
      [ -s "$build/container/reference.part/results/evolution.csv" ] || fatal "the reference run wrote no results/evolution.csv"
      mv "$build/container/reference.part" "$ref"
    else
      say "reference: the local run of these binaries and config, made earlier ($ref)"
    fi
  ) 9> "$build/container/reference.lock" || exit 1
  ln -s "$ref" "$tmp/reference"
  say "reference: $(evaluations "$tmp/reference/log/master.log") evaluations"
}
compare() {  # compare WHAT RUN_DIR [REFERENCE]: results/ byte for byte, same number of evaluations
  local what=$1 dir=$2 ref=${3:-$tmp/reference}
  if [ ! -s "$dir/results/evolution.csv" ]; then
    fail "$what: no results (see $dir/log)"
  elif ! diff -r -x parts "$ref/results" "$dir/results" > "$tmp/diff.out" 2>&1; then
    fail "$what: results differ from the local run: $(head -c 600 "$tmp/diff.out")"
  elif [ "$(evaluations "$dir/log/master.log")" != "$(evaluations "$ref/log/master.log")" ]; then
    fail "$what: $(evaluations "$dir/log/master.log") evaluations, the local run made $(evaluations "$ref/log/master.log")"
  else
    pass "$what: results/ byte-identical to the local run ($(find "$dir/results" -type f -not -path '*/parts/*' | wc -l) files), same number of evaluations"
  fi
}

# CURVE keys for a master and its workers, made by the image's own evosig-worker keygen.
ct_keys() {  # ct_keys DIR: DIR/master.{key,pub}, DIR/worker.{key,pub}
  mkdir -p "$1"
  chown 10001:10001 "$1"
  for who in master worker; do
    podman run --rm --network none --label "evosig-test=$ct_id" -v "$1:/keys:z" "$CT_IMAGE" \
      evosig-worker keygen --out "/keys/$who" > /dev/null || fatal "keygen ($who) failed in the image"
  done
  for f in master.key master.pub worker.key worker.pub; do
    [ -s "$1/$f" ] || fatal "keygen wrote no $1/$f"
  done
}
