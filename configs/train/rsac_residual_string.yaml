# rsac_residual_string (issue 40): issue 26's residual (configs/train/rsac_residual.yaml: the same actor, 13 inputs, bound
# 0.25, zero start, residual penalty 1.0, CAPS on the total command) on pid_observer_string, the observer PID damped for
# long columns, trained in chains under the paper's predecessor topology: every follower reads Eq. (9) of its own leader
# only, the leaders ahead driven by the policy being trained. Two changes from the first recipe (its seeds are
# checkpoints/ablations/rsac_residual_string_all_axes/), each from a measurement (docs/diagnosis.md):
# - the residual acts on vx alone (residual.axes): on all three channels every follower kept a small signed heading and
#   lateral bias against its leader, which adds up along a predecessor column (it lost 7-28 of 49 followers);
# - chains of 5, 10 and 15 followers (30 streams, 33 robots in one scene) instead of 1-5.
# Chosen over the vx residual with string_penalty 2 on the tuning column only (column_20, tuning seeds 1000-1001, the
# score of `repro tune string`, median over 3 weight seeds: 0.207 against 0.213; docs/probes/string_residual_probe.py). The same content as
# configs/ablations/rsac_residual_string_vx_deep.yaml, which trained the shipped seeds.
# collect_workers 0 (the chain scene steps in the learner's process; chains reset whole) and the last weights
# (registry weights: final), as rsac_chain: a pair's tuning motions do not show what a column amplifies.
algo: rsac
total_steps: 240000      # env steps: one follower's transition each
warmup_steps: 2000       # uniform random residuals before learning starts (the base still steers)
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
env: configs/env_randomized.yaml
caps_temporal: 1.0
residual:
  base: pid_observer_string
  bound: 0.25
  penalty: 1.0
  axes: [vx]             # the attempt: the residual on the longitudinal channel only
chains:
  depths: [5, 10, 15]     # the attempt: deeper chains (30 streams, 33 robots) than rsac_chain's 1-5
  topology: predecessor
