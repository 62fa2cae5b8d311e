# Built-in scene: move from the lower shelf into a slot on the third shelf; the slot leaves 5 mm above and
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
