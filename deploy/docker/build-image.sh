#!/usr/bin/env bash
# Builds the evosig image with podman, from deploy/docker/Dockerfile, without any image registry:
# the base image is a minimal Debian 12 root filesystem made here with debootstrap from a Debian
# package mirror, imported into podman. (With Docker and a registry, `docker build` alone does it:
# see docs/deployment.md, "Containers".)
#
#   deploy/docker/build-image.sh [--tag evosig:dev] [--cache DIR] [--mirror URL] [--base IMAGE]
#                                [--binaries BUILD_DIR]
#
#   --tag     the image to build (default evosig:dev); master and workers run this one image
#   --cache   where the base root filesystem is kept between runs (default build/container/base);
#             delete it to make a fresh one
#   --mirror  the Debian mirror for debootstrap and for apt inside the image (default: the one
#             this machine's apt uses, from /etc/apt/sources.list*, else http://deb.debian.org/debian)
#   --base    use this base image instead of making one (e.g. debian:12-slim, if a registry is reachable)
#   --binaries put the programs of this build tree (of this checkout, built on Debian 12) in the image
#             instead of compiling them in the Dockerfile's build stage (its target `prebuilt`):
#             what CI does with the binaries it has just built and tested; the runtime stage is the same
#
# Needs root, podman (buildah inside), debootstrap (deploy/install-deps.sh installs them), and the
# mirror. Prints how long each step took and the image's size. The base image it imports is
# localhost/evosig-base:bookworm; it is left in podman's store (remove it with `podman rmi`).
# Podman's own configuration is whatever the environment gives (CONTAINERS_CONF, ...): the tests
# use one of their own (tests/container/podman_env.sh).
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
tag=evosig:dev
cache=$repo/build/container/base
mirror=""
base=""
binaries=""
while [ $# -gt 0 ]; do
  case "$1" in
    --tag) tag=$2; shift 2 ;;
    --cache) cache=$2; shift 2 ;;
    --mirror) mirror=$2; shift 2 ;;
    --base) base=$2; shift 2 ;;
    --binaries) binaries=$(realpath -m "$2"); shift 2 ;;
    -h | --help) sed -n '2,25p' "$0"; exit 0 ;;
    *) echo "build-image: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done

say() { echo "[build-image] $*"; }
die() { echo "build-image: $*" >&2; exit 1; }
command -v podman > /dev/null || die "podman is missing (apt-get install podman, or deploy/install-deps.sh)"

# The first URI apt uses for the given suite (one-line and deb822 sources), or nothing.
apt_uri_for_suite() {
  local suite=$1 f
  for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] || continue
    case "$f" in
      *.sources)
        awk -v s="$suite" '
          /^[[:space:]]*$/ { if (deb && uri != "" && has) { print uri; exit } deb = 0; uri = ""; has = 0; next }
          /^Types:/ { deb = ($0 ~ /(^|[[:space:]])deb([[:space:]]|$)/) }
          /^URIs:/ { uri = $2 }
          /^Suites:/ { for (i = 2; i <= NF; i++) if ($i == s) has = 1 }
          END { if (deb && uri != "" && has) print uri }' "$f" ;;
      *)
        sed -e 's/\[[^]]*\]//' "$f" | awk -v s="$suite" '$1 == "deb" && $3 == s { print $2; exit }' ;;
    esac
  done | head -n1
}

t0=$(date +%s)
if [ -z "$base" ]; then
  command -v debootstrap > /dev/null || die "debootstrap is missing (apt-get install debootstrap, or deploy/install-deps.sh)"
  [ "$(id -u)" -eq 0 ] || die "debootstrap needs root"
  [ -n "$mirror" ] || mirror=$(apt_uri_for_suite bookworm)
  [ -n "$mirror" ] || mirror=http://deb.debian.org/debian
  security=$(apt_uri_for_suite bookworm-security)
  [ -n "$security" ] || security=${mirror%/debian}/debian-security
  base=localhost/evosig-base:bookworm
  tarball=$cache/debian-12-minbase.tar
  if [ ! -s "$tarball" ]; then
    say "making the base root filesystem: debootstrap --variant=minbase bookworm from $mirror"
    mkdir -p "$cache"
    rootfs=$(mktemp -d "$cache/rootfs.XXXXXX")
    trap 'rm -rf "$rootfs" "$tarball.part"' EXIT
    debootstrap --variant=minbase bookworm "$rootfs" "$mirror" > "$cache/debootstrap.log" 2>&1 \
      || { tail -n 20 "$cache/debootstrap.log" >&2; die "debootstrap failed (log: $cache/debootstrap.log)"; }
    # What debian:12-slim does too: no documentation, manual pages or translations in images,
    # apt's lists and caches emptied, and the image's apt sources the full bookworm set.
    cat > "$rootfs/etc/dpkg/dpkg.cfg.d/excludes" << 'EOF'
path-exclude /usr/share/doc/*
path-include /usr/share/doc/*/copyright
path-exclude /usr/share/man/*
path-exclude /usr/share/info/*
path-exclude /usr/share/locale/*
path-include /usr/share/locale/locale.alias
path-exclude /usr/share/lintian/*
EOF
    cat > "$rootfs/etc/apt/sources.list" << EOF
deb $mirror bookworm main
deb $mirror bookworm-updates main
deb $security bookworm-security main
EOF
    rm -rf "$rootfs"/var/lib/apt/lists/* "$rootfs"/var/cache/apt/*.bin "$rootfs"/var/cache/apt/archives/*.deb \
      "$rootfs"/usr/share/doc/* "$rootfs"/usr/share/man/* "$rootfs"/usr/share/info/* "$rootfs"/var/log/*.log
    : > "$rootfs/etc/machine-id"
    tar --numeric-owner --xattrs -C "$rootfs" -cf "$tarball.part" .
    mv "$tarball.part" "$tarball"
    rm -rf "$rootfs"
    trap - EXIT
    say "base root filesystem made in $(($(date +%s) - t0)) s: $tarball ($(du -m "$tarball" | cut -f1) MiB)"
  else
    say "base root filesystem from the cache: $tarball"
  fi
  t1=$(date +%s)
  # An imported tarball has no image config: give it debian:12-slim's (PATH, a shell as command), or
  # programs named without a path (the Kubernetes workers' `evosig-worker`) are not found.
  podman import --quiet --change 'ENV PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin' \
    --change 'CMD ["bash"]' "$tarball" "$base" > /dev/null
  say "imported as $base in $(($(date +%s) - t1)) s"
fi

from=()
if [ -n "$binaries" ]; then
  # The layout the build stage installs (/out of the Dockerfile): the two programs and the report.
  for f in master/evosig-master worker/evosig-worker; do
    [ -x "$binaries/$f" ] || die "--binaries $binaries: no $f there (build evosig-master and evosig-worker)"
  done
  prebuilt=$(mktemp -d "${TMPDIR:-/tmp}/evosig-prebuilt.XXXXXX")
  trap 'rm -rf "$prebuilt"' EXIT
  install -D -m 755 "$binaries/master/evosig-master" "$prebuilt/usr/local/bin/evosig-master"
  install -D -m 755 "$binaries/worker/evosig-worker" "$prebuilt/usr/local/bin/evosig-worker"
  sh "$repo/deploy/docker/stage-report.sh" "$repo" "$prebuilt"
  from=(--target prebuilt --build-context "binaries=$prebuilt")
  say "the programs from $binaries (target prebuilt), not compiled in the image"
fi

t2=$(date +%s)
say "podman build -f deploy/docker/Dockerfile --build-arg BASE=$base ${from[*]} -t $tag $repo"
# --network host: the build's apt talks to the mirror from the host's network (no NAT rules made);
# --pull never: the base is local; the ignore file keeps build trees (and this cache) out of the context.
podman build --pull=never --network host --build-arg "BASE=$base" "${from[@]}" \
  --ignorefile "$here/Dockerfile.dockerignore" -f "$here/Dockerfile" -t "$tag" "$repo"
built=$(($(date +%s) - t2))
size=$(podman image inspect --format '{{.Size}}' "$tag")
say "built $tag in $built s (all steps $(($(date +%s) - t0)) s); image size $((size / 1000000)) MB ($size bytes)"
