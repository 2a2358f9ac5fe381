# kitchen_drawer_cup - geometry as in the shared reference scenes.md, section kitchen_drawer_cup.
# World = robot frame on the floor: +y forward, +x to the robot's right, +z up; metres.
# Meshes come from tools/generate-scene-meshes (origin at the centre of the base).
format: 1
name: kitchen_drawer_cup
description: Table I rows 1-2 - measuring cup in a drawer pulled out under the counter top; right hand, hip + right arm (10 DoF)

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
  # Counter x [-0.60, 0.60], y [0.70, 1.30], z [0, 0.90], built from boxes around the drawer
  # cavity x [-0.005, 0.465], y [0.70, 1.13], z [0.695, 0.86]: the drawer (below) has 5 mm
  # clearance at its sides and bottom, 80 mm under the top slab, and room to close (0.43 deep).
  # top slab, z [0.86, 0.90]: covers the drawer from y = 0.70 to 0.82
  - name: counter_top
    shape: {box: [1.2, 0.6, 0.04]}
    pose: {xyz: [0, 1.0, 0.88], rpy: [0, 0, 0]}
    friction: 0.5
  # side left of the cavity
  - name: counter_left
    shape: {box: [0.595, 0.6, 0.86]}
    pose: {xyz: [-0.3025, 1.0, 0.43], rpy: [0, 0, 0]}
    friction: 0.5
  # side right of the cavity
  - name: counter_right
    shape: {box: [0.135, 0.6, 0.86]}
    pose: {xyz: [0.5325, 1.0, 0.43], rpy: [0, 0, 0]}
    friction: 0.5
  # below the cavity
  - name: counter_plinth
    shape: {box: [0.47, 0.6, 0.695]}
    pose: {xyz: [0.23, 1.0, 0.3475], rpy: [0, 0, 0]}
    friction: 0.5
  # behind the cavity
  - name: counter_back
    shape: {box: [0.47, 0.17, 0.165]}
    pose: {xyz: [0.23, 1.215, 0.7775], rpy: [0, 0, 0]}
    friction: 0.5
  # Drawer pulled out 0.30 m: outer x [0, 0.46], y [0.40, 0.82]; bottom z [0.70, 0.72]; walls
  # 0.012 thick standing on the bottom up to z = 0.78 (60 mm high sides). Inside: x [0.012, 0.448],
  # y [0.412, 0.808]; open from above for y [0.412, 0.70] (in front of the counter).
  - name: drawer_bottom
    shape: {box: [0.46, 0.42, 0.02]}
    pose: {xyz: [0.23, 0.61, 0.71], rpy: [0, 0, 0]}
    friction: 0.5
  - name: drawer_front
    shape: {box: [0.46, 0.012, 0.06]}
    pose: {xyz: [0.23, 0.406, 0.75], rpy: [0, 0, 0]}
    friction: 0.5
  - name: drawer_back
    shape: {box: [0.46, 0.012, 0.06]}
    pose: {xyz: [0.23, 0.814, 0.75], rpy: [0, 0, 0]}
    friction: 0.5
  - name: drawer_left
    shape: {box: [0.012, 0.396, 0.06]}
    pose: {xyz: [0.006, 0.61, 0.75], rpy: [0, 0, 0]}
    friction: 0.5
  - name: drawer_right
    shape: {box: [0.012, 0.396, 0.06]}
    pose: {xyz: [0.454, 0.61, 0.75], rpy: [0, 0, 0]}
    friction: 0.5

object:
  # outer diameter 0.090, height 0.110, wall 0.003, handle ring on its -x side; standing on the
  # drawer bottom with its axis at (0.393, 0.485): 0.010 from the inner right wall (x 0.448),
  # 0.028 from the inner front wall (y 0.412)
  name: cup
  mesh: meshes/measuring_cup.obj
  pose: {xyz: [0.393, 0.485, 0.72], rpy: [0, 0, 0]}
  mass: 0.20
  friction: 0.6

task:
  hands: [right]
  groups: {right: torso_right_arm}
  lift_height: 0.10                 # raise 0.10 m, hold 3 s
  support: drawer_bottom

cameras:                          # both look at the cup from above the drawer's open part (y < 0.70):
                                  # front from beyond the counter, facing the robot; side from its right
  front: {position: [0.70, 1.45, 1.85], target: [0.36, 0.50, 0.82], up: [0, 0, 1], fov_deg: 45, width: 640, height: 480}
  side: {position: [2.432, 0.485, 1.6], target: [0.393, 0.485, 0.775], up: [0, 0, 1], fov_deg: 45, width: 640, height: 480}
