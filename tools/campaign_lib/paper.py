"""The paper's figures (Vahrenkamp et al., "Simultaneous Grasp and Motion Planning"; the text is
in the project's shared seed folder), for the report to set beside ours. Means over 50 runs on a
2.7 GHz dual-core CPU."""

# Table I, "Performance evaluation": planning time (s) total / RRT / approach / score, number of
# approach trajectories, number of grasp scores. Each row with how a campaign job matches it:
# scene, planner family, criterion, min quality, and whether --single-hand-force-closure is given.
TABLE1 = [
    {"row": "Measuring Cup (force closure)", "scene": "kitchen_drawer_cup", "criterion": "force-closure", "min_quality": 0.0,
     "single_hand_fc": False, "figures": (7.2, 2.5, 2.9, 1.8, 147.7, 86.6)},
    {"row": "Measuring Cup (ϱ_min = 0.08)", "scene": "kitchen_drawer_cup", "criterion": "force-closure", "min_quality": 0.08,
     "single_hand_fc": False, "figures": (13.3, 4.6, 5.4, 3.3, 281.3, 165.0)},
    {"row": "Wok (bimanual force closure)", "scene": "sideboard_wok", "criterion": "force-closure", "min_quality": 0.0,
     "single_hand_fc": False, "figures": (0.6, 0.2, 0.2, 0.2, 20.0, 10.2)},
    {"row": "Wok (single arm force closure)", "scene": "sideboard_wok", "criterion": "force-closure", "min_quality": 0.0,
     "single_hand_fc": True, "figures": (7.6, 2.2, 2.5, 2.8, 332.6, 142.7)},
    {"row": "Bowl (bimanual force closure)", "scene": "sideboard_bowl_ketchup", "criterion": "force-closure", "min_quality": 0.0,
     "single_hand_fc": False, "figures": (0.6, 0.2, 0.2, 0.2, 18.7, 9.9)},
    {"row": "Bike (bimanual force closure)", "scene": "bike", "criterion": "force-closure", "min_quality": 0.0,
     "single_hand_fc": False, "figures": (4.0, 1.4, 0.8, 1.7, 195.2, 81.0)},
]

# Table II, "Comparison of the different approaches": total, grasp planning, IK solving, motion
# planning (ms; None: the paper's "-"). Scenes: compare_free (no obstacle, 50 grasps) and
# compare_obstacle (with obstacle, 200 grasps), and their *_paper_sets variants.
TABLE2 = {
    "compare_free": ("No obstacle, 50 grasps", {"rrt": (2834, 2727, 32, 75), "ik-rrt": (2907, 2727, None, 180),
                                                "grasp-rrt": (339, None, None, 339)}),
    "compare_obstacle": ("With obstacle, 200 grasps", {"rrt": (10222, 9601, 193, 428), "ik-rrt": (10200, 9601, None, 599),
                                                       "grasp-rrt": (4181, None, None, 4181)}),
}
TABLE2["compare_free_paper_sets"] = TABLE2["compare_free"]
TABLE2["compare_obstacle_paper_sets"] = TABLE2["compare_obstacle"]

# Fig. 12: "the first force closure grasp was found after 70 ms respectively 530 ms" (left and
# right hand, cereal box, anytime search over 10 s); the curves themselves are not given as numbers.
FIG12_FIRST_GRASP_S = (0.07, 0.53)
