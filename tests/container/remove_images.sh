#!/usr/bin/env bash
# The CTest fixture cleanup container_image_cleanup: removes every image of the tests' own podman
# store (BUILD_DIR/container/podman: the evosig image, the imported base, the pause image of pods and
# any intermediate image of the build) and fails if a container, pod, volume, network or secret is
# still there.
# The base root filesystem tarball (BUILD_DIR/container/base) stays: it is the cache that saves the
# next run its debootstrap. EVOSIG_CONTAINER_KEEP_IMAGES=1 keeps the images (to rerun a test by hand).
#
#   tests/container/remove_images.sh BUILD_DIR
set -uo pipefail
NAME=container-cleanup
. "$(dirname "$0")/common.sh"
ct_setup "${1:-}"

# The store is the tests' own: anything in it but images is something a test left behind.
left=$(
  podman ps -aq
  podman pod ps -q
  podman volume ls -q
  podman network ls --format '{{.Name}}' | grep -vx podman
  podman secret ls --noheading --format '{{.Name}}'
)
[ -z "$left" ] && pass "no container, pod, volume, network or secret of a test left" \
  || fail "left behind by a test: $(echo $left)"

if [ "${EVOSIG_CONTAINER_KEEP_IMAGES:-0}" = 1 ]; then
  say "EVOSIG_CONTAINER_KEEP_IMAGES=1: images kept: $(podman images --format '{{.Repository}}:{{.Tag}}' | tr '\n' ' ')"
else
  ids=$(podman images -aq)
  [ -n "$ids" ] && podman rmi -f $ids > /dev/null 2>&1
  [ -z "$(podman images -aq)" ] && pass "every image of the tests' store removed" \
    || fail "images left: $(podman images --format '{{.Repository}}:{{.Tag}}' | tr '\n' ' ')"
fi
say "done with $failures failure(s)"
[ "$failures" -eq 0 ]
