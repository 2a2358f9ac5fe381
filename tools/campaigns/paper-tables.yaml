# The paper's Table I and Table II rows and Fig. 12 (anytime search), 50 seeds each, for
# tools/report's side-by-side tables and plots.
# Long: a few hours on two cores (the baselines plan 50 or 200 grasps per query, as the paper;
# Grasp-RRT runs with both approach rules, the default learned one and the authors').
#   tools/campaign run tools/campaigns/paper-tables.yaml && tools/report out/campaign/paper-tables --out out/report/paper
name: paper-tables
scenes: [kitchen_drawer_cup, sideboard_wok, sideboard_bowl_ketchup, bike, compare_free, compare_obstacle, quality_over_time]
planners:
  - {planner: grasp-rrt,                            # the bimanual one on the two-hand scenes
     scenes: [kitchen_drawer_cup, sideboard_wok, sideboard_bowl_ketchup, bike, compare_free, compare_obstacle]}
  - {name: anytime-10s, planner: grasp-rrt, options: {anytime: 10}, scenes: [quality_over_time]}   # Fig. 12
  - {name: bimanual-single-fc, planner: bimanual, options: {single-hand-force-closure: true}, scenes: [sideboard_wok]}
  # The authors' grasp attempts (--approach paper): their rule beside our default, the learned one.
  - {name: grasp-rrt-paper-rule, planner: grasp-rrt, options: {approach: paper},
     scenes: [kitchen_drawer_cup, sideboard_wok, sideboard_bowl_ketchup, bike, compare_free, compare_obstacle]}
  - {name: bimanual-single-fc-paper-rule, planner: bimanual, options: {single-hand-force-closure: true, approach: paper},
     scenes: [sideboard_wok]}
  - {name: rrt-50, planner: rrt, options: {grasp-count: 50}, scenes: [compare_free]}
  - {name: ik-rrt-50, planner: ik-rrt, options: {grasp-count: 50}, scenes: [compare_free]}
  - {name: rrt-200, planner: rrt, options: {grasp-count: 200}, scenes: [compare_obstacle]}
  - {name: ik-rrt-200, planner: ik-rrt, options: {grasp-count: 200}, scenes: [compare_obstacle]}
criteria:
  - force-closure
  - {name: rho-0.08, criterion: force-closure, min-quality: 0.08, scenes: [kitchen_drawer_cup]}
seeds: {first: 1, count: 50}
budget: {timeout: 30}
steps: [plan, validate, simulate, render]
