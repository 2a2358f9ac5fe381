# Does the paper's grasp quality predict holding? Every scene with every criterion (force
# closure, the paper's rho >= 0.08, the lift criterion), each plan validated and lift-tested;
# tools/report then plots the held rate against epsilon and against the lift margin of the
# planned contacts (the replay computes it for every criterion) and tabulates precision.
#   tools/campaign run tools/campaigns/criteria-study.yaml --jobs 2
#   tools/report out/campaign/criteria-study --out out/report/criteria-study
# 50 seeds: 7 x 3 x 50 = 1,050 jobs, some hours on 2 cores; --seeds on the command line is not a
# thing, so edit `count` for a shorter study.
name: criteria-study
scenes: [kitchen_drawer_cup, reference_can, compare_free, panda_table_mug, sideboard_wok, sideboard_bowl_ketchup, bike]
criteria:
  - force-closure
  - {name: rho-0.08, criterion: force-closure, min-quality: 0.08}
  - lift
seeds: {first: 1, count: 50}
budget: {timeout: 10}
steps: [plan, validate, simulate]
