# As rsac_fast.yaml with gamma 0.9 (the value with which RSAC solves Pendulum-P, results/checks/).
algo: rsac
total_steps: 200000
warmup_steps: 2000
buffer_transitions: 400000
batch_size: 32
hidden: 64
lr: 0.0003
gamma: 0.9                # the one change against rsac_fast.yaml: pomdp-baselines' Pendulum value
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
