# Issue 40 attempt (0.22.0): the shipped rsac_residual_forming (configs/ablations/rsac_residual_forming_vselect_480k.yaml:
# the weights chosen on 10 perturbed V starts, 480k env steps) with one change: 960k env steps (96 candidates). Run as
# the shipped runs resumed from their 480k-step state (`repro train --resume --steps 960000`; a resumed run equals one
# that was not), with their chosen 480k-step weights kept among the candidates.
algo: rsac
total_steps: 960000     # 4 x 0.21.0's recipe's: 96 candidates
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
