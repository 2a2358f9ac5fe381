# reference_can - geometry as in the shared reference scenes.md, section reference_can.
# World = robot frame on the floor: +y forward, +x to the robot's right, +z up; metres.
# Meshes come from tools/generate-scene-meshes (origin at the centre of the base).
format: 1
name: reference_can
description: The authors' GraspRRT demo task - can on a sideboard next to a cereal box; left hand, hip + left arm (10 DoF)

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
  # x [-0.642, 0.608], y [0.36, 1.339], z [0.037, 0.932] (as in the demo scene)
  - name: sideboard
    shape: {box: [1.25, 0.979, 0.895]}
    pose: {xyz: [-0.017, 0.8495, 0.4845], rpy: [0, 0, 0]}
    friction: 0.5
  # obstacle 0.136 (x) x 0.040 (y) x 0.190 (z) standing on the sideboard at (0.090, 0.570)
  - name: cereal_box
    shape: {box: [0.136, 0.04, 0.19]}
    pose: {xyz: [0.09, 0.57, 1.027], rpy: [0, 0, 0]}
    friction: 0.5

object:
  # cylinder diameter 0.071, height 0.119, standing on the sideboard at (-0.055, 0.620)
  name: can
  mesh: meshes/can.obj
  pose: {xyz: [-0.055, 0.62, 0.932], rpy: [0, 0, 0]}
  mass: 0.35
  friction: 0.5

task:
  hands: [left]
  groups: {left: torso_left_arm}
  lift_height: 0.10
  support: sideboard

cameras:                          # front: 2.2 m from the target, front-left of the robot, 1.6 m high; side: from the right
  front: {position: [-1.55, 2.115, 1.6], target: [-0.055, 0.62, 0.9915], up: [0, 0, 1], fov_deg: 45, width: 640, height: 480}
  side: {position: [2.059, 0.62, 1.6], target: [-0.055, 0.62, 0.9915], up: [0, 0, 1], fov_deg: 45, width: 640, height: 480}
