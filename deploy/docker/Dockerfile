# evosig image: evosig-master, evosig-worker and the report script, on Debian 12.
#
#   docker build -f deploy/docker/Dockerfile -t evosig:dev .        (from the repository root)
#   deploy/docker/build-image.sh                                    (podman, no registry needed)
#
# BASE is the Debian 12 image both stages start from: debian:12-slim from a registry, or the minimal
# Debian 12 that deploy/docker/build-image.sh makes with debootstrap when no registry is reachable.
#
# The build context must include .git: the build id (git hash at configure time) goes into every
# hello, and a master refuses workers with another build id, so master and workers must come from
# the same image. Dockerfile.dockerignore (next to this file, read by BuildKit; build-image.sh passes
# it to podman as --ignorefile) keeps build trees out.
#
# Built and run in CI with podman (tests/container: a cluster of containers, and the Kubernetes
# manifests under `podman kube play`); deploy/k8s/check_manifests.py checks statically that the build
# stage uses deploy/install-deps.sh and that RUNTIME_PACKAGES covers every library the binaries link.
ARG BASE=debian:12-slim
#
# Two targets share the runtime stage. The default (the last stage) compiles the programs in the
# build stage, from the context. `--target prebuilt` takes them instead from a build context named
# `binaries`, a directory laid out as /usr/local/... (deploy/docker/build-image.sh --binaries BUILD_DIR
# makes it from a build tree of the same commit on Debian 12): CI builds the image from the binaries it
# has just built and tested, rather than compiling them a second time. Unused stages are skipped.

# ---- build stage: the build packages of every developer machine (deploy/install-deps.sh) ----
FROM ${BASE} AS build
# Package scripts must not start services.
RUN printf '#!/bin/sh\nexit 101\n' > /usr/sbin/policy-rc.d && chmod +x /usr/sbin/policy-rc.d
COPY deploy/install-deps.sh /tmp/install-deps.sh
RUN bash /tmp/install-deps.sh --build-only && rm -rf /var/lib/apt/lists/*
COPY . /src
WORKDIR /src
RUN cmake -S . -B /build -DCMAKE_BUILD_TYPE=Release -DEVOSIG_BUILD_TESTS=OFF -DEVOSIG_BUILD_BENCHMARKS=OFF \
 && cmake --build /build -j"$(nproc)" --target evosig-master evosig-worker \
 && install -D -m 755 /build/master/evosig-master /out/usr/local/bin/evosig-master \
 && install -D -m 755 /build/worker/evosig-worker /out/usr/local/bin/evosig-worker \
 && sh deploy/docker/stage-report.sh . /out

# ---- runtime stage: only the shared libraries the binaries link, plus the report's Python ----
FROM ${BASE} AS runtime
# Every package that provides a library in `objdump -p evosig-* | grep NEEDED` (check_manifests.py
# verifies this against ldd + dpkg -S), plus the report's interpreter and modules and three.js (libjs-three,
# inlined into the report's 3-D replays). libc6, libgcc-s1
# and libstdc++6 are in any Debian 12 base already; they are listed to make the set explicit.
# python3-munkres: matplotlib needs python3-fonttools, which depends on `python3-scipy | python3-munkres`;
# apt takes the first, and scipy's hard dependency python3-pythran brings g++, python3-dev and
# libboost-dev. Naming munkres satisfies the choice without them (the report uses no scipy).
ARG RUNTIME_PACKAGES="libc6 libgcc-s1 libstdc++6 libode8 libzmq5 libprotobuf32 libspdlog1.10 libfmt9 libjemalloc2 python3 python3-numpy python3-matplotlib python3-munkres libjs-three"
# apt-get clean: debian:12-slim drops downloaded packages by its apt configuration, the debootstrap
# base does not (149 MB of .deb files otherwise stay in the image).
RUN apt-get update -qq \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $RUNTIME_PACKAGES \
 && apt-get clean && rm -rf /var/lib/apt/lists/* \
 && groupadd --gid 10001 evosig && useradd --uid 10001 --gid 10001 --home-dir /data --no-create-home evosig \
 && install -d -o 10001 -g 10001 /data
ENV EVOSIG_REPORT_SCRIPT=/usr/local/share/evosig/make_report.py \
    MPLCONFIGDIR=/tmp
USER 10001:10001
# Made above, not by WORKDIR: buildah does not create it, and a read-only root (the Kubernetes
# workers') cannot create it at start.
WORKDIR /data
# The master listens on 5555 when bound with --bind tcp://*:5555 (see deploy/k8s/).
EXPOSE 5555
# No ENTRYPOINT: the command names the program (evosig-master ... or evosig-worker ...).
CMD ["evosig-master", "--help"]

# ---- the image with the programs of a build tree (build-image.sh --binaries; CI) ----
FROM runtime AS prebuilt
COPY --from=binaries / /

# ---- the image (the default target): the programs compiled in the build stage ----
FROM runtime
COPY --from=build /out/ /
