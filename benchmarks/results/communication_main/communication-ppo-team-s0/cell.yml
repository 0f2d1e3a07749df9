algo: ppo
attempts: 2
env: communication
error: train of communication-ppo-team-s0 stopped on a signal (exit 143) after saving
  a snapshot
executor: local
final_mean_team_return: -8.935545247481487
n_demos: null
reward: team
run_folder: /work/bench/communication_main/communication-ppo-team-s0/ppo/communication_2
seed: 0
status: done
updated: '2026-12-17T11:56:47Z'
variant: default
variant_args: []
wall_time_s: 1813.8
