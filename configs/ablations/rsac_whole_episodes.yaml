# Ablation: RSAC (the paper's inputs) trained on whole episodes from their first step (pomdp-baselines), not on slices. Measured, not the default.
# The LSTM then trains on the (h, c) it acts with over a 200-step episode, not only on 48 steps from a zero state.
algo: rsac
total_steps: 50000       # env steps (our choice; the paper gives no budget)
warmup_steps: 2000       # uniform random actions before learning starts
buffer_transitions: 200000
hidden: 64               # encoder, LSTM and head width (paper gives none)
lr: 0.0003               # paper 4.3.1 (actor, critic, temperature)
gamma: 0.99              # paper 4.3.1
tau: 0.005               # paper 4.3.1
updates_per_step: 1.0    # one gradient step (32 sequences x 32 loss steps) per env step
reward_scale: 10.0       # reward (11) x 10 in the critic target: original SAC tunes this (Haarnoja 2018a); see README
grad_clip: 1.0
eval_every_steps: 5000   # evaluation on 5 fixed seeds at 1.0 m/s, checkpoint, resume point
eval_episodes: 5
eval_max_speed: 1.0
torch_threads: 1
batch_size: 8            # whole episodes per batch (8 x <= 200 loss steps; ~1.4x the cost of the default batch)
seq_len: 200             # = episode length (20 s at 10 Hz)
burn_in: 0               # the window starts at the true zero state of step 0
whole_episodes: true     # every window starts at the episode's first step
prev_action: false       # paper feeds only the observation
