# sideboard_wok - geometry as in the shared reference scenes.md, section sideboard_wok.
# World = robot frame on the floor: +y forward, +x to the robot's right, +z up; metres.
# Meshes come from tools/generate-scene-meshes (origin at the centre of the base).
format: 1
name: sideboard_wok
description: Table I rows 3-4 - wok with two loop handles on a sideboard; both hands, both arms with the hip fixed (14 DoF)

robot:
  urdf: ../robots/armar3/armar3.urdf
  hands: ../robots/armar3/armar3.hands.yaml
  base_pose: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
  start:                            # "arms ready" (scenes.md), the start of the authors' demo
    Shoulder_1_R: 0.85
    Shoulder_2_R: 0.0
    Upperarm_R: -0.16
    Elbow_R: 0.55
    Shoulder_1_L: 0.85
    Shoulder_2_L: 0.0
    Upperarm_L: 0.16
    Elbow_L: 0.55

environment:
  # x [-0.70, 0.70], y [0.38, 0.98], z [0, 0.88]
  - name: sideboard
    shape: {box: [1.4, 0.6, 0.88]}
    pose: {xyz: [0, 0.68, 0.44], rpy: [0, 0, 0]}
    friction: 0.5

object:
  # bowl diameter 0.36 at the rim, depth 0.10, wall 0.003, flat foot diameter 0.12; loop handles
  # along +-x (0.10 wide, bar diameter 0.018, reaching 0.04 beyond the rim, top at rim height);
  # foot on the sideboard, bowl centre at (0, 0.56)
  name: wok
  mesh: meshes/wok.obj
  pose: {xyz: [0, 0.56, 0.88], rpy: [0, 0, 0]}
  mass: 1.2
  friction: 0.5

task:
  hands: [left, right]              # bimanual; hip fixed at 0 (the groups have no hip joints)
  groups: {left: left_arm, right: right_arm}
  lift_height: 0.10                 # both hands together, hold 3 s
  support: sideboard

cameras:                          # front: 2.2 m from the target, front-left of the robot, 1.6 m high; side: from the right
  front: {position: [-1.482, 2.042, 1.6], target: [0, 0.56, 0.93], up: [0, 0, 1], fov_deg: 45, width: 640, height: 480}
  side: {position: [2.095, 0.56, 1.6], target: [0, 0.56, 0.93], up: [0, 0, 1], fov_deg: 45, width: 640, height: 480}
