# compare_obstacle_paper_sets - compare_obstacle.yaml with the authors' collision sets (robot.unchecked_pairs).
# compare_obstacle - geometry as in the shared reference scenes.md, section compare_free / compare_obstacle.
# World = robot frame on the floor: +y forward, +x to the robot's right, +z up; metres.
# Meshes come from tools/generate-scene-meshes (origin at the centre of the base).
format: 1
name: compare_obstacle_paper_sets
description: Table II - imperfect spray-bottle model on a table, a board blocks its right side; right hand, hip + right arm (10 DoF)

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
  # The authors' collision sets (Simox scene GraspRrt/planning.xml, algorithm-notes.md): for the
  # right arm only "ColModel Robot Moving Right" (upper arm, forearm, palms, fingers) is checked
  # against "Body2" (platform, torso, head, the left arm and hand); links in neither set are never
  # checked against the robot. So below: no pair within the body and the unlisted links, none
  # within the moving set and the unlisted links, except the hand's own pairs (closing the hand
  # needs finger-finger and finger-palm contact). The environment and the object are still
  # checked against every link (the authors leave the unlisted links out there too). Plans here
  # may put the left forearm into the platform box when the hip tilts: for reproducing the
  # paper's conditions (Table II), not for robots.
  unchecked_pairs:
    - links:
        [Platform, Hip_Yaw, Head_Tilt, Upperarm_L, Underarm_L, Hand_Palm_1_L, Hand_Palm_2_L,
         Thumb_L_J0, Thumb_L_J1, Index_L_J0, Index_L_J1, Middle_L_J0, Middle_L_J1, Ring_L_J0,
         Ring_L_J1, Pinky_L_J0, Pinky_L_J1, Hip_Pitch, Hip_Roll, Head_Base, Neck_1_Pitch,
         Neck_2_Roll, Neck_3_Yaw, Shoulder_1_R, Shoulder_2_R, Elbow_R, Wrist_1_R, Wrist_2_R,
         Hand_R_Base, Shoulder_1_L, Shoulder_2_L, Elbow_L, Wrist_1_L, Wrist_2_L, Hand_L_Base]
      with:
        [Platform, Hip_Yaw, Head_Tilt, Upperarm_L, Underarm_L, Hand_Palm_1_L, Hand_Palm_2_L,
         Thumb_L_J0, Thumb_L_J1, Index_L_J0, Index_L_J1, Middle_L_J0, Middle_L_J1, Ring_L_J0,
         Ring_L_J1, Pinky_L_J0, Pinky_L_J1, Hip_Pitch, Hip_Roll, Head_Base, Neck_1_Pitch,
         Neck_2_Roll, Neck_3_Yaw, Shoulder_1_R, Shoulder_2_R, Elbow_R, Wrist_1_R, Wrist_2_R,
         Hand_R_Base, Shoulder_1_L, Shoulder_2_L, Elbow_L, Wrist_1_L, Wrist_2_L, Hand_L_Base]
    - links:
        [Upperarm_R, Underarm_R, Hip_Pitch, Hip_Roll, Head_Base, Neck_1_Pitch, Neck_2_Roll,
         Neck_3_Yaw, Shoulder_1_R, Shoulder_2_R, Elbow_R, Wrist_1_R, Wrist_2_R, Hand_R_Base,
         Shoulder_1_L, Shoulder_2_L, Elbow_L, Wrist_1_L, Wrist_2_L, Hand_L_Base]
      with:
        [Upperarm_R, Underarm_R, Hand_Palm_1_R, Hand_Palm_2_R, Thumb_R_J0, Thumb_R_J1, Index_R_J0,
         Index_R_J1, Middle_R_J0, Middle_R_J1, Ring_R_J0, Ring_R_J1, Pinky_R_J0, Pinky_R_J1,
         Hip_Pitch, Hip_Roll, Head_Base, Neck_1_Pitch, Neck_2_Roll, Neck_3_Yaw, Shoulder_1_R,
         Shoulder_2_R, Elbow_R, Wrist_1_R, Wrist_2_R, Hand_R_Base, Shoulder_1_L, Shoulder_2_L,
         Elbow_L, Wrist_1_L, Wrist_2_L, Hand_L_Base]

environment:
  # x [-0.50, 0.50], y [0.50, 1.10], z [0, 0.85]
  - name: table
    shape: {box: [1, 0.6, 0.85]}
    pose: {xyz: [0, 0.8, 0.425], rpy: [0, 0, 0]}
    friction: 0.5
  # board 0.02 x 0.30 x 0.35 standing on the table at x = 0.22, y [0.55, 0.85]: the right side of the
  # object is blocked (0.055 gap), the hand must come from above or the front
  - name: board
    shape: {box: [0.02, 0.3, 0.35]}
    pose: {xyz: [0.22, 0.7, 1.025], rpy: [0, 0, 0]}
    friction: 0.5

object:
  # spray bottle as reconstructed from a camera: body 0.07 x 0.05 x 0.16 with rounded edges, neck
  # diameter 0.03 and 0.04 high; the planner sees the imperfect mesh (2 mm normal noise, a hole of
  # 8 % of the triangles on the back, +y); the simulator uses the clean solid (the real object).
  # Centre on the table at (0.12, 0.68).
  name: spray_bottle
  mesh: meshes/spray_bottle_imperfect.obj
  sim_mesh: meshes/spray_bottle_clean.obj
  pose: {xyz: [0.12, 0.68, 0.85], rpy: [0, 0, 0]}
  mass: 0.30
  friction: 0.6
  com: [0, 0, 0.0852]               # centroid of the clean solid (the imperfect mesh is open)

task:
  hands: [right]
  groups: {right: torso_right_arm}
  lift_height: 0.10
  support: table

cameras:                          # front: 2.2 m from the target, front-left of the robot, 1.6 m high; side: from the right
  front: {position: [-1.366, 2.166, 1.6], target: [0.12, 0.68, 0.95], up: [0, 0, 1], fov_deg: 45, width: 640, height: 480}
  side: {position: [2.222, 0.68, 1.6], target: [0.12, 0.68, 0.95], up: [0, 0, 1], fov_deg: 45, width: 640, height: 480}
