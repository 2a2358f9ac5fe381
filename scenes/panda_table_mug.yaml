# panda_table_mug - the second robot (issue: generality): our Panda-like 7-DoF arm with a
# parallel-jaw gripper on a table, a mug beside a box obstacle.
# World: the table's corner frame on the floor, +z up; the arm stands on the table top at the
# origin of x and y, facing +x. Metres. Meshes from tools/generate-scene-meshes.
format: 1
name: panda_table_mug
description: Panda-like arm with a parallel-jaw gripper; mug on a table next to a box obstacle (7 DoF)

robot:
  urdf: ../robots/panda_like/panda_like.urdf
  hands: ../robots/panda_like/panda_like.hands.yaml
  base_pose: {xyz: [0, 0, 0.75], rpy: [0, 0, 0]}
  start:                            # the arm's "ready" pose: flange 0.31 m ahead, 0.59 m up, pointing down
    panda_joint1: 0
    panda_joint2: -0.785398
    panda_joint3: 0
    panda_joint4: -2.356194
    panda_joint5: 0
    panda_joint6: 1.570796
    panda_joint7: 0.785398

environment:
  # table x [-0.30, 0.90], y [-0.60, 0.60], z [0, 0.75]
  - name: table
    shape: {box: [1.2, 1.2, 0.75]}
    pose: {xyz: [0.3, 0, 0.375], rpy: [0, 0, 0]}
    friction: 0.5
  # box obstacle x [0.49, 0.61], y [-0.08, -0.04], z [0.75, 0.95]: 56 mm from the mug's -y side
  - name: box
    shape: {box: [0.12, 0.04, 0.20]}
    pose: {xyz: [0.55, -0.06, 0.85], rpy: [0, 0, 0]}
    friction: 0.5

object:
  # mug: outer diameter 0.068, height 0.095, wall 0.004, handle turned to +y; on the table at
  # (0.55, 0.05)
  name: mug
  mesh: meshes/mug.obj
  pose: {xyz: [0.55, 0.05, 0.75], rpy: [0, 0, -1.5707963268]}
  mass: 0.25
  friction: 0.6

task:
  hands: [gripper]
  groups: {gripper: arm}
  lift_height: 0.10
  support: table

cameras:
  front: {position: [1.9, 1.1, 1.55], target: [0.45, 0.0, 0.85], up: [0, 0, 1], fov_deg: 40, width: 640, height: 480}
  side: {position: [0.5, -1.7, 1.3], target: [0.45, 0.0, 0.85], up: [0, 0, 1], fov_deg: 40, width: 640, height: 480}
