#include "gitstar/planner/scene/BuiltinScenes.h"

// The texts below are planner/scenes/<name>.yaml verbatim; test_scene_builtin checks that both copies stay
// identical, so edit the .yaml files and paste them here.

namespace gitstar
{
    namespace scene
    {
        std::vector<std::string> builtinSceneNames()
        {
            return {"cup_placement", "shelf_insertion", "kitchen"};
        }

        std::string builtinSceneYaml(const std::string &name)
        {
            if (name == "cup_placement")
            {
                return R"gitstar(# Built-in scene: place a cup under a tap between two holders (after the GIT* paper's real-robot task).
name: cup_placement
budget: 1.0
resolution: 0.002
robot:
  type: chain
  urdf: builtin:panda7
start: [0.776661, 0.504699, -2.019169, -1.482898, 0.472028, 1.281114, 2.775151]
goal: [0.679455, -0.518888, -0.636384, -2.264202, -2.796697, 2.829199, 0.155148]
objects:
  - name: floor
    shapes:
      - {type: halfspace, normal: [0, 0, 1], offset: -0.04}
  - name: table
    pose: {position: [0.6, 0, 0.38]}
    shapes:
      - {type: box, size: [0.6, 1.2, 0.04]}
  - name: tap
    pose: {position: [0.75, 0, 0.4]}
    shapes:
      - {type: cylinder, radius: 0.025, length: 0.5, pose: {position: [0, 0, 0.25]}}
      - {type: capsule, radius: 0.02, length: 0.2, pose: {position: [-0.1, 0, 0.45], rpy: [0, 1.5707963267948966, 0]}}
      - {type: cone, radius: 0.03, length: 0.05, pose: {position: [-0.2, 0, 0.42], rpy: [3.141592653589793, 0, 0]}}
  - name: holder_left
    pose: {position: [0.56, 0.1375, 0.47]}
    shapes:
      - {type: box, size: [0.18, 0.045, 0.14]}
  - name: holder_right
    pose: {position: [0.56, -0.1375, 0.47]}
    shapes:
      - {type: box, size: [0.18, 0.045, 0.14]}
  - name: cup_stack
    pose: {position: [0.4, -0.35, 0.47]}
    shapes:
      - {type: cylinder, radius: 0.045, length: 0.14}
)gitstar";
            }
            if (name == "shelf_insertion")
            {
                return R"gitstar(# Built-in scene: move from the lower shelf into a slot on the third shelf; the slot leaves 5 mm above and
# below the hand (the tightest clearance), 5 cm either side.
name: shelf_insertion
budget: 5.0
resolution: 0.002
robot:
  type: chain
  urdf: builtin:panda7
start: [0.981971, 1.315985, -1.384311, -1.574397, 0.030738, 0.571316, 0.790047]
goal: [0.629857, -0.277999, -0.668891, -1.779544, -2.217082, 3.166377, -0.310011]
# The hand slides into the slot along +x, as it would under MoveIt's Cartesian approach; the planners get these
# 8 cm as waypoints, without which EIT* connects the slot in about 40 % of 5 s runs (docs/scenes.md).
goal_approach: {link: panda_tcp, direction: [1, 0, 0], distance: 0.08}
objects:
  - name: floor
    shapes:
      - {type: halfspace, normal: [0, 0, 1], offset: -0.04}
  - name: shelf_back
    pose: {position: [0.84, 0, 0.5]}
    shapes:
      - {type: box, size: [0.02, 1, 1]}
  - name: shelf_side_left
    pose: {position: [0.685, 0.51, 0.5]}
    shapes:
      - {type: box, size: [0.29, 0.02, 1]}
  - name: shelf_side_right
    pose: {position: [0.685, -0.51, 0.5]}
    shapes:
      - {type: box, size: [0.29, 0.02, 1]}
  - name: shelf_board_1
    pose: {position: [0.685, 0, 0.19]}
    shapes:
      - {type: box, size: [0.29, 1, 0.02]}
  - name: shelf_board_2
    pose: {position: [0.685, 0, 0.46]}
    shapes:
      - {type: box, size: [0.29, 1, 0.02]}
  - name: shelf_board_3
    pose: {position: [0.685, 0, 0.6525]}
    shapes:
      - {type: box, size: [0.29, 1, 0.02]}
  - name: slot_ceiling
    pose: {position: [0.685, 0, 0.7475]}
    shapes:
      - {type: box, size: [0.29, 1, 0.02]}
  - name: slot_divider_left
    pose: {position: [0.685, 0.16, 0.7]}
    shapes:
      - {type: box, size: [0.29, 0.02, 0.075]}
  - name: slot_divider_right
    pose: {position: [0.685, -0.16, 0.7]}
    shapes:
      - {type: box, size: [0.29, 0.02, 0.075]}
  - name: shelf_top
    pose: {position: [0.685, 0, 0.99]}
    shapes:
      - {type: box, size: [0.29, 1, 0.02]}
  - name: container_on_shelf
    pose: {position: [0.68, 0.32, 0.7305]}
    shapes:
      - {type: cylinder, radius: 0.06, length: 0.125}
)gitstar";
            }
            if (name == "kitchen")
            {
                return R"gitstar(# Built-in scene: from inside an oven to a shelf in a cluttered kitchen corner.
name: kitchen
budget: 10.0
resolution: 0.002
robot:
  type: chain
  urdf: builtin:panda7
start: [-1.503976, -1.515832, 1.362064, -1.926050, -0.632356, 3.492494, 0.078594]
goal: [-0.275348, 0.042237, -0.246830, -1.472101, 1.481007, 2.617328, 2.471723]
# The hand leaves the oven through its door, along -x, before it turns to the shelf (docs/scenes.md).
start_retreat: {link: panda_tcp, direction: [-1, 0, 0], distance: 0.2}
objects:
  - name: floor
    shapes:
      - {type: halfspace, normal: [0, 0, 1], offset: -0.04}
  - name: oven_bottom
    pose: {position: [0.65, 0.375, 0.21]}
    shapes:
      - {type: box, size: [0.4, 0.45, 0.02]}
  - name: oven_top
    pose: {position: [0.65, 0.375, 0.54]}
    shapes:
      - {type: box, size: [0.4, 0.45, 0.02]}
  - name: oven_back
    pose: {position: [0.84, 0.375, 0.375]}
    shapes:
      - {type: box, size: [0.02, 0.45, 0.35]}
  - name: oven_left
    pose: {position: [0.65, 0.59, 0.375]}
    shapes:
      - {type: box, size: [0.4, 0.02, 0.35]}
  - name: oven_right
    pose: {position: [0.65, 0.16, 0.375]}
    shapes:
      - {type: box, size: [0.4, 0.02, 0.35]}
  - name: oven_door
    pose: {position: [0.35, 0.375, 0.21]}
    shapes:
      - {type: box, size: [0.2, 0.41, 0.02]}
  - name: counter
    pose: {position: [0.575, 0.45, 0.1]}
    shapes:
      - {type: box, size: [0.65, 0.7, 0.2]}
  - name: oven_rack
    pose: {position: [0.65, 0.375, 0.305]}
    shapes:
      - {type: box, size: [0.36, 0.41, 0.01]}
  - name: shelf_side_a
    pose: {position: [0.6, -0.61, 0.55]}
    shapes:
      - {type: box, size: [0.3, 0.02, 1.1]}
  - name: shelf_side_b
    pose: {position: [0.6, -0.09, 0.55]}
    shapes:
      - {type: box, size: [0.3, 0.02, 1.1]}
  - name: shelf_board_low
    pose: {position: [0.6, -0.35, 0.44]}
    shapes:
      - {type: box, size: [0.3, 0.5, 0.02]}
  - name: shelf_board_mid
    pose: {position: [0.6, -0.35, 0.64]}
    shapes:
      - {type: box, size: [0.3, 0.5, 0.02]}
  - name: shelf_board_high
    pose: {position: [0.6, -0.35, 0.91]}
    shapes:
      - {type: box, size: [0.3, 0.5, 0.02]}
  - name: wall
    shapes:
      - {type: halfspace, normal: [-1, 0, 0], offset: -0.9}
  - name: bottle_1
    pose: {position: [0.62, -0.45, 0.75]}
    shapes:
      - {type: cylinder, radius: 0.035, length: 0.2}
      - {type: cone, radius: 0.035, length: 0.06, pose: {position: [0, 0, 0.13]}}
  - name: bottle_2
    pose: {position: [0.3, -0.3, 0.1]}
    shapes:
      - {type: capsule, radius: 0.03, length: 0.14}
  - name: fruit
    pose: {position: [0.35, 0.7, 0.26]}
    shapes:
      - {type: sphere, radius: 0.06}
  - name: mug
    pose: {position: [0.6, -0.3, 0.45], rpy: [0, 0, 0.4]}
    shapes:
      - type: mesh
        vertices: [[-0.04, -0.04, 0], [0.04, -0.04, 0], [0.04, 0.04, 0], [-0.04, 0.04, 0], [0, 0, 0.09]]
        triangles: [[0, 2, 1], [0, 3, 2], [0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]]
  - name: clutter_pile
    pose: {position: [-0.35, 0.45, 0]}
    shapes:
      - type: octree
        resolution: 0.04
        points: [[0, 0, 0.02], [0.04, 0, 0.02], [0, 0.04, 0.02], [0.04, 0.04, 0.02], [0.02, 0.02, 0.06], [-0.04, 0.02, 0.02], [0.02, -0.04, 0.02], [0.02, 0.02, 0.1]]
)gitstar";
            }
            return {};
        }
    }  // namespace scene
}  // namespace gitstar
