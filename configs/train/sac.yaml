# SAC-MLP, the paper's "common network controller" (4 fully connected feature layers), given the same
# care as the shipped RSAC (configs/train/rsac.yaml, issue #11): the same budget (8 pairs, 300k env
# steps, 0.2 gradient steps per env step = 60k updates), the same samples per gradient step (1,024
# transitions = RSAC's 32 sequences x 32 loss steps) and the same feed-forward critic on the
# observation plus privileged simulator state (training only). The only difference from RSAC is the
# actor's memory. The paper's 50k, batch-64 form: configs/ablations/sac_50k.yaml.
algo: sac
total_steps: 300000      # env steps
warmup_steps: 2000       # uniform random actions before learning starts
buffer_transitions: 200000
batch_size: 1024         # transitions per gradient step (paper 4.3.1: 64; here RSAC's 32 x 32)
hidden: 64               # width of the 4 feature layers (paper gives no width)
lr: 0.0003               # paper 4.3.1 (actor, critic, temperature)
gamma: 0.99              # paper 4.3.1
tau: 0.005               # paper 4.3.1
updates_per_step: 0.2    # 60k gradient steps in all, as RSAC
reward_scale: 10.0       # reward (11) x 10 in the critic target: original SAC tunes this (Haarnoja 2018a); see README
grad_clip: 1.0
eval_every_steps: 20000  # evaluation on 5 fixed seeds at 1.0 m/s, checkpoint, resume point
eval_episodes: 5
eval_max_speed: 1.0
torch_threads: 2         # gradient-step threads (`repro train --threads 1` when two trainings share the cores)
privileged_critic: true  # the critic reads the 9 privileged values besides the observation, as RSAC's
num_envs: 8              # pairs collected together in one SAPIEN scene
