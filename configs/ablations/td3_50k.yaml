# TD3 via stable-baselines3 on the same env, reward and budget (Fig. 6 curves)
algo: td3
total_steps: 50000       # env steps, as for SAC-MLP and RSAC
warmup_steps: 2000       # learning_starts
buffer_transitions: 200000
batch_size: 64           # paper 4.3.1
hidden: 64               # 3 hidden layers of this width for actor and critic
lr: 0.0003               # paper 4.3.1
gamma: 0.99              # paper 4.3.1
tau: 0.005               # paper 4.3.1
updates_per_step: 1.0
reward_scale: 10.0       # as for SAC-MLP and RSAC (logged returns are unscaled)
eval_every_steps: 5000
eval_episodes: 5
eval_max_speed: 1.0
torch_threads: 1
