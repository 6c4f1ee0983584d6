# SAC-MLP, the paper's "common network controller" (paper 4.3.1). Same reward, observation,
# action and hyperparameters as RSAC; only the LSTM is missing.
algo: sac
total_steps: 50000       # env steps (our choice; the paper gives no budget)
warmup_steps: 2000       # uniform random actions before learning starts
buffer_transitions: 200000
batch_size: 64           # paper 4.3.1
hidden: 64               # width of the 4 feature layers (paper gives no width)
lr: 0.0003               # paper 4.3.1 (actor, critic, temperature)
gamma: 0.99              # paper 4.3.1
tau: 0.005               # paper 4.3.1
updates_per_step: 1.0    # one gradient step per env step
reward_scale: 10.0       # reward (11) x 10 in the critic target: original SAC tunes this (Haarnoja 2018a); see README
grad_clip: 1.0
eval_every_steps: 5000   # evaluation on 5 fixed seeds at 1.0 m/s, checkpoint, resume point
eval_episodes: 5
eval_max_speed: 1.0
torch_threads: 1
