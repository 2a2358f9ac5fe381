# bike - geometry as in the shared reference scenes.md, section bike.
# World = robot frame on the floor: +y forward, +x to the robot's right, +z up; metres.
# Meshes come from tools/generate-scene-meshes (origin at the centre of the base).
format: 1
name: bike
description: Table I row 6 - city bike held upright by a stand; both hands on the frame, both arms with the hip fixed (14 DoF)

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
  # stand: a base plate 1.72 x 0.20 x 0.010 on the floor under both wheels, and two blocks
  # (x [-0.60, -0.40]) whose inner faces touch the rear tyre's sides (y = 0.55 +- 0.02)
  - name: bike_stand
    shape: {mesh: meshes/bike_stand.obj}
    pose: {xyz: [0, 0.55, 0], rpy: [0, 0, 0]}
    friction: 0.8

object:
  # frame plane = the x-z plane at y = 0.55, front wheel toward +x; wheels diameter 0.62 (tyre
  # tube 0.04, no spokes), wheelbase 1.00; tyres on the stand's plate (z = 0.01), so that the
  # top tube (diameter 0.035, x -0.25 .. 0.25) is at z = 0.95 and the handlebar (diameter 0.025,
  # 0.45 wide, above the steerer at x = 0.21) at z = 1.05
  name: bike
  mesh: meshes/bike.obj
  pose: {xyz: [0, 0.55, 0.01], rpy: [0, 0, 0]}
  mass: 9.0
  friction: 0.7

task:
  hands: [left, right]              # bimanual; hip fixed at 0 (the groups have no hip joints)
  groups: {left: left_arm, right: right_arm}
  lift_height: 0.05                 # both hands together, hold 3 s
  support: bike_stand

cameras:                          # front: 2.2 m from the target, front-left of the robot, 1.6 m high; side: from the right
  front: {position: [-1.449, 1.999, 1.6], target: [0, 0.55, 0.8], up: [0, 0, 1], fov_deg: 45, width: 640, height: 480}
  side: {position: [2.049, 0.55, 1.6], target: [0, 0.55, 0.8], up: [0, 0, 1], fov_deg: 45, width: 640, height: 480}
