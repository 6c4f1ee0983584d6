# rsac_residual's own recipe (configs/train/rsac_residual.yaml, the stationary randomisation of
# configs/env_randomized.yaml) retrained on the stage-7 base (issue 39, 0.25.0): the only difference from the 0.24.0
# weights (checkpoints/ablations/rsac_residual_startup/) is the base pinned at training time, stage 7's
# pid_observer_adaptive (the sigma hypothesis chosen on slower evidence, bank.noise_forgetting, and a gain schedule on
# the acted-on delay, bank.delay_gain_scale, chosen by `repro tune observer-adaptive --schedule-only`). Why: with no
# delay the 0.24.0 base acted on its softest gains and the residual rode it above pid_observer (regression/residual-2).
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
  penalty: 1.0           # the squared residual in the actor's loss (0.16.0; 0.3 before, chosen then over none): at 0.3
                         # two of 0.15.0's three seeds were a tenth above their base with no delay on fresh motions;
                         # at 1.0 the chosen weights are below it at every selection condition (docs/diagnosis.md)
select_on: tuning_seeds  # each evaluation's actor kept; the lowest scored on `repro eval validate`'s conditions becomes
select_episodes: 20      # policy_best.pt, ranked on 20 leader motions (seeds 1000-1019; about 45 s per candidate on
                         # 2 cores, after the last): on the 5 tuning seeds alone it chose worse weights (docs/diagnosis.md)
select_score: ratio_to_base  # 0.16.0: the geometric mean over the conditions of its error over the base alone's on the
                         # same motions (the base runs once more), so the no-delay point weighs as much as 0.5 s
