# TD3 (stable-baselines3), a Fig. 6 baseline, given the same budget as the shipped RSAC
# (configs/train/rsac.yaml, issue #11): 300k env steps, one gradient step every 5 env steps
# (60k updates), 1,024 transitions per gradient step (RSAC's 32 sequences x 32 loss steps).
# SB3 collects from one pair and has no privileged critic. The 50k, batch-64 form:
# configs/ablations/td3_50k.yaml.
algo: td3
total_steps: 300000      # env steps, as RSAC and SAC-MLP
warmup_steps: 2000       # learning_starts
buffer_transitions: 200000
batch_size: 1024         # transitions per gradient step (paper 4.3.1: 64; here RSAC's 32 x 32)
hidden: 64               # 3 hidden layers of this width for actor and critic
lr: 0.0003               # paper 4.3.1
gamma: 0.99              # paper 4.3.1
tau: 0.005               # paper 4.3.1
updates_per_step: 0.2    # train_freq 5, gradient_steps 1
reward_scale: 10.0       # as for SAC-MLP and RSAC (logged returns are unscaled)
eval_every_steps: 20000
eval_episodes: 5
eval_max_speed: 1.0
torch_threads: 1
