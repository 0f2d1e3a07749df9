# Issue 14: with park_on_goal an agent that reaches its goal cell stays there (the MAPF reading of "the round ends
# when the agents reach the target position", docs/formation.md). On EDRD (demos640_park in formation_uncertain_d.yml)
# it removed the failing seeds' habit of stepping off the map next to the goal (17 % -> 31 % held-out, 3 seeds).
# This grid asks whether it helps the team reward too, and plain EDRD (Table 1's 64 demonstration steps), so that
# the park reading is only made the default if it does not favour one method.
#   python -m edrd_sb3.benchmark run benchmarks/grids/formation_park.yml -o bench/formation_park --jobs 2
#   python -m edrd_sb3.benchmark report bench/formation_park benchmarks/results/formation_team --curve-metric success
envs: [formation-32-0.15]
algos: [rmappo]
rewards: [team, edrd]
seeds: [0, 1, 2]
train_args: [--verbose, "0", --save-freq, "500000", --env-kwargs, "park_on_goal:True"]
variants:
  - name: team_park
    rewards: [team]
  - name: edrd_park
    rewards: [edrd]
