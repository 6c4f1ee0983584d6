# rsac_chain_lp: configs/train/rsac_prev_action_adaptive.yaml (the learned controller that held the 10-robot column)
# trained in chains instead of pairs (issue 18), under the leader_predecessor topology: every follower also hears the root's broadcast pose and twist (9 input columns).
# One change from that recipe, and only this: the collection scene. Five chains of 1-5 followers (15
# streams, 20 robots) step in one SAPIEN scene; a follower's leader is the follower ahead, driven by the
# policy being trained, so the policy meets moving, imperfect leaders. Same randomised env, same CAPS
# terms, same 300k env-step budget (an env step is one follower's transition). Evaluated (and its best
# checkpoint chosen) on one pair at 1.0 m/s, as every run is; judged on the columns (repro eval formation).
algo: rsac
total_steps: 300000      # env steps
warmup_steps: 2000       # uniform random actions before learning starts
buffer_transitions: 200000
batch_size: 32           # sequences per batch (32 x 32 loss steps; paper: 64)
hidden: 64               # encoder, LSTM and head width (paper gives none)
lr: 0.0003               # paper 4.3.1 (actor, critic, temperature)
gamma: 0.99              # paper 4.3.1
tau: 0.005               # paper 4.3.1
updates_per_step: 0.2    # 60k gradient steps in all
reward_scale: 10.0       # reward (11) x 10 in the critic target: original SAC tunes this (Haarnoja 2018a); see README
grad_clip: 1.0
eval_every_steps: 20000  # evaluation on 5 fixed seeds at 1.0 m/s, checkpoint, resume point
eval_episodes: 5
eval_max_speed: 1.0
torch_threads: 1         # one gradient thread: trainings here run two at a time
seq_len: 32              # loss steps per sampled sequence
burn_in: 16              # R2D2 burn-in, as the default
prev_action: true        # the deviation: the LSTM (and the critic) also read the previous action
privileged_critic: true  # the critic reads the 9 privileged values and the 6 condition features besides the observation
critic_memory: false     # a 3-layer MLP critic (no LSTM): the privileged state is Markov
env: configs/env_randomized.yaml
caps_temporal: 1.0       # CAPS temporal weight: mean |a(t+1) - a(t)|_1 of deterministic actions, loss steps
caps_spatial: 0.5        # CAPS spatial weight: mean |a(s) - a(s + N(0, 0.01))|_1 (observation columns only)
caps_sigma: 0.01         # in Eq. (9) units (0.03 m of position at the 1.5 m bound)
chains:
  depths: [1, 2, 3, 4, 5]
  topology: leader_predecessor
