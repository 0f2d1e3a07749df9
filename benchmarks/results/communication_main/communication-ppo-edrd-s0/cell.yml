algo: ppo
attempts: 2
env: communication
error: train of communication-ppo-edrd-s0 stopped on a signal (exit 143) after saving
  a snapshot
executor: local
final_mean_team_return: -8.720754518670095
n_demos: null
reward: edrd
run_folder: /work/bench/communication_main/communication-ppo-edrd-s0/ppo/communication_2
seed: 0
status: done
updated: '2026-12-17T10:35:37Z'
variant: default
variant_args: []
wall_time_s: 1434.5
