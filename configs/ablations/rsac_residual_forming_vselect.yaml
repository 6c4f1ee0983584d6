# Issue 40 attempt (0.22.0): rsac_residual_forming's recipe, one change -- which weights it keeps. Each evaluation's
# actor (every 10k env steps, 24 candidates) is kept, and the one that forms Fig. 7's V fastest from 10 perturbed starts
# (select_on: v_shape_starts: every follower's start moved by up to 0.3 m per axis and 15 deg, draws of seeds
# 1000-1009, env seeds the same; never the V that `repro eval v-shape` runs) becomes policy_best.pt. The shipped recipe
# keeps its last weights; its three seeds formed the V in 2.2, 3.1 and 9.4 s, their best-evaluated in 3.2, 2.9, 2.8 s.
algo: rsac
total_steps: 240000
warmup_steps: 2000
buffer_transitions: 200000
batch_size: 128
hidden: 64
lr: 0.0006
gamma: 0.99
tau: 0.05
updates_per_step: 0.02
reward_scale: 1.0
grad_clip: 1.0
eval_every_steps: 10000     # 24 candidates for the selection (20000 in the shipped recipe)
eval_episodes: 5
eval_max_speed: 1.0
torch_threads: 1
seq_len: 32
burn_in: 8
prev_action: false
privileged_critic: true
critic_memory: false
env: configs/env_randomized_forming.yaml
select_on: v_shape_starts
select_episodes: 10
caps_temporal: 1.0
residual:
  base: pid_observer_adaptive
  bound: 1.0             # the whole command range (0.25 in rsac_residual)
  penalty: 1.0
chains:
  depths: [1, 2, 3, 4, 5]
  topology: predecessor
