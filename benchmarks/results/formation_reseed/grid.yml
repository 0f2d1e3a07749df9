algos:
- recurrent_ppo
- rmappo
envs:
- formation-64-0.15
- formation-64-0.05
- formation-128-0.15
exclude:
- algo: recurrent_ppo
  reward: edrd
reference:
  source: paper Table 3
  values:
    formation-128-0.05:
      EDRD:
        formation_loss: 0.63
        makespan: 255.4
        mean_step_reward: 12.85
        success: 1.0
      IPPO:
        formation_loss: 0.66
        makespan: 258.4
        mean_step_reward: 12.44
        success: 1.0
      MAPPO:
        formation_loss: 0.752
        makespan: 256.8
        mean_step_reward: 12.26
        success: 1.0
    formation-128-0.15:
      EDRD:
        formation_loss: 0.92
        makespan: 256.4
        mean_step_reward: 10.95
        success: 1.0
      IPPO:
        formation_loss: 2.83
        makespan: 309.4
        mean_step_reward: 1.35
        success: 0.6
      MAPPO:
        formation_loss: 1.498
        makespan: 283.2
        mean_step_reward: 5.88
        success: 0.8
    formation-32-0.05:
      EDRD:
        formation_loss: 0.11
        makespan: 58
        mean_step_reward: 16.279
        success: 1.0
      IPPO:
        formation_loss: 0.194
        makespan: 60.4
        mean_step_reward: 14.724
        success: 1.0
      MAPPO:
        formation_loss: 0.08
        makespan: 58
        mean_step_reward: 16.046
        success: 1.0
    formation-32-0.15:
      EDRD:
        formation_loss: 1.0
        makespan: 62
        mean_step_reward: 10.73
        success: 1.0
      IPPO:
        formation_loss: 1.68
        makespan: 66.8
        mean_step_reward: -2.66
        success: 0.8
      MAPPO:
        formation_loss: 3.11
        makespan: 62.9
        mean_step_reward: 7.7
        success: 0.9
    formation-64-0.05:
      EDRD:
        formation_loss: 0.59
        makespan: 126
        mean_step_reward: 13.06
        success: 1.0
      IPPO:
        formation_loss: 0.692
        makespan: 129.2
        mean_step_reward: 12.03
        success: 1.0
      MAPPO:
        formation_loss: 0.326
        makespan: 128
        mean_step_reward: -5.89
        success: 1.0
    formation-64-0.15:
      EDRD:
        formation_loss: 1.574
        makespan: 129.2
        mean_step_reward: 9.39
        success: 1.0
      IPPO:
        formation_loss: 1.49
        makespan: 139.2
        mean_step_reward: 5.91
        success: 0.8
      MAPPO:
        formation_loss: 1.17
        makespan: 128
        mean_step_reward: 10.75
        success: 1.0
rewards:
- team
- edrd
- uniform
seeds:
- 0
- 1
- 2
train_args:
- --verbose
- '0'
- --save-freq
- '500000'
variants:
- args: []
  name: default
