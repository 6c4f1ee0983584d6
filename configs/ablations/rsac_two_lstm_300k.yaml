# Fidelity (issue 17, item 5): the paper's two-LSTM RSAC (configs/train/rsac_two_lstm.yaml, recurrent
# actor and recurrent critic on the Eq. (9) observation only, no privileged input) trained at the
# shipped RSAC's budget: 8 pairs collected in one SAPIEN scene, 0.2 gradient steps per env step,
# 300k env steps (60k updates). Only the budget differs from the paper form; the critic is the paper's.
algo: rsac
total_steps: 300000      # env steps (the shipped rsac's budget)
warmup_steps: 2000       # uniform random actions before learning starts
buffer_transitions: 200000
batch_size: 32           # sequences per batch (32 x 32 loss steps; paper: 64)
hidden: 64               # encoder, LSTM and head width (paper gives none)
lr: 0.0003               # paper 4.3.1 (actor, critic, temperature)
gamma: 0.99              # paper 4.3.1
tau: 0.005               # paper 4.3.1
updates_per_step: 0.2    # 60k gradient steps in all (the shipped rsac's rate)
reward_scale: 10.0       # as every RSAC form here
grad_clip: 1.0
eval_every_steps: 20000  # evaluation on 5 fixed seeds at 1.0 m/s, checkpoint, resume point
eval_episodes: 5
eval_max_speed: 1.0
torch_threads: 1         # one thread: it trains beside other work
seq_len: 32              # loss steps per sampled sequence
burn_in: 16              # R2D2 burn-in, as the default
prev_action: false       # paper feeds only the observation
privileged_critic: false # the paper's critic: observation and action only
critic_memory: true      # the paper's second LSTM
num_envs: 8              # pairs collected together in one SAPIEN scene (one batched actor call)
