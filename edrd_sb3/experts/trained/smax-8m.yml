env: smax-8m
algo: mappo
reward: team
seed: 0
command: python -m edrd_sb3.train --algo mappo --env smax-8m --reward team --seed
  0 -f bench/smax_main/smax-8m-mappo-team-s0 --num-threads 1 --verbose 0 --save-freq
  500000 --final-eval-episodes 32
commit: 984da80
n_timesteps: 16000000
wall_time_s: 2958.8
evaluation:
  episodes: 32
  mean_team_return: 1.815625000395812
  ally_units_alive: 2.4375
  battle_won: 0.84375
  enemy_health_left: 0.028125000302679837
  ep_length: 17.46875
  episode_length: 17.46875
  win_rate: 0.84375
shipped: '2026-12-20'
benchmark_command: python -m edrd_sb3.benchmark run benchmarks/grids/smax_main.yml
  -o bench/smax_main --jobs 1 --env smax-8m --algo mappo --reward team --seeds 0
environment: the SMAX venv of docs/smax.md, XLA_FLAGS="--xla_cpu_multi_thread_eigen=false
  intra_op_parallelism_threads=1", beside one other training job
