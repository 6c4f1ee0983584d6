# Diagnosis (issue 26, item 2): rsac_prev_action_adaptive with its slot (desired distance and bearing, from the formation file) as an actor input
# (repro/learn/actor_inputs.py); everything else shipped, the same update and 300k budget.
# rsac_prev_action_adaptive: the shipped RSAC + previous action (configs/train/rsac_prev_action.yaml)
# trained across conditions (issue 17): the env is configs/env_randomized.yaml (delay 0-0.5 s, loss 0-0.5,
# noise 0-0.05 m, leader top speed 0.2-1.5 m/s, slot bearing +-90 deg and distance 1-2.5 m, mass and drive
# limit +-30 %, drawn per episode and pair); the privileged critic also reads the episode's condition.
# Two changes from the nominal form, and only these: the randomised env, and CAPS smoothness terms on the actor
# (a training-time loss; the paper's reward is unchanged). Budget: the nominal form's 300k env steps, so the
# adaptive and nominal forms differ in what they saw, not in how long they learned (and 9 runs fit a session).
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
torch_threads: 1         # one gradient thread: trainings here run two at a time
seq_len: 32              # loss steps per sampled sequence
burn_in: 16              # R2D2 burn-in, as the default
prev_action: true        # the deviation: the LSTM (and the critic) also read the previous action
privileged_critic: true  # the critic reads the 9 privileged values and the 6 condition features besides the observation
critic_memory: false     # a 3-layer MLP critic (no LSTM): the privileged state is Markov
num_envs: 8              # pairs collected together in one SAPIEN scene (one batched actor call)
env: configs/env_randomized.yaml
caps_temporal: 1.0       # CAPS temporal weight: mean |a(t+1) - a(t)|_1 of deterministic actions, loss steps
caps_spatial: 0.5        # CAPS spatial weight: mean |a(s) - a(s + N(0, 0.01))|_1 (observation columns only)
caps_sigma: 0.01         # in Eq. (9) units (0.03 m of position at the 1.5 m bound)
actor_inputs: [slot]
