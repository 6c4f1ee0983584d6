# The 50k, one-pair form of rsac_prev_action (configs/train/rsac_prev_action.yaml before issue #11 moved it to the
# shipped RSAC's budget); the runs in checkpoints/ablations/rsac_prev_action_50k/ and rsac_prev_action_100k were trained with it.
# RSAC variant with the previous action as an extra LSTM input (not the paper: it feeds only the observation).
# Episode replay (paper 3.3) with 16-step burn-in before 32-step loss windows (see README).
algo: rsac
total_steps: 50000       # env steps (our choice; the paper gives no budget)
warmup_steps: 2000       # uniform random actions before learning starts
buffer_transitions: 200000
batch_size: 32           # sequences per batch (32 x 32 loss steps; paper: 64)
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
seq_len: 32              # loss steps per sampled sequence
burn_in: 16              # steps run from the zero state before the loss starts (R2D2); 0 = paper scheme
prev_action: true        # variant: the LSTM also sees the previous action (recurrent-RL practice)
