# Ablation (issue 26, 0.17.0): configs/ablations/rsac_residual_penalty1.yaml (= 0.16.0's rsac_residual) with the
# residual penalty 0.5, between 0.15.0's 0.3 and 0.16.0's 1.0. At 0.3 two of three seeds were a tenth above their base
# with no delay on fresh motions; at 1.0 the 5 cm sensor was 1.06x pid_tuned's there. Seed 0 first, at commit 52b9f48:
# its best-scored actor was 9 % above the base with no delay on the selection motions, and the next best was below it
# everywhere. Hence the second change, select_not_above_base (the same candidates, a different choice: training is
# deterministic, and the selection runs after it).
algo: rsac
total_steps: 240000      # env steps; the registry loads the best-evaluated weights
warmup_steps: 2000       # uniform random residuals before learning starts (the base still steers)
buffer_transitions: 200000
batch_size: 128          # sequences per batch (4x rsac's 32)
hidden: 64
lr: 0.0006             # 2 x rsac's, for 4 x its batch
gamma: 0.99
tau: 0.05                # 10 x rsac's. The critic's targets follow it at rate tau per update, so Q approaches its
                         # fixed point with a time constant of 1 / (tau (1 - gamma)) = 20k updates at 0.005, more
                         # than this budget's 6k: an unconverged, short-horizon critic. Measured: at 0.005 the Q
                         # mean rose linearly, 0.045 per update at reward scale 10 and 0.0045 at 1 (a rate set by tau,
                         # not by the learning rate), and the first attempt's residual degraded after 100k env steps
                         # at the long delays (docs/diagnosis.md). At 0.05 the time constant is 2k updates.
updates_per_step: 0.02   # 2.4k gradient steps in all (rsac: 60k of a quarter the size)
reward_scale: 1.0        # rsac's is 10; the scale does not matter for what limited the first attempts (tau, above)
grad_clip: 1.0
eval_every_steps: 20000
eval_episodes: 5
eval_max_speed: 1.0
torch_threads: 1          # the learner's core; the collection worker has the other
collect_workers: 1       # a second process collects the 8 pairs while this one learns (repro/learn/collector_pool.py)
seq_len: 32
burn_in: 8
prev_action: false       # the previous *total* command is one of the 13 inputs instead
privileged_critic: true
critic_memory: false
num_envs: 8
env: configs/env_randomized.yaml
caps_temporal: 1.0       # CAPS (Mysore et al. 2021) on the total command base + 0.25 a
residual:
  base: pid_observer_adaptive
  bound: 0.25
  penalty: 0.5           # the one change (1.0 shipped, 0.3 in 0.15.0); the squared residual in the actor's loss
select_on: tuning_seeds  # each evaluation's actor kept; after the last, the lowest scored becomes policy_best.pt
select_episodes: 20      # ranked on 20 leader motions (seeds 1000-1019) at `repro eval validate`'s conditions
select_score: ratio_to_base  # geometric mean over the conditions of its error over the base alone's
select_not_above_base: true  # rank only the candidates at or below the base alone at every selection condition
