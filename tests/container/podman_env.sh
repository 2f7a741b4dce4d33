# Sourced by the container tests: a podman of the test's own, nothing of the machine's container
# configuration read or changed (storage, networks, secrets, events and runtime state all live under
# STATE_DIR, normally BUILD_DIR/container).
#
#   . tests/container/podman_env.sh; evosig_podman_env STATE_DIR
#
# The three settings containers need on the development and CI machines (found by trying): runc
# instead of crun (crun refuses this kernel's hybrid cgroup v1/v2 layout), cgroupfs (no systemd),
# and default ulimits no higher than the sandbox's own (a container may not raise them). The search
# list of registries is empty: no registry is reachable, so nothing is ever pulled; images are
# made here (deploy/docker/build-image.sh) and found in the local store.
evosig_podman_env() {
  local state
  state=$(realpath -m "$1")
  mkdir -p "$state/storage" "$state/run" "$state/tmp" "$state/networks"
  # The container tests run at once and each calls this: every file is written whole to a temporary
  # name and renamed, so a podman of one test never reads another's half-written (empty) file.
  cat > "$state/containers.conf.$$" <<CONF
[containers]
default_ulimits = ["nofile=1024:1024", "nproc=1000:1000"]
log_driver = "k8s-file"

[engine]
runtime = "runc"
cgroup_manager = "cgroupfs"
events_logger = "file"
events_logfile_path = "$state/tmp/events.log"
tmp_dir = "$state/tmp"

[network]
network_backend = "netavark"
network_config_dir = "$state/networks"
CONF
  cat > "$state/storage.conf.$$" <<CONF
[storage]
driver = "overlay"
graphroot = "$state/storage"
runroot = "$state/run"
CONF
  cat > "$state/registries.conf.$$" <<CONF
unqualified-search-registries = []
short-name-mode = "permissive"
CONF
  local f
  for f in containers.conf storage.conf registries.conf; do mv -f "$state/$f.$$" "$state/$f"; done
  export CONTAINERS_CONF=$state/containers.conf
  export CONTAINERS_STORAGE_CONF=$state/storage.conf
  export CONTAINERS_REGISTRIES_CONF=$state/registries.conf
}
