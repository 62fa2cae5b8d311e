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
# A seed for package:// names: a package found by name in a real directory (with a path escaping it) and one
# that is not, so the recursive walk of that directory runs.
cat > "$WORK/corpus/seed_package_uris.yaml" <<'YAML'
name: package_uris
package_path: [/usr/include]
robot: {type: point, lower: [0, 0], upper: [1, 1]}
start: [0.1, 0.1]
goal: [0.9, 0.9]
objects:
  - name: walked
    shapes:
      - {type: mesh, file: package://no_such_pkg/meshes/part.stl, scale: [1, 1, 1]}
  - name: direct
    shapes:
      - {type: octree, file: package://eigen3/../escape.bt}
YAML

SOURCES="$REPO/tests/fuzz/scene_loader_fuzz.cpp
         $REPO/planner/src/scene/SceneLoader.cpp $REPO/planner/src/scene/Scene.cpp
         $REPO/planner/src/scene/SceneHash.cpp $REPO/planner/src/scene/Shape.cpp
         $REPO/planner/src/scene/MeshFiles.cpp $REPO/planner/src/scene/PaddedMesh.cpp
         $REPO/planner/src/scene/PaddedOctree.cpp $REPO/planner/src/robot/BuiltinArm.cpp
         $REPO/planner/src/robot/PackagePath.cpp"
if [ ! -x "$WORK/scene_loader_fuzz" ] || [ -n "$(find $SOURCES -newer "$WORK/scene_loader_fuzz")" ]; then
  # shellcheck disable=SC2086
  clang++ -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
    -I"$REPO/planner/include" -isystem /usr/include/eigen3 $SOURCES \
    -lyaml-cpp -lassimp -loctomap -loctomath -lcrypto -o "$WORK/scene_loader_fuzz"
fi
cd "$WORK"
exec ./scene_loader_fuzz -max_total_time="$SECONDS_TO_RUN" -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
  -print_final_stats=1 corpus
