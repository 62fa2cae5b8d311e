#!/usr/bin/env bash
# Installs the dependencies, builds everything and runs every test (the README's second command).
set -euo pipefail
cd "$(dirname "$0")/.."
bash deploy/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
# A test that fails once on a loaded machine is run once more; a second failure fails the run.
ctest --test-dir build --output-on-failure --timeout 900 --repeat until-pass:2 "$@"
