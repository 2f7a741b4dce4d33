#!/bin/sh
# Installs the report's files (master/report: the scripts and the paper's numbers they read) into
# DEST/usr/local/share/evosig, as both of the image's targets lay them out: the build stage of
# deploy/docker/Dockerfile and build-image.sh --binaries (target prebuilt). One list, here.
#
#   deploy/docker/stage-report.sh REPO DEST
set -eu
repo=${1:?usage: stage-report.sh REPO DEST}
dest=${2:?usage: stage-report.sh REPO DEST}
for f in "$repo"/master/report/*.py "$repo"/master/report/*.json; do
  install -D -m 644 "$f" "$dest/usr/local/share/evosig/$(basename "$f")"
done
