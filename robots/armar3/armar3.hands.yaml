# ARMAR-III hand description for graspsim (format: robots/README.md).
# Written by us from ../shared/reference/armar3-model-facts.md (section 4: hands, TCP/GCP, preshapes;
# section 6: node sets). Goes with armar3.urdf. SI units: metres, radians.
format: 1

groups:
  # facts section 6: TorsoRightArm / TorsoLeftArm (10 DoF), RightArm / LeftArm (7 DoF).
  torso_right_arm: [Hip_Pitch, Hip_Roll, Hip_Yaw, Shoulder_1_R, Shoulder_2_R, Upperarm_R,
                    Elbow_R, Underarm_R, Wrist_1_R, Wrist_2_R]
  right_arm: [Shoulder_1_R, Shoulder_2_R, Upperarm_R, Elbow_R, Underarm_R, Wrist_1_R, Wrist_2_R]
  torso_left_arm: [Hip_Pitch, Hip_Roll, Hip_Yaw, Shoulder_1_L, Shoulder_2_L, Upperarm_L,
                   Elbow_L, Underarm_L, Wrist_1_L, Wrist_2_L]
  left_arm: [Shoulder_1_L, Shoulder_2_L, Upperarm_L, Elbow_L, Underarm_L, Wrist_1_L, Wrist_2_L]
  # TorsoBothArms (17 DoF): hip, then the left arm, then the right arm (the facts' order).
  torso_both_arms: [Hip_Pitch, Hip_Roll, Hip_Yaw,
                    Shoulder_1_L, Shoulder_2_L, Upperarm_L, Elbow_L, Underarm_L, Wrist_1_L, Wrist_2_L,
                    Shoulder_1_R, Shoulder_2_R, Upperarm_R, Elbow_R, Underarm_R, Wrist_1_R, Wrist_2_R]
  # Both arms without the hip (14 DoF): the facts have no such set (they use LeftArm + RightArm);
  # same order as torso_both_arms.
  both_arms: [Shoulder_1_L, Shoulder_2_L, Upperarm_L, Elbow_L, Underarm_L, Wrist_1_L, Wrist_2_L,
              Shoulder_1_R, Shoulder_2_R, Upperarm_R, Elbow_R, Underarm_R, Wrist_1_R, Wrist_2_R]

frames:
  # facts section 4.3, relative to Hand_x_Base (fingers along +z, thumb at -x).
  # pitch -45 deg = -0.7853981634 (the facts print -0.7854).
  TCP_R:           {parent: Hand_R_Base, xyz: [0, 0, 0.130], rpy: [0, 0, 0]}
  GCP_R:           {parent: Hand_R_Base, xyz: [-0.040, 0.020, 0.090], rpy: [0, -0.7853981634, 0]}
  TCP_R_Precision: {parent: Hand_R_Base, xyz: [-0.084, 0, 0.144], rpy: [0, -0.7853981634, 0]}
  TCP_R_Power:     {parent: Hand_R_Base, xyz: [-0.050, 0.016, 0.115], rpy: [0, -0.7853981634, 0]}
  TCP_L:           {parent: Hand_L_Base, xyz: [0, 0, 0.130], rpy: [0, 0, 0]}
  GCP_L:           {parent: Hand_L_Base, xyz: [-0.040, -0.020, 0.090], rpy: [0, -0.7853981634, 0]}
  TCP_L_Precision: {parent: Hand_L_Base, xyz: [-0.084, 0, 0.144], rpy: [0, -0.7853981634, 0]}
  TCP_L_Power:     {parent: Hand_L_Base, xyz: [-0.050, -0.016, 0.115], rpy: [0, -0.7853981634, 0]}

hands:
  # End effectors "Hand R" / "Hand L" (facts 4.3). Approach = the GCP's +z axis: 45 deg between the
  # finger direction and the palm/thumb side. Static parts: both palms (Hand_Palm_2 is fixed in the
  # URDF). One actor per finger, direction 1 (every finger joint closes toward its upper limit pi);
  # J0 has considerCollisions "Actors" in the facts (collides with the object, obstacles and other
  # fingers, but is not stopped by the palm) -> stop_on_palm: false; J1 "All" -> default true.
  # Preshapes (facts 4.4): the facts also name a TCP per preshape (power -> TCP_x_Power,
  # precision -> TCP_x_Precision); the format has no field for that, the frames exist above.
  right:
    groups: [torso_right_arm, right_arm]
    base_link: Hand_R_Base
    tcp: TCP_R
    gcp: GCP_R
    approach: [0, 0, 1]
    static_links: [Hand_Palm_1_R, Hand_Palm_2_R]
    # Grip (robots/README.md, "Grip"): ~10 N at a fingertip, as real hands of this size press
    # (DLR/HIT hand 10 N; a human finger 0.6-1.0 N m per joint). Torque = force x lever arm:
    # J1 to the fingertip 59 mm (index, middle, thumb distal links) -> 0.6 N m, the hand's default;
    # J0 to the tip of the straight finger 40.2 + 59 = 99 mm -> 1.0 N m, each J0's own value.
    # Both below the URDF's 2 N m.
    grip_effort: 0.6
    fingers:
      - name: thumb
        joints:
          - {joint: Thumb_R_J0, direction: 1, stop_on_palm: false, grip_effort: 1.0}
          - {joint: Thumb_R_J1, direction: 1}
      - name: index
        joints:
          - {joint: Index_R_J0, direction: 1, stop_on_palm: false, grip_effort: 1.0}
          - {joint: Index_R_J1, direction: 1}
      - name: middle
        joints:
          - {joint: Middle_R_J0, direction: 1, stop_on_palm: false, grip_effort: 1.0}
          - {joint: Middle_R_J1, direction: 1}
      - name: ring
        joints:
          - {joint: Ring_R_J0, direction: 1, stop_on_palm: false, grip_effort: 1.0}
          - {joint: Ring_R_J1, direction: 1}
      - name: pinky
        joints:
          - {joint: Pinky_R_J0, direction: 1, stop_on_palm: false, grip_effort: 1.0}
          - {joint: Pinky_R_J1, direction: 1}
    contact_links: [Thumb_R_J0, Thumb_R_J1, Index_R_J0, Index_R_J1, Middle_R_J0, Middle_R_J1,
                    Ring_R_J0, Ring_R_J1, Pinky_R_J0, Pinky_R_J1]
    preshapes:
      power: {Thumb_R_J0: 0, Thumb_R_J1: 0, Index_R_J0: 0, Index_R_J1: 0, Middle_R_J0: 0,
              Middle_R_J1: 0, Ring_R_J0: 0, Ring_R_J1: 0, Pinky_R_J0: 0, Pinky_R_J1: 0}
      precision: {Thumb_R_J0: 0, Thumb_R_J1: 0, Index_R_J0: 0, Index_R_J1: 0, Middle_R_J0: 0,
                  Middle_R_J1: 0, Ring_R_J0: 1, Ring_R_J1: 2, Pinky_R_J0: 1, Pinky_R_J1: 2}
  left:
    groups: [torso_left_arm, left_arm]
    base_link: Hand_L_Base
    tcp: TCP_L
    gcp: GCP_L
    approach: [0, 0, 1]
    static_links: [Hand_Palm_1_L, Hand_Palm_2_L]
    grip_effort: 0.6                # as the right hand
    fingers:
      - name: thumb
        joints:
          - {joint: Thumb_L_J0, direction: 1, stop_on_palm: false, grip_effort: 1.0}
          - {joint: Thumb_L_J1, direction: 1}
      - name: index
        joints:
          - {joint: Index_L_J0, direction: 1, stop_on_palm: false, grip_effort: 1.0}
          - {joint: Index_L_J1, direction: 1}
      - name: middle
        joints:
          - {joint: Middle_L_J0, direction: 1, stop_on_palm: false, grip_effort: 1.0}
          - {joint: Middle_L_J1, direction: 1}
      - name: ring
        joints:
          - {joint: Ring_L_J0, direction: 1, stop_on_palm: false, grip_effort: 1.0}
          - {joint: Ring_L_J1, direction: 1}
      - name: pinky
        joints:
          - {joint: Pinky_L_J0, direction: 1, stop_on_palm: false, grip_effort: 1.0}
          - {joint: Pinky_L_J1, direction: 1}
    contact_links: [Thumb_L_J0, Thumb_L_J1, Index_L_J0, Index_L_J1, Middle_L_J0, Middle_L_J1,
                    Ring_L_J0, Ring_L_J1, Pinky_L_J0, Pinky_L_J1]
    preshapes:
      power: {Thumb_L_J0: 0, Thumb_L_J1: 0, Index_L_J0: 0, Index_L_J1: 0, Middle_L_J0: 0,
              Middle_L_J1: 0, Ring_L_J0: 0, Ring_L_J1: 0, Pinky_L_J0: 0, Pinky_L_J1: 0}
      precision: {Thumb_L_J0: 0, Thumb_L_J1: 0, Index_L_J0: 0, Index_L_J1: 0, Middle_L_J0: 0,
                  Middle_L_J1: 0, Ring_L_J0: 1, Ring_L_J1: 2, Pinky_L_J0: 1, Pinky_L_J1: 2}

# Link pairs never checked for self-collision (parent/child pairs are added automatically).
# Found with an oriented-box overlap check of armar3.urdf's shapes (cylinders as their boxes, and
# an exact cylinder test where stated) at q = 0, at the GraspRrt "init" pose, with the fingers at 0
# and at 1.0 rad, plus sweeps of the shoulder, elbow and wrist joints over their limits.
# Not allowed (a real robot can hit these and must avoid it): a hand or arm with the torso, head
# or platform, a hand with the other arm or hand, the fingers of one hand with each other (the
# thumb's and index/middle's distal links do meet when the empty hand closes past ~0.7 rad),
# the upper arm with the torso, the fingers with the palms.
allowed_collisions:
  # --- listed in the facts (ignored pairs of the original model) ---
  - [Hip_Roll, Platform]          # the three hip joints share one origin inside the platform top;
  - [Hip_Yaw, Hip_Pitch]          # their housings and the torso's base overlap the platform and
  - [Hip_Yaw, Platform]           # each other by construction (40-280 mm over the hip range)
  - [Upperarm_R, Shoulder_1_R]    # coincident shoulder joints: the upper arm top sits in the
  - [Upperarm_L, Shoulder_1_L]    # shoulder housing (~50 mm overlap)
  # --- coincident joints: the Shoulder_2 housing nests in the torso's shoulder mount
  #     (Shoulder_1/Shoulder_2 share their origin at the torso's edge); overlap up to 16 mm over
  #     the Shoulder_2 range, more than the 10 mm shape tolerance could remove. The upper arm
  #     against the torso stays checked.
  - [Shoulder_2_R, Hip_Yaw]
  - [Shoulder_2_L, Hip_Yaw]
  # --- the elbow: upper arm and forearm meet there (Elbow and Underarm origins 7.5 mm apart).
  #     Our cylinders end square at the elbow and overlap once the elbow flexes past ~0.47 rad
  #     (5-6 mm at "init", the scene start; ~32 mm at the elbow's upper limit 0.96); the real
  #     forearm is stopped by the joint limit, not by contact. (Even 10 mm shorter cylinders
  #     would overlap from 0.6 rad.)
  - [Underarm_R, Upperarm_R]
  - [Underarm_L, Upperarm_L]
  # --- the wrist: Wrist_1 and Wrist_2 share one origin inside the forearm's end and the palm is
  #     mounted right on it; at the wrist joints' limits the palm box reaches into the Wrist_1
  #     box (up to 6 mm) and the forearm cylinder (up to 17 mm, exact cylinder test). Not at q = 0
  #     or "init". Wrist_2 has no geometry, so it needs no pair.
  - [Wrist_1_R, Hand_Palm_1_R]
  - [Underarm_R, Hand_Palm_1_R]
  - [Wrist_1_L, Hand_Palm_1_L]
  - [Underarm_L, Hand_Palm_1_L]
  # --- the head: Head_Base, the three neck links and Head_Tilt are fixed at their zero pose, so they
  #     and the torso form one rigid body; their shapes overlap each other and the torso by
  #     construction (Neck_2_Roll 41-57 mm into Head_Base / Hip_Yaw, Neck_1_Pitch 44 mm into Hip_Yaw)
  #     and no relative motion can ever change that. All non-adjacent pairs of that rigid group:
  - [Hip_Yaw, Neck_1_Pitch]
  - [Hip_Yaw, Neck_2_Roll]
  - [Hip_Yaw, Neck_3_Yaw]
  - [Hip_Yaw, Head_Tilt]
  - [Head_Base, Neck_2_Roll]
  - [Head_Base, Neck_3_Yaw]
  - [Head_Base, Head_Tilt]
  - [Neck_1_Pitch, Neck_3_Yaw]
  - [Neck_1_Pitch, Head_Tilt]
  - [Neck_2_Roll, Head_Tilt]
