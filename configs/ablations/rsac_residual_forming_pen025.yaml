# Issue 40 attempt: configs/train/rsac_residual_forming.yaml with the residual's L2 penalty 0.25 (the only change).
# Measured first (seed 0, 2.2 s): R2 and R3 reach their slots in 1.0 s; R4 chases the slot that R2's turn swings,
# commanding 1.3-1.5 m/s of the 2.0 allowed, so the penalty on the residual (and CAPS) may hold it back.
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
eval_every_steps: 20000
eval_episodes: 5
eval_max_speed: 1.0
torch_threads: 1
seq_len: 32
burn_in: 8
prev_action: false
privileged_critic: true
critic_memory: false
env: configs/env_randomized_forming.yaml
caps_temporal: 1.0
residual:
  base: pid_observer_adaptive
  bound: 1.0             # the whole command range (0.25 in rsac_residual)
  penalty: 0.25         # attempt: the residual's L2 weight 1.0 -> 0.25 (the only change)
chains:
  depths: [1, 2, 3, 4, 5]
  topology: predecessor
