#!/usr/bin/env bash
# The test command: installs what is missing, builds (Release), runs every test under CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash deploy/install-deps.sh
# The container tests (the image, a cluster of containers, kube play) need root and podman, which
# install-deps.sh has just installed.
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DEVOSIG_CONTAINER_TESTS=ON > /dev/null
cmake --build build -j"$(nproc)"
ctest --test-dir build --output-on-failure -j"$(nproc)" "$@"
