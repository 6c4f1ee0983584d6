# RSAC (paper inputs) with the fast collector: 8 leader-follower pairs stepping together in one
# SAPIEN scene, 0.1 gradient steps (32 sequences x 32 loss steps each) per env step.
# Same networks, windows, lr, tau, reward scale and gamma as configs/train/rsac.yaml.
algo: rsac
total_steps: 200000
warmup_steps: 2000
buffer_transitions: 400000
batch_size: 32
hidden: 64
lr: 0.0003
gamma: 0.99
tau: 0.005
updates_per_step: 0.1
reward_scale: 10.0
grad_clip: 1.0
eval_every_steps: 10000
eval_episodes: 5
eval_max_speed: 1.0
torch_threads: 1
seq_len: 32
burn_in: 16
prev_action: false
num_envs: 8
