#!/usr/bin/env bash
# Installs every Debian 12 package evosig needs to build, test, benchmark and write its report.
# Idempotent; run as root (or with sudo). Kept in step with deploy/docker/Dockerfile.
#
#   deploy/install-deps.sh               everything (developers, CI)
#   deploy/install-deps.sh --build-only  only what building evosig-master and evosig-worker needs
#                                        (the image's build stage: no tests, benchmarks or deploy tests)
set -euo pipefail

BUILD_PACKAGES=(
  build-essential cmake pkg-config git
  libode-dev             # physics (ODE 0.16, double precision)
  libeigen3-dev          # linear algebra: ANN substrate, kernel densities
  libzmq3-dev cppzmq-dev # transport between master and workers
  libprotobuf-dev protobuf-compiler  # every message, config and checkpoint
  libspdlog-dev libfmt-dev           # logging
  libcli11-dev           # command lines
  libjemalloc-dev        # the master's allocator (about 40 % more evaluations/s at 2,000 workers)
  libboost-dev           # header-only Boost.Math: normal and chi-squared tails of the rank tests
)
PACKAGES=(
  "${BUILD_PACKAGES[@]}"
  libgtest-dev libgmock-dev libbenchmark-dev  # tests and benchmarks
  python3-matplotlib python3-numpy python3-scipy  # report figures; SciPy cross-checks
  libjs-three            # the report's 3-D replays: three.js, inlined into index.html
  chromium python3-websocket  # tests/browser/check_report.py: the report in headless Chromium (DevTools protocol)
  python3-deap           # reference NSGA-II for the validation benchmark
  slurm-wlm munge        # deploy/slurm/test_slurm*.sh: throw-away single- and multi-node Slurm 22.05 (started by hand, no systemd)
  iproute2               # tests/netns: network namespaces and TAP links for the multi-host tests (ip)
  python3-yaml           # deploy/k8s/check_manifests.py parses the Kubernetes manifests
  clang-format           # CTest `format`: every C++ file follows .clang-format
  # tests/container: the image (deploy/docker/build-image.sh) and the cluster in containers. runc, not
  # crun (crun refuses hybrid cgroups); netavark and aardvark-dns for a network whose containers find
  # each other by name; catatonit for the pause image of pods (kube play); debootstrap makes the base
  # image (no registry needed); iptables, which netavark runs to set up a network (only "Suggested" by
  # Debian's podman: without it every container start fails with "netavark: No such file or directory").
  podman buildah runc netavark aardvark-dns catatonit debootstrap iptables
)
case "${1:-}" in
  "") ;;
  --build-only) PACKAGES=("${BUILD_PACKAGES[@]}") ;;
  *) echo "install-deps: unknown argument '$1' (none, or --build-only)" >&2; exit 2 ;;
esac

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages already installed"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
