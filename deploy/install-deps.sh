#!/usr/bin/env bash
# Installs every Debian 12 package that building, testing and demoing gitstar needs.
# Idempotent: packages already present are left alone. Works as root or through sudo.
#
#   install-deps.sh                   build, test and demo packages
#   install-deps.sh --with-containers also the container tooling (podman, buildah, runc, debootstrap, ...)
#   install-deps.sh --containers-only only the container tooling; deploy/build-image.sh calls this itself, so a
#                                     plain build never pulls podman in
set -euo pipefail

groups=base
case "${1:-}" in
  "") ;;
  --with-containers) groups="base containers" ;;
  --containers-only) groups=containers ;;
  *)
    echo "usage: install-deps.sh [--with-containers | --containers-only]" >&2
    exit 2
    ;;
esac

if [ "$(id -u)" -eq 0 ]; then
  SUDO=()
elif command -v sudo >/dev/null 2>&1; then
  SUDO=(sudo)
else
  echo "install-deps.sh: run as root or install sudo" >&2
  exit 1
fi

PACKAGES=(
  # toolchain
  build-essential cmake pkg-config git clang-format clang
  # planner library
  libompl-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libboost-program-options-dev libode-dev libfcl-dev libccd-dev liboctomap-dev libeigen3-dev
  libyaml-cpp-dev liburdfdom-dev libassimp-dev libssl-dev nlohmann-json3-dev
  # service
  libgrpc++-dev libgrpc-dev protobuf-compiler-grpc libprotobuf-dev protobuf-compiler
  cyclonedds-dev cyclonedds-tools prometheus-cpp-dev libcli11-dev libspdlog-dev
  # tests, benchmarks, plots
  libgtest-dev libgmock-dev libbenchmark-dev gnuplot-nox ompl-demos python3 python3-grpcio
  python3-protobuf prometheus openssl curl
  # deploy structural tests (rendered Kubernetes and compose YAML)
  python3-yaml
)
# kubectl renders the kustomize overlays in the deploy tests; keep any kubectl that is already there.
if ! command -v kubectl >/dev/null 2>&1; then
  PACKAGES+=(kubernetes-client)
fi

# Container tooling for deploy/build-image.sh and deploy/smoke-test.sh (see docs/deploy.md).
CONTAINER_PACKAGES=(podman buildah runc uidmap fuse-overlayfs slirp4netns debootstrap catatonit)

wanted=()
for group in $groups; do
  case "$group" in
    base) wanted+=("${PACKAGES[@]}") ;;
    containers) wanted+=("${CONTAINER_PACKAGES[@]}") ;;
  esac
done

missing=()
for p in "${wanted[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ "${#missing[@]}" -eq 0 ]; then
  echo "install-deps.sh: all ${#wanted[@]} packages present ($groups)"
  exit 0
fi

echo "install-deps.sh: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${SUDO[@]}" apt-get update -q
# policy-rc.d keeps packages such as prometheus from starting daemons on install.
if [ ! -e /usr/sbin/policy-rc.d ]; then
  printf '#!/bin/sh\nexit 101\n' | "${SUDO[@]}" tee /usr/sbin/policy-rc.d >/dev/null
  "${SUDO[@]}" chmod +x /usr/sbin/policy-rc.d
  trap '"${SUDO[@]}" rm -f /usr/sbin/policy-rc.d' EXIT
fi
"${SUDO[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
