# Issue 40, the first recipe of rsac_residual_string (seeds 0-2 trained at 6d39bf3 with this content, then named
# configs/train/rsac_residual_string.yaml): the residual on all three channels. Kept as the ablation it became.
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
chains:
  depths: [1, 2, 3, 4, 5]
  topology: predecessor
