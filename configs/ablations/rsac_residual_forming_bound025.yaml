# Issue 40, the first recipe of rsac_residual_forming (bound 0.25; seed 0 trained at 9bb9e93 with this content as
# configs/train/rsac_residual_forming.yaml). Kept as an ablation.
# rsac_residual_forming (issue 40 item 3): configs/train/rsac_residual.yaml's residual on pid_observer_adaptive (same
# actor, 13 inputs, bound 0.25, zero start, penalty 1.0, CAPS on the total command), trained to *form* the paper's V:
# - the start offsets cover Fig. 7's poor initial positions (configs/env_randomized_forming.yaml: 1.2 m per axis and
#   0.7 rad, against 0.5 m and 0.3 rad), so the first seconds of an episode are the V's;
# - collected in chains of 1-5 followers (predecessor topology, as configs/train/rsac_residual_string.yaml), so a
#   follower also meets a leader that is itself still forming (R4 behind R2, R5 behind R3);
# - collect_workers 0 and the last weights (weights: final), as every chain-trained entry: chains reset whole, and a
#   pair's tuning motions do not show how a tree forms.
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
  bound: 0.25
  penalty: 1.0
chains:
  depths: [1, 2, 3, 4, 5]
  topology: predecessor
