#!/usr/bin/env bash
# Installs every Debian 12 package that building, testing and demoing gitstar needs.
# Idempotent: packages already present are left alone. Works as root or through sudo.
set -euo pipefail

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
  build-essential cmake pkg-config git clang-format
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
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ "${#missing[@]}" -eq 0 ]; then
  echo "install-deps.sh: all ${#PACKAGES[@]} packages present"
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
