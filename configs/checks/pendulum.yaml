# Learner check on Pendulum-v1 behind an observation mask (repro check pendulum-p|pendulum-v).
# Same learner code as the formation training; the task-specific values follow pomdp-baselines'
# Pendulum config (Ni et al. 2022): gamma 0.9, batch 32 sequences, 50k env steps.
algo: rsac
total_steps: 50000       # pomdp-baselines: 250 episodes x 200 steps
warmup_steps: 1000       # pomdp-baselines: 5 initial rollouts
buffer_transitions: 1000000
batch_size: 32           # sequences per batch
hidden: 64               # encoder, LSTM and head width
lr: 0.0003
gamma: 0.9               # pomdp-baselines' Pendulum value (short horizon: the swing-up is a few seconds)
tau: 0.005
updates_per_step: 1.0
reward_scale: 1.0        # Pendulum's own reward, in [-16.3, 0]
grad_clip: 1.0
torch_threads: 1
seq_len: 32
burn_in: 16
eval_every_steps: 5000
