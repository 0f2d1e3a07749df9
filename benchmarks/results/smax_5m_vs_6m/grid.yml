algos:
- mappo
envs:
- smax-5m_vs_6m
exclude:
- algo: ppo
  reward: edrd
rewards:
- team
seeds:
- 0
train_args:
- --verbose
- '0'
- --save-freq
- '500000'
- --final-eval-episodes
- '32'
variants:
- args: []
  name: default
