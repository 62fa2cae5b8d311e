# Built-in scene: from inside an oven to a shelf in a cluttered kitchen corner.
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
