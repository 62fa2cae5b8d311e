# A test scene with every file-based shape: STL and OBJ meshes and an OctoMap .bt file.
name: meshes_and_octree
robot:
  type: chain
  urdf: tree_robot.urdf
start: [0.1, 0.0, 0.0, 0.0]
goal: [0.4, 1.0, 0.3, -0.3]
objects:
  - name: tetra
    pose: {position: [1, 0, 0]}
    shapes:
      - {type: mesh, file: tetra.stl}
  - name: cube
    pose: {position: [0, 1, 0.5], orientation: {w: 0.7071067811865476, x: 0, y: 0, z: 0.7071067811865476}}
    shapes:
      - {type: mesh, file: cube.obj, scale: [2, 2, 2]}
  - name: pile
    pose: {position: [-1, 0, 0]}
    shapes:
      - {type: octree, file: pile.bt}
