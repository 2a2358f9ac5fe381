# sideboard_bowl_ketchup - geometry as in the shared reference scenes.md, section sideboard_bowl_ketchup.
# World = robot frame on the floor: +y forward, +x to the robot's right, +z up; metres.
# Meshes come from tools/generate-scene-meshes (origin at the centre of the base).
format: 1
name: sideboard_bowl_ketchup
description: Table I row 5 - bowl on a sideboard next to a ketchup bottle; both hands, both arms with the hip fixed (14 DoF)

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
  # ketchup bottle: cylinder diameter 0.06, height 0.20 with a rounded cap, centre (-0.18, 0.52):
  # 0.041 from the bowl rim on the left hand's side. Static for the planner, free in the simulator.
  - name: ketchup
    shape: {mesh: meshes/ketchup.obj}
    pose: {xyz: [-0.18, 0.52, 0.88], rpy: [0, 0, 0]}
    friction: 0.5
    dynamic: {mass: 0.5}

object:
  # diameter 0.22 at the rim, height 0.09, wall 0.004, flat foot diameter 0.09; centre (0, 0.54)
  name: bowl
  mesh: meshes/bowl.obj
  pose: {xyz: [0, 0.54, 0.88], rpy: [0, 0, 0]}
  mass: 0.40
  friction: 0.5

task:
  hands: [left, right]              # bimanual; hip fixed at 0 (the groups have no hip joints)
  groups: {left: left_arm, right: right_arm}
  lift_height: 0.10                 # both hands together, hold 3 s
  support: sideboard

cameras:                          # front: 2.2 m from the target, front-left of the robot, 1.6 m high; side: from the right
  front: {position: [-1.542, 2.022, 1.6], target: [-0.06, 0.54, 0.93], up: [0, 0, 1], fov_deg: 45, width: 640, height: 480}
  side: {position: [2.035, 0.54, 1.6], target: [-0.06, 0.54, 0.93], up: [0, 0, 1], fov_deg: 45, width: 640, height: 480}
