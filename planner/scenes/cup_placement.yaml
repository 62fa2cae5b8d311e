# Built-in scene: place a cup under a tap between two holders (after the GIT* paper's real-robot task).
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
