# rsac_residual_forming as shipped in 0.23.0 (checkpoints/rsac_residual_forming/PROVENANCE.md): 0.22.0's recipe with
# chains.follower_share 0.5. 0.22.0's recipe:
# rsac_residual_forming (issue 40 item 3): issue 26's residual on pid_observer_adaptive (the same actor, 13 inputs, zero
# start, penalty 1.0, CAPS on the total command), trained to *form* the paper's V fast:
# - the start offsets cover Fig. 7's poor initial positions (configs/env_randomized_forming.yaml: 1.2 m per axis and
#   0.7 rad, against 0.5 m and 0.3 rad), so the first seconds of an episode are the V's;
# - collected in chains of 1-5 followers (predecessor topology), so a follower also meets a leader that is itself still
#   forming (R4 behind R2, R5 behind R3);
# - the residual bound 1.0, the whole command range (rsac_residual: 0.25);
# - 0.22.0: every evaluation's actor kept (every 10k env steps, 48 over 480k) and the one that forms the V fastest from
#   10 perturbed starts becomes policy_best.pt, which the registry loads (select_on: v_shape_starts; the starts: every
#   follower moved by up to 0.3 m per axis and 15 deg, draws of seeds 1000-1009, never the V `repro eval v-shape` runs).
#   0.20.0-0.21.0 kept the last weights of 240k env steps: configs/ablations/rsac_residual_forming_final.yaml.
# The same content as configs/ablations/rsac_residual_forming_vselect_480k.yaml, which trained the shipped seeds
# (checkpoints/rsac_residual_forming/PROVENANCE.md). collect_workers 0, as every chain-trained entry. A forming
# specialist: see docs/probes/string_residual_probe.py for its random-motion error.
algo: rsac
total_steps: 480000     # 2 x the shipped recipe's: 48 candidates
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
  follower_share: 0.5   # 0.23.0 attempt: each follower paid half its own reward and half its follower's
