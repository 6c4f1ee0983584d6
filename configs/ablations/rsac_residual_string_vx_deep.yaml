# Issue 40 attempt: configs/ablations/rsac_residual_string_vx.yaml in chains of 5, 10 and 15 followers (the only change).
# On vx alone (seed 0, column_50, 1 episode): 0.239 m, none lost, last/first 1.31: 0.18 m at depth 1, 0.25 m from depth
# 20 on, where the leaders' motion is not what depths 1-5 showed it in training.
# Measured first (column_50, seeds 0-1 and the string_penalty 2 and 5 runs, each one episode): followers lost at the tail
# as the whole column bends off the hall's diagonal; over 5-20 s every residual follower holds a signed heading bias
# against its leader (+0.43 / -0.71 deg a hop) and a lateral one (rel_y +0.15 / -0.10 m), the base -0.01 deg and 0.03 m.
# In a predecessor column those add up hop by hop. The base's own error there is longitudinal: feedforward 0.8 and
# kp 0.5 leave 0.2 x 0.7 / 0.5 = 0.28 m of lag at 0.7 m/s, which a residual on vx can take out.
# rsac_residual_string (issue 40): configs/train/rsac_residual.yaml's residual (same actor, 13 inputs, bound 0.25,
# zero start, residual penalty, CAPS on the total command) on pid_observer_string, the observer PID damped for long
# columns, instead of the adaptive observer; trained in chains of 1-5 followers under the paper's predecessor topology,
# as rsac_chain was (configs/train/rsac_chain.yaml): five chains (15 streams, 20 robots) in one SAPIEN scene, every
# follower reading Eq. (9) of its own leader only, the leaders ahead driven by the policy being trained.
# Changes from rsac_residual, and why:
# - the base and the collection scene (the point of the entry);
# - collect_workers 0: the chain scene steps in the learner's process (chains are reset whole; the worker pool splits
#   pairs);
# - no selection on tuning motions: they are pairs, and a pair does not show what a column amplifies; the registry loads
#   the last weights, as rsac_chain does (weights: final).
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
