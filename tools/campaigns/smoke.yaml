# A one-minute campaign: two fast scenes, both criteria, two seeds, every step.
#   tools/campaign run tools/campaigns/smoke.yaml && tools/report out/campaign/smoke --out out/report/smoke
name: smoke
scenes: [reference_can, compare_free]
criteria: [force-closure, lift]
seeds: {first: 1, count: 2}
budget: {timeout: 5}
steps: [plan, validate, simulate, render]
