#!/usr/bin/env bash
# Installs the dependencies, builds, and runs the main job on a built-in default (the README's first command).
set -euo pipefail
cd "$(dirname "$0")/.."
bash deploy/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
exec build/bin/gitstar-bench --problem dividing_walls --dim 4 --runs 10 --time 0.3 \
  --planners eitstar,rrtconnect,bitstar,abitstar,aitstar
