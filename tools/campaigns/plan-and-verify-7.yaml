# The issue's throughput campaign: 7 scenes x 50 seeds, plan, validate and lift-test each
# (what tools/plan-and-verify does for one scene list), force closure, 10 s budget.
#   tools/campaign run tools/campaigns/plan-and-verify-7.yaml --jobs 2
#   tools/campaign parallel tools/campaigns/plan-and-verify-7.yaml --jobs 2
name: plan-and-verify-7
scenes: [kitchen_drawer_cup, reference_can, compare_free, compare_obstacle, panda_table_mug, sideboard_wok,
         sideboard_bowl_ketchup]
criteria: [force-closure]
seeds: {first: 1, count: 50}
budget: {timeout: 10}
steps: [plan, validate, simulate]
