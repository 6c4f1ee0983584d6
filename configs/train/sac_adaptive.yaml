# sac_adaptive: the memory-less control (configs/train/sac.yaml: SAC-MLP, same privileged critic and budget)
# trained across conditions (issue 17): the env is configs/env_randomized.yaml (delay 0-0.5 s, loss 0-0.5,
# noise 0-0.05 m, leader top speed 0.2-1.5 m/s, slot bearing +-90 deg and distance 1-2.5 m, mass and drive
# limit +-30 %, drawn per episode and pair); the privileged critic also reads the episode's condition.
# Two changes from the nominal form, and only these: the randomised env, and CAPS smoothness terms on the actor
# (a training-time loss; the paper's reward is unchanged). Budget: the nominal form's 300k env steps, so the
# adaptive and nominal forms differ in what they saw, not in how long they learned (and 9 runs fit a session).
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
torch_threads: 1         # one gradient thread: trainings here run two at a time
privileged_critic: true  # the critic reads the 9 privileged values and the 6 condition features besides the observation
num_envs: 8              # pairs collected together in one SAPIEN scene
env: configs/env_randomized.yaml
caps_temporal: 1.0       # CAPS temporal weight: mean |a(t+1) - a(t)|_1 of deterministic actions, loss steps
caps_spatial: 0.5        # CAPS spatial weight: mean |a(s) - a(s + N(0, 0.01))|_1 (observation columns only)
caps_sigma: 0.01         # in Eq. (9) units (0.03 m of position at the 1.5 m bound)
