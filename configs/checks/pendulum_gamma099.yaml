# Control run of the learner check: configs/checks/pendulum.yaml with the paper's gamma 0.99 instead of 0.9.
algo: rsac
total_steps: 50000       # pomdp-baselines: 250 episodes x 200 steps
warmup_steps: 1000       # pomdp-baselines: 5 initial rollouts
buffer_transitions: 1000000
batch_size: 32           # sequences per batch
hidden: 64               # encoder, LSTM and head width
lr: 0.0003
gamma: 0.99              # control: the paper's value; the ONE change against configs/checks/pendulum.yaml
tau: 0.005
updates_per_step: 1.0
reward_scale: 1.0        # Pendulum's own reward, in [-16.3, 0]
grad_clip: 1.0
torch_threads: 1
seq_len: 32
burn_in: 16
eval_every_steps: 5000
