#!/bin/sh
# Builds the scene-loader fuzz target with clang++ -fsanitize=fuzzer,address,undefined (outside the main g++
# CMake build) and runs it. Usage: tests/fuzz/run_scene_loader_fuzz.sh [seconds] [work-dir]
# Findings (crash-*, timeout-*, oom-*) are left in the work directory.
set -eu
SECONDS_TO_RUN=${1:-60}
REPO=$(cd "$(dirname "$0")/../.." && pwd)
WORK=${2:-$REPO/build-fuzz}
mkdir -p "$WORK/corpus"
cp "$REPO"/planner/scenes/*.yaml "$REPO"/tests/data/scene/*.yaml "$WORK/corpus/"
# A seed for the robot fields the scene files above do not use (package_path, padding, allowed pairs).
cat > "$WORK/corpus/seed_robot_fields.yaml" <<'YAML'
name: robot_fields
robot:
  type: chain
  urdf: tree_robot.urdf
  padding: 0.01
  self_collision: true
  package_path: [., meshes, /nonexistent]
  allowed_collisions: [[a, b]]
start: [0, 0, 0, 0]
goal: [0.1, 0.1, 0.1, 0.1]
objects:
  - name: padded_mesh
    shapes:
      - {type: mesh, vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], triangles: [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]}
YAML

SOURCES="$REPO/tests/fuzz/scene_loader_fuzz.cpp
         $REPO/planner/src/scene/SceneLoader.cpp $REPO/planner/src/scene/Scene.cpp
         $REPO/planner/src/scene/SceneHash.cpp $REPO/planner/src/scene/Shape.cpp
         $REPO/planner/src/scene/MeshFiles.cpp $REPO/planner/src/scene/PaddedMesh.cpp
         $REPO/planner/src/scene/PaddedOctree.cpp $REPO/planner/src/robot/BuiltinArm.cpp"
if [ ! -x "$WORK/scene_loader_fuzz" ] || [ -n "$(find $SOURCES -newer "$WORK/scene_loader_fuzz")" ]; then
  # shellcheck disable=SC2086
  clang++ -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
    -I"$REPO/planner/include" -isystem /usr/include/eigen3 $SOURCES \
    -lyaml-cpp -lassimp -loctomap -loctomath -lcrypto -o "$WORK/scene_loader_fuzz"
fi
cd "$WORK"
exec ./scene_loader_fuzz -max_total_time="$SECONDS_TO_RUN" -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
  -print_final_stats=1 corpus
