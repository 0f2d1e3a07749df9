env: smax-2s3z
algo: mappo
reward: team
seed: 0
command: python -m edrd_sb3.train --algo mappo --env smax-2s3z --reward team --seed
  0 -f bench/smax_main/smax-2s3z-mappo-team-s0 --num-threads 1 --verbose 0 --save-freq
  500000 --final-eval-episodes 32
commit: 984da80
n_timesteps: 10000000
wall_time_s: 2105.8
evaluation:
  episodes: 32
  mean_team_return: 2.0000000377076503
  ally_units_alive: 4.1875
  battle_won: 1.0
  enemy_health_left: 0.0
  ep_length: 49.96875
  episode_length: 49.96875
  win_rate: 1.0
shipped: '2026-12-20'
benchmark_command: python -m edrd_sb3.benchmark run benchmarks/grids/smax_main.yml
  -o bench/smax_main --jobs 1 --env smax-2s3z --algo mappo --reward team --seeds 0
environment: the SMAX venv of docs/smax.md, XLA_FLAGS="--xla_cpu_multi_thread_eigen=false
  intra_op_parallelism_threads=1", beside one other training job
