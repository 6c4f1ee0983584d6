# RSAC + previous action (named deviation, registry `rsac_prev_action`): the shipped RSAC form
# (configs/train/rsac.yaml: feed-forward privileged critic, 8 pairs, 0.2 updates per env step,
# 300k env steps) with one change: the actor and the critic also read the previous action.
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
torch_threads: 2         # gradient-step threads (both cores; `repro train --threads 1` when two trainings share them)
seq_len: 32              # loss steps per sampled sequence
burn_in: 16              # R2D2 burn-in, as the default
prev_action: true        # the deviation: the LSTM (and the critic) also read the previous action
privileged_critic: true  # the critic reads the 9 privileged values besides the observation
critic_memory: false     # a 3-layer MLP critic (no LSTM): the privileged state is Markov
num_envs: 8              # pairs collected together in one SAPIEN scene (one batched actor call)
