# quality_over_time - geometry as in the shared reference scenes.md, section quality_over_time.
# World = robot frame on the floor: +y forward, +x to the robot's right, +z up; metres.
# Meshes come from tools/generate-scene-meshes (origin at the centre of the base).
format: 1
name: quality_over_time
description: Fig. 11/12 - cereal box on a table, anytime grasp quality over 10 s per hand; right hand here (hip + right arm), the left-hand run uses the left hand and torso_left_arm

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
  # x [-0.50, 0.50], y [0.50, 1.10], z [0, 0.85]
  - name: table
    shape: {box: [1, 0.6, 0.85]}
    pose: {xyz: [0, 0.8, 0.425], rpy: [0, 0, 0]}
    friction: 0.5

object:
  # cereal-box-like box 0.19 (x) x 0.06 (y) x 0.25 (z) standing at (0, 0.66)
  name: cereal_box
  mesh: meshes/cereal_box.obj
  pose: {xyz: [0, 0.66, 0.85], rpy: [0, 0, 0]}
  mass: 0.35
  friction: 0.5

task:
  hands: [right]                    # the experiment is run once per hand (see description)
  groups: {right: torso_right_arm}
  lift_height: 0.10
  support: table

cameras:                          # front: 2.2 m from the target, front-left of the robot, 1.6 m high; side: from the right
  front: {position: [-1.492, 2.152, 1.6], target: [0, 0.66, 0.975], up: [0, 0, 1], fov_deg: 45, width: 640, height: 480}
  side: {position: [2.109, 0.66, 1.6], target: [0, 0.66, 0.975], up: [0, 0, 1], fov_deg: 45, width: 640, height: 480}
