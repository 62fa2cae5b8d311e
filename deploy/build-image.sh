#!/usr/bin/env bash
# Builds the gitstar-server container image from deploy/Containerfile, with podman (default) or Docker.
#
#   deploy/build-image.sh [--binaries source|host] [--bin-dir DIR] [--tag NAME] [--engine podman|docker]
#                         [--save FILE] [--no-install] [--worktree]
#   deploy/build-image.sh --print-runtime-packages [--bin-dir DIR]
#
# --binaries host copies gitstar-server, gitstar (and gitstar-train when built) and the project's shared
# libraries from --bin-dir (default build/bin; the libraries from its sibling lib/) instead of compiling inside
# the image. Use it only with binaries built on Debian 12, which is what the runtime stage is.
#
# --binaries source compiles the committed tree (HEAD); --worktree compiles the working tree instead, with
# uncommitted and untracked (not ignored) files.
#
# Under podman there is no registry to pull from, so the base image is made here: debootstrap a minimal
# bookworm, tar it (without apt caches, docs, man pages and locales) and `podman import` it. The tarball is
# cached in ${GITSTAR_CACHE_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/gitstar}; delete it to refresh the base.
# Under Docker the base is debian:bookworm-slim from the registry.
#
# Sandbox settings (see docs/deploy.md): runc rather than crun, explicit ulimits, host network, never pull.
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
repo="$(cd "$here/.." && pwd)"

binaries=source
bin_dir="$repo/build/bin"
tag=localhost/gitstar-server:latest
engine="${GITSTAR_CONTAINER_ENGINE:-}"
save_to=""
install_tools=1
worktree=0
print_packages=0
base_image=localhost/gitstar-base:bookworm
cache_dir="${GITSTAR_CACHE_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/gitstar}"

usage() {
  sed -n '2,20p' "$0" | sed 's/^# \{0,1\}//'
  exit "${1:-0}"
}

while [ $# -gt 0 ]; do
  case "$1" in
    --binaries) binaries="$2"; shift 2 ;;
    --bin-dir) bin_dir="$(cd "$2" && pwd)"; shift 2 ;;
    --tag) tag="$2"; shift 2 ;;
    --engine) engine="$2"; shift 2 ;;
    --save) save_to="$2"; shift 2 ;;
    --no-install) install_tools=0; shift ;;
    --worktree) worktree=1; shift ;;
    --print-runtime-packages) print_packages=1; shift ;;
    -h | --help) usage 0 ;;
    *) echo "build-image.sh: unknown argument $1" >&2; usage 2 ;;
  esac
done
case "$binaries" in source | host) ;; *) echo "build-image.sh: --binaries is source or host" >&2; exit 2 ;; esac

# podman cannot raise limits above the ones it runs under, and its defaults are higher than this sandbox allows.
nproc_limit() {
  local hard pid_max
  hard="$(ulimit -Hu)"
  pid_max="$(cat /proc/sys/kernel/pid_max)"
  if [ "$hard" = unlimited ] || [ "$hard" -gt "$pid_max" ]; then echo "$pid_max"; else echo "$hard"; fi
}

log() { printf '[build-image %s] %s\n' "$(date +%H:%M:%S)" "$*" >&2; }

# The Debian packages that own the shared libraries the binaries load (what the runtime stage installs).
runtime_packages() {
  local files=()
  for f in gitstar-server gitstar gitstar-train; do [ -x "$bin_dir/$f" ] && files+=("$bin_dir/$f"); done
  ldd "${files[@]}" | awk '/=> \// { print $3 }' | sort -u | while read -r lib; do
    case "$lib" in "$repo"/* | */build*/lib/*) continue ;; esac
    # dpkg records the path a package ships (/lib/... on Debian 12), which may differ from the resolved one.
    local real owner=""
    real="$(readlink -f "$lib")"
    for candidate in "$lib" "$real" "${real#/usr}" "$(dirname "$lib")/$(basename "$real")"; do
      owner="$(dpkg -S "$candidate" 2>/dev/null | head -1 | cut -d: -f1)" && [ -n "$owner" ] && break
    done
    echo "${owner:-UNOWNED:$lib}"
  done | sort -u
}

if [ "$print_packages" -eq 1 ]; then
  runtime_packages | grep -v -E '^(libc6|libgcc-s1|libstdc\+\+6|zlib1g)$' | tr '\n' ' '
  echo
  exit 0
fi

if [ -z "$engine" ]; then
  engine=podman
  if ! command -v podman >/dev/null 2>&1 && command -v docker >/dev/null 2>&1; then engine=docker; fi
fi

if [ "$engine" = podman ] && [ "$install_tools" -eq 1 ]; then
  # The container tooling is an optional group: plain builds never install it, this script does.
  bash "$repo/deploy/install-deps.sh" --containers-only >&2
fi

debian_mirror() {
  local uri
  uri="$(awk '/^URIs:/ { print $2; exit }' /etc/apt/sources.list.d/debian.sources 2>/dev/null || true)"
  if [ -z "$uri" ]; then
    uri="$(awk '/^deb / { print $2; exit }' /etc/apt/sources.list 2>/dev/null || true)"
  fi
  echo "${uri:-http://deb.debian.org/debian}"
}

# Makes (or loads from the cache) the debootstrap base image. Podman only.
ensure_base_image() {
  if podman image exists "$base_image"; then
    log "base image $base_image present"
    return
  fi
  mkdir -p "$cache_dir"
  local tarball="$cache_dir/debian-bookworm-minbase.tar"
  if [ ! -s "$tarball" ]; then
    local mirror rootfs
    mirror="$(debian_mirror)"
    rootfs="$(mktemp -d "$cache_dir/rootfs.XXXXXX")"
    log "debootstrap bookworm from $mirror (about a minute; cached afterwards in $tarball)"
    debootstrap --variant=minbase bookworm "$rootfs" "$mirror" >"$cache_dir/debootstrap.log" 2>&1 || {
      tail -20 "$cache_dir/debootstrap.log" >&2
      rm -rf "$rootfs"
      exit 1
    }
    tar -C "$rootfs" --numeric-owner \
      --exclude=./var/cache/apt --exclude=./var/lib/apt/lists --exclude=./usr/share/doc \
      --exclude=./usr/share/man --exclude=./usr/share/locale --exclude=./usr/share/info \
      -cf "$tarball.partial" .
    mv "$tarball.partial" "$tarball"
    rm -rf "$rootfs"
  fi
  log "importing $tarball as $base_image"
  podman import --change 'CMD ["/bin/bash"]' "$tarball" "$base_image" >/dev/null
}

# The build context: only what the Containerfile copies, so the repository's build trees never enter it.
context="$(mktemp -d "${TMPDIR:-/tmp}/gitstar-image-context.XXXXXX")"
trap 'rm -rf "$context"' EXIT
mkdir -p "$context/src" "$context/bin" "$context/lib"
if [ "$binaries" = source ]; then
  if [ "$worktree" -eq 1 ]; then
    # The working tree as it is: tracked and untracked files that .gitignore does not exclude.
    (cd "$repo" && git ls-files -z --cached --others --exclude-standard |
      tar --null --no-recursion --ignore-failed-read -T - -cf -) | tar -C "$context/src" -xf -
  else
    # The committed tree, exactly what a fresh clone builds.
    git -C "$repo" archive --format=tar HEAD | tar -C "$context/src" -xf -
  fi
else
  for f in gitstar-server gitstar; do
    [ -x "$bin_dir/$f" ] || { echo "build-image.sh: $bin_dir/$f missing; build it first" >&2; exit 1; }
    cp "$bin_dir/$f" "$context/bin/"
  done
  # The trainer is optional: the RGP training Job needs it, the service does not.
  if [ -x "$bin_dir/gitstar-train" ]; then cp "$bin_dir/gitstar-train" "$context/bin/"; fi
  lib_dir="$(cd "$bin_dir/.." && pwd)/lib"
  if compgen -G "$lib_dir/*.so*" >/dev/null; then cp -P "$lib_dir"/*.so* "$context/lib/"; fi
fi
touch "$context/lib/.keep"

log "building $tag with $engine (binaries: $binaries)"
start=$(date +%s)
if [ "$engine" = podman ]; then
  ensure_base_image
  podman build --runtime runc --network=host --pull=never --format docker \
    --ulimit "nofile=$(ulimit -Hn):$(ulimit -Hn)" --ulimit "nproc=$(nproc_limit):$(nproc_limit)" \
    --build-arg BASE_IMAGE="$base_image" --build-arg GITSTAR_BINARIES="$binaries" \
    --build-arg BUILD_JOBS="$(nproc)" \
    -f "$here/Containerfile" -t "$tag" "$context" >&2
else
  docker build --network=host \
    --build-arg BASE_IMAGE=debian:bookworm-slim --build-arg GITSTAR_BINARIES="$binaries" \
    --build-arg BUILD_JOBS="$(nproc)" \
    -f "$here/Containerfile" -t "$tag" "$context" >&2
fi
log "built $tag in $(($(date +%s) - start)) s"

if [ -n "$save_to" ]; then
  mkdir -p "$(dirname "$save_to")"
  rm -f "$save_to"
  if [ "$engine" = podman ]; then
    podman save --format oci-archive -o "$save_to" "$tag"
  else
    docker save -o "$save_to" "$tag"
  fi
  log "saved $save_to ($(du -h "$save_to" | cut -f1))"
fi
echo "$tag"
