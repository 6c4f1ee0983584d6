# Issue 26 item 4's acceptance run: the nominal rsac recipe (configs/train/rsac.yaml) with the residual's faster
# update (configs/train/rsac_residual.yaml): 4x the batch (128 sequences) at a tenth of the updates per env step
# (0.02), burn-in 8 instead of 16, the learning rate x2, tau 0.05, and the collection in a worker process while the
# main process learns. Everything else is rsac's: the paper's inputs, the nominal env, reward scale 10, 300k env
# steps. The change is accepted for rsac only if 3 seeds hold: median <= 0.10 m, no lost leader at 1.0 m/s.
algo: rsac
total_steps: 300000
warmup_steps: 2000
buffer_transitions: 200000
batch_size: 128
hidden: 64
lr: 0.0006
gamma: 0.99
tau: 0.05
updates_per_step: 0.02
reward_scale: 10.0
grad_clip: 1.0
eval_every_steps: 20000
eval_episodes: 5
eval_max_speed: 1.0
torch_threads: 1
collect_workers: 1
seq_len: 32
burn_in: 8
prev_action: false
privileged_critic: true
critic_memory: false
num_envs: 8
