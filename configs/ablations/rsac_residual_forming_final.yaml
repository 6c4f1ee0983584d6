# 0.20.0-0.21.0's rsac_residual_forming recipe (its last weights; checkpoints/ablations/rsac_residual_forming_final), kept
# as what trained them. Issue 40 item 3: issue 26's residual on pid_observer_adaptive (the same actor, 13 inputs, zero
# start, penalty 1.0, CAPS on the total command), trained to *form* the paper's V fast:
# - the start offsets cover Fig. 7's poor initial positions (configs/env_randomized_forming.yaml: 1.2 m per axis and
#   0.7 rad, against 0.5 m and 0.3 rad), so the first seconds of an episode are the V's;
# - collected in chains of 1-5 followers (predecessor topology), so a follower also meets a leader that is itself still
#   forming (R4 behind R2, R5 behind R3);
# - the residual bound 1.0, the whole command range (rsac_residual: 0.25). Seed 0 formed the V in 2.9 s at 0.25, 2.4 s
#   at 0.75, 2.2 s at 1.0; at 1.0 on 8 s episodes, or with 480k env steps, it no longer held the V (docs/diagnosis.md).
# The same content as configs/ablations/rsac_residual_forming_bound1.yaml, which trained seed 0. collect_workers 0 and the
# last weights (weights: final), as every chain-trained entry. A forming specialist: at the paper's random-motion point
# (1.0 m/s) seed 0 is at 0.078 m against its base's 0.050 m (docs/probes/string_residual_probe.py).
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
  penalty: 1.0
chains:
  depths: [1, 2, 3, 4, 5]
  topology: predecessor
