# Diagnosis (issue 39, 0.26.0): configs/ablations/rsac_residual_delay0_nopenalty.yaml (no delay in any draw, no
# residual penalty, chosen by the training evaluation) with one change, CAPS' temporal term off: is CAPS' pull toward a
# smoother total command what drifts the unpenalised residual above its base with no delay?
# Diagnosis (issue 39, 0.26.0): the shipped rsac_residual recipe (configs/train/rsac_residual.yaml) trained with no
# delay: env configs/ablations/env_randomized_delay0.yaml, and the weights chosen by the training evaluation (5 episodes
# of that env) instead of the 15-condition selection, which would score conditions this run never trains on. The
# question: can a residual on the shipped base gain over it with no delay at all when that is all it learns? The
# shipped weights are above their base there at every scale of their output (docs/diagnosis.md). Not shipped.
# rsac_residual (issue 26): the recurrent actor as a bounded residual on the adaptive observer-PID
# (repro/learn/residual.py). total = clip(base + 0.25 * actor, -1, 1) in Eq. (10) units: the residual
# reaches at most a quarter of the command range (0.5 m/s, 0.375 rad/s), enough to correct the base's
# lag and overshoot, too little to undo it. The actor's mean layer starts at zero: at step 0 the
# controller is pid_observer_adaptive. It reads Eq. (9), its previous total command, the base's command,
# the base's slot-velocity and delay estimates (13 columns).
# Trained across configs/env_randomized.yaml, privileged feed-forward critic, CAPS' temporal term on the
# *total* command (weight 1.0, the adaptive forms' weight; the spatial term is off: it costs a second actor
# pass per update, a third of the update, and the base already filters the sensor noise). The paper's
# reward is unchanged. The faster update (issue 26 item 4): 4x the batch (128 sequences) at a tenth of the
# updates per env step (0.02), burn-in 8 instead of 16, the learning rate x2 (Adam's square-root rule for
# 4x the batch). Budget: 240k env steps (0.13.0; 120k before): on the base scored by prediction, 240k had the lower
# median over seeds on the held-out tuning seeds (seeds 0 and 1 select the same weights either way; docs/diagnosis.md).
# Since 0.10.0 the base dead-reckons the total command (repro.learn.residual.ResidualComposer.compose).
# Since 0.14.0 the registry's weights are the evaluated actor lowest on held-out tuning motions (select_on, below),
# not the best training evaluation (docs/diagnosis.md). 0.16.0: the residual penalty 1.0, the choice by the ratio to
# the base (configs/ablations/rsac_residual_penalty1.yaml has the same content).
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
env: configs/ablations/env_randomized_delay0.yaml  # change 1: no delay in any draw
caps_temporal: 0.0        # the one change (1.0 in rsac_residual_delay0_nopenalty.yaml)
residual:
  base: pid_observer_adaptive
  bound: 0.25
  penalty: 0.0            # the one change (1.0 in rsac_residual_delay0.yaml)
select_on: training_eval  # change 2: the training evaluation's best (its env has no delay); policy_final.pt kept too
