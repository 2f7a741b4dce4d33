#!/usr/bin/env bash
# The image, built as a user would (deploy/docker/build-image.sh: a Debian 12 base made with
# debootstrap, cached under BUILD_DIR/container/base, then deploy/docker/Dockerfile), and checked:
# (the programs are BUILD_DIR's, just built and tested: build-image.sh --binaries; with
# EVOSIG_IMAGE_FROM_SOURCE=1 the Dockerfile's build stage compiles them, as without --binaries),
# both programs run in it as user 10001, every library they link is there, the report's Python
# modules and three.js are there, and the image saves as the docker-archive an HPC site converts
# (Apptainer/Singularity `build x.sif docker-archive:x.tar`). Prints the build time and the size.
#
#   tests/container/test_image.sh BUILD_DIR
#
# The CTest fixture container_image: container_cluster and container_kube_play run this image,
# container_image_cleanup removes it (tests/container/remove_images.sh).
set -uo pipefail
NAME=container-image
. "$(dirname "$0")/common.sh"
ct_setup "${1:-}"
command -v debootstrap > /dev/null || fatal "debootstrap is missing: run deploy/install-deps.sh"

from=(--binaries "$build")
[ "${EVOSIG_IMAGE_FROM_SOURCE:-0}" = 1 ] && from=()
say "building $CT_IMAGE with deploy/docker/build-image.sh ${from[*]}"
t0=$(date +%s)
bash "$ct_repo/deploy/docker/build-image.sh" --tag "$CT_IMAGE" --cache "$build/container/base" "${from[@]}" \
  > "$tmp/build.log" 2>&1
rc=$?
grep '^\[build-image\]' "$tmp/build.log"
[ "$rc" -eq 0 ] || { tail -n 30 "$tmp/build.log"; fatal "build-image.sh failed (exit $rc)"; }
pass "image built in $(($(date +%s) - t0)) s"

run() { podman run --rm --network none --label "evosig-test=$ct_id" "$CT_IMAGE" "$@"; }
for prog in evosig-master evosig-worker; do
  run "$prog" --help > "$tmp/$prog.help" 2>&1 && grep -q -- "--" "$tmp/$prog.help" \
    && pass "$prog runs in the image" || fail "$prog does not run in the image: $(head -3 "$tmp/$prog.help")"
done
[ "$(run id -u)" = 10001 ] && pass "the image runs as user 10001" || fail "the image does not run as user 10001"
missing=$(run sh -c 'ldd /usr/local/bin/evosig-master /usr/local/bin/evosig-worker | grep "not found"')
[ -z "$missing" ] && pass "every library the programs link is in the image" || fail "libraries missing: $missing"
run python3 -c 'import numpy, matplotlib; matplotlib.use("Agg"); import matplotlib.pyplot' > /dev/null 2>&1 \
  && run test -s /usr/share/javascript/three/three.min.js \
  && pass "the report's Python modules and three.js are in the image" || fail "the report's dependencies are missing"
# Nothing of the build stage: no sources, no build tree, no build tool, no evosig build dependency's headers.
run sh -c 'ls -d /src /build /usr/include/ode /usr/include/zmq.h 2> /dev/null; command -v cmake' > "$tmp/leak" 2>&1
[ -s "$tmp/leak" ] && fail "the image holds build-stage content: $(head -3 "$tmp/leak" | tr '\n' ' ')" \
  || pass "no source, build tree, cmake or build-dependency header in the image"
# No compiler: matplotlib -> fonttools -> (scipy | munkres); scipy's pythran would bring g++ (the
# Dockerfile names python3-munkres to prevent it).
cxx=$(run sh -c 'command -v c++ cc g++ gcc' 2> /dev/null)
[ -z "$cxx" ] && pass "no compiler in the image" || fail "a compiler is in the image: $cxx"
size=$(podman image inspect --format '{{.Size}}' "$CT_IMAGE")
say "image size $((size / 1000000)) MB"

podman save --format docker-archive -o "$tmp/evosig.tar" "$CT_IMAGE" > /dev/null 2>&1 \
  && tar -xOf "$tmp/evosig.tar" manifest.json 2> /dev/null | grep -q "evosig:dev" \
  && pass "podman save --format docker-archive: $(du -m "$tmp/evosig.tar" | cut -f1) MiB, for apptainer build ... docker-archive:" \
  || fail "the image does not save as a docker-archive"
rm -f "$tmp/evosig.tar"

say "done with $failures failure(s)"
[ "$failures" -eq 0 ]
