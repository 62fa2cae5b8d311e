#!/usr/bin/env bash
# The README's first command: installs the dependencies, builds, starts gitstar-server on loopback and has the
# gitstar client plan on the built-in default scene, printing each streamed improvement and the final path.
# Extra arguments replace the default plan arguments, e.g. `deploy/demo.sh --problem dividing_walls --dim 8`.
set -euo pipefail
cd "$(dirname "$0")/.."
bash deploy/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)" --target gitstar-server gitstar gitstar-bench
if [ $# -eq 0 ]; then
  set -- --problem cup_placement --time 1
fi
exec bash client/demo.sh build "$@"
