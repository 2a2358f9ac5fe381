# Panda-like arm: hand description for graspsim (format: robots/README.md). Goes with
# panda_like.urdf (tools/generate-panda-like-urdf). SI units: metres, radians.
format: 1

groups:
  arm: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]

frames:
  # In the hand frame: fingers along +z, jaws closing along y. The pads span z 0.058-0.108
  # above the palm; the TCP is at the fingertips, the GCP between the pads 2 cm in from their
  # tips, its z axis (the approach direction) along the fingers.
  TCP: {parent: panda_hand, xyz: [0, 0, 0.108], rpy: [0, 0, 0]}
  GCP: {parent: panda_hand, xyz: [0, 0, 0.088], rpy: [0, 0, 0]}

hands:
  gripper:
    groups: [arm]
    base_link: panda_hand
    tcp: TCP
    gcp: GCP
    approach: [0, 0, 1]
    static_links: [panda_hand]
    # Each finger is one prismatic joint that closes toward 0 (direction -1): the pads move
    # toward each other until they touch the object (or each other, at 0). The pads slide on
    # the palm's face, so the palm does not stop them (stop_on_palm: false).
    fingers:
      - name: left
        joints:
          - {joint: panda_finger_joint_left, direction: -1, stop_on_palm: false}
      - name: right
        joints:
          - {joint: panda_finger_joint_right, direction: -1, stop_on_palm: false}
    contact_links: [panda_finger_left, panda_finger_right]
    # Grip (robots/README.md, "Grip"): 20 N per pad, the default grasp force of frankx (a Franka
    # client library), within the real gripper's 70 N continuous rating (the URDF's effort limit).
    grip_effort: 20
    # Flat pads touch along a line or an area: several contacts per pad (robots/README.md).
    contact_model: patch
    patch_points: 4
    # The pad presses over a disc of this radius (soft-finger contact; robots/README.md, "Grip").
    patch_radius: 0.005
    preshapes:
      open: {panda_finger_joint_left: 0.04, panda_finger_joint_right: 0.04}

# Link pairs never checked for self-collision (parent/child pairs are added automatically):
# links two joints apart whose housings touch at the shared joint axis.
allowed_collisions:
  - [panda_link0, panda_link2]
  - [panda_link1, panda_link3]
  - [panda_link2, panda_link4]
  - [panda_link3, panda_link5]
  - [panda_link4, panda_link6]
  - [panda_link5, panda_link7]
  - [panda_link6, panda_hand]
  - [panda_finger_left, panda_finger_right]
