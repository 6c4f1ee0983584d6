# The measured variants of RESULTS.md (repro eval ablations; ./reproduce.sh ablations).
# Each: a controller kind of repro/registry.py, its weights (null: not trained), one line for the
# results table, the env config it was trained on (default configs/env.yaml) and the leader max speed (default 1.0).
variants:
- name: rsac_two_lstm_300k
  controller: rsac_two_lstm
  checkpoint: checkpoints/ablations/rsac_two_lstm_300k/seed0
  what: "fidelity: the paper's two-LSTM RSAC exactly as written, at the shipped budget (8 pairs, 0.2 updates/step, 300k env steps)"
- name: rsac_paper_slices
  controller: rsac
  checkpoint: checkpoints/ablations/rsac_paper_slices/seed0
  what: RSAC, the paper's slice scheme (48-step windows from a zero state, no burn-in)
- name: rsac_critic_prev
  controller: rsac
  checkpoint: checkpoints/ablations/rsac_critic_prev/seed0
  what: RSAC whose critic also reads the previous action (the actor reads the observation only), 50k steps
- name: rsac_critic_prev_100k
  controller: rsac
  checkpoint: checkpoints/ablations/rsac_critic_prev_100k/seed1
  what: as rsac_critic_prev, 100k steps
- name: rsac_prev_action_100k
  controller: rsac_prev_action
  checkpoint: checkpoints/rsac_prev_action_100k/seed1
  what: RSAC + previous action (actor and critic), seed 1 continued from 50k to 100k steps
- name: rsac_prev_action_50k_seed1
  controller: rsac_prev_action
  checkpoint: checkpoints/ablations/rsac_prev_action_50k/seed1
  what: RSAC + previous action, the 50k one-pair form (before issue #11), seed 1
- name: rsac_whole_episodes
  controller: rsac
  checkpoint: checkpoints/ablations/rsac_whole_episodes/seed0
  what: RSAC (paper inputs) trained on whole episodes from step 0, batch 8 episodes
- name: rsac_critic_prev_whole_episodes
  controller: rsac
  checkpoint: checkpoints/ablations/rsac_critic_prev_whole_episodes/seed0
  what: as rsac_whole_episodes, the critic also reads the previous action
- name: rsac_critic_prev_obs10
  controller: rsac
  checkpoint: checkpoints/ablations/rsac_critic_prev_obs10/seed0
  what: as rsac_critic_prev, input gain 10 on the observation
- name: rsac_prev_action_obs10
  controller: rsac_prev_action
  checkpoint: checkpoints/ablations/rsac_prev_action_obs10/seed0
  what: RSAC + previous action, input gain 10 on the observation
- name: sac_obs_scale10
  controller: sac
  checkpoint: checkpoints/ablations/sac_obs_scale10/seed0
  what: SAC-MLP with a fixed input gain of 10 on the Eq. (9) observation
- name: sac_theta30
  controller: sac
  checkpoint: checkpoints/ablations/sac_theta30/seed0
  what: SAC-MLP, heading bound 30° instead of 90°
  env_config: configs/ablations/env_theta30.yaml
- name: sac_obs_scale10_theta30
  controller: sac
  checkpoint: checkpoints/ablations/sac_obs_scale10_theta30/seed0
  what: SAC-MLP, input gain 10 and heading bound 30°
  env_config: configs/ablations/env_theta30.yaml
- name: sac_tight
  controller: sac
  checkpoint: checkpoints/ablations/sac_tight/seed0
  what: SAC-MLP, bounds 0.5 m / 30° and smaller start offsets (its own, easier start offsets)
  env_config: configs/ablations/env_tight.yaml
- name: rsac_static_leader
  controller: rsac
  checkpoint: checkpoints/rsac_two_lstm/seed0
  what: RSAC, two LSTMs (paper form, 50k steps), leader max speed 0.05 m/s
  max_speed: 0.05
- name: rsac_prev_action_static_leader
  controller: rsac_prev_action
  checkpoint: checkpoints/ablations/rsac_prev_action_50k/seed0
  what: RSAC + previous action (50k form), leader max speed 0.05 m/s
  max_speed: 0.05
- name: sac_static_leader
  controller: sac
  checkpoint: checkpoints/ablations/sac_50k/seed0
  what: SAC-MLP (50k form), leader max speed 0.05 m/s
  max_speed: 0.05
- name: pid_static_leader
  controller: pid
  checkpoint: null
  what: PID, paper gains, leader max speed 0.05 m/s
  max_speed: 0.05
- name: pid_tuned_v0.4
  controller: pid_tuned
  checkpoint: null
  what: 'reference: PID re-tuned by hand (kp 2, ki 1), 0.4 m/s'
  max_speed: 0.4
- name: pid_tuned_v0.8
  controller: pid_tuned
  checkpoint: null
  what: 'reference: PID re-tuned by hand (kp 2, ki 1), 0.8 m/s'
  max_speed: 0.8
- name: pid_tuned_v1.0
  controller: pid_tuned
  checkpoint: null
  what: 'reference: PID re-tuned by hand (kp 2, ki 1), 1.0 m/s'
- name: pid_tuned_v1.5
  controller: pid_tuned
  checkpoint: null
  what: 'reference: PID re-tuned by hand (kp 2, ki 1), 1.5 m/s'
  max_speed: 1.5
# the carried-LSTM-state hypothesis: the shipped actors re-run from the zero state over the last 48 steps
# at every step (exactly the windows they were trained on), against the same actors carrying (h, c)
- name: rsac_window48
  controller: rsac
  checkpoint: checkpoints/rsac_two_lstm/seed0
  what: RSAC, two LSTMs (paper form), actor re-run from zero over the last 48 steps at every step (no carried state)
  actor_window: 48
- name: rsac_window48_v0.4
  controller: rsac
  checkpoint: checkpoints/rsac_two_lstm/seed0
  what: as rsac_window48, leader max speed 0.4 m/s
  actor_window: 48
  max_speed: 0.4
- name: rsac_v0.4
  controller: rsac
  checkpoint: checkpoints/rsac_two_lstm/seed0
  what: RSAC, two LSTMs (paper form, carried state), leader max speed 0.4 m/s
  max_speed: 0.4
- name: rsac_prev_action_window48
  controller: rsac_prev_action
  checkpoint: checkpoints/ablations/rsac_prev_action_50k/seed0
  what: RSAC + previous action (50k form), actor re-run from zero over the last 48 steps
  actor_window: 48
# the fast collector (8 pairs in one scene, 0.1 gradient steps per env step), 200k env steps = 20k updates
- name: rsac_fast
  controller: rsac
  checkpoint: checkpoints/ablations/rsac_fast/seed0
  what: RSAC, 8 pairs collected together, 0.1 updates per env step, 200k env steps (20k updates)
- name: rsac_fast_g09
  controller: rsac
  checkpoint: checkpoints/ablations/rsac_fast_g09/seed0
  what: as rsac_fast with gamma 0.9 (the value with which RSAC solves Pendulum-P)
# one-change tests of the shipped default config (50k env steps, one update per step)
- name: rsac_g09
  controller: rsac
  checkpoint: checkpoints/ablations/rsac_g09/seed0
  what: RSAC (paper inputs), the default config with gamma 0.9 instead of 0.99
- name: rsac_ent9
  controller: rsac
  checkpoint: checkpoints/ablations/rsac_ent9/seed0
  what: RSAC (paper inputs), the default config with entropy target -9 instead of -3
# what the critic reads: privileged simulator state in training only (the deployed actor keeps Eq. 9)
- name: rsac_priv_critic
  controller: rsac
  checkpoint: checkpoints/ablations/rsac_priv_critic/seed0
  what: RSAC whose recurrent critic also reads privileged state (true pose error, leader and follower twists), 50k steps
- name: rsac_asym_50k
  controller: rsac
  checkpoint: checkpoints/ablations/rsac_priv_mlp_critic/seed0
  what: RSAC with a feed-forward critic on observation + privileged state, one pair, 1 update per step, 50k steps, seed 0
- name: rsac_asym_50k_seed1
  controller: rsac
  checkpoint: checkpoints/ablations/rsac_priv_mlp_critic/seed1
  what: as rsac_asym_50k, seed 1
- name: rsac_asym_50k_seed2
  controller: rsac
  checkpoint: checkpoints/ablations/rsac_priv_mlp_critic/seed2
  what: as rsac_asym_50k, seed 2
- name: rsac_asym_ent9
  controller: rsac
  checkpoint: checkpoints/ablations/rsac_asym_ent9/seed0
  what: rsac_asym_50k (now `rsac`'s critic) with entropy target -9 instead of -3 (less exploration noise)
- name: rsac_asym_fast
  controller: rsac
  checkpoint: checkpoints/ablations/rsac_asym_fast/seed0
  what: rsac_asym_ent9 with 8 pairs collected together and 0.2 updates per env step (stopped at ~80k env steps; best checkpoint)
- name: rsac_asym_1m
  controller: rsac
  checkpoint: checkpoints/ablations/rsac_asym_1m/seed0
  what: rsac_asym_50k (now `rsac`'s critic) with 8 pairs and 0.2 updates per env step, a 1M-step budget stopped at ~240k (best checkpoint, 220k)
- name: rsac_seed1
  controller: rsac
  checkpoint: checkpoints/rsac/seed1
  what: the shipped RSAC (feed-forward privileged critic, 8 pairs, 0.2 updates per step, 300k env steps), seed 1 (the figures use seed 0)
- name: rsac_seed2
  controller: rsac
  checkpoint: checkpoints/rsac/seed2
  what: as rsac_seed1, seed 2
- name: rsac_prev_action_seed1
  controller: rsac_prev_action
  checkpoint: checkpoints/rsac_prev_action/seed1
  what: the shipped RSAC + previous action (the shipped RSAC's budget and critic), seed 1 (the figures use seed 0)
- name: rsac_prev_action_seed2
  controller: rsac_prev_action
  checkpoint: checkpoints/rsac_prev_action/seed2
  what: as rsac_prev_action_seed1, seed 2
- name: rsac_two_lstm_seed1
  controller: rsac
  checkpoint: checkpoints/rsac_two_lstm/seed1
  what: RSAC, two LSTMs (the paper's form, one pair, 1 update per step, 50k env steps), seed 1
- name: rsac_two_lstm_seed2
  controller: rsac
  checkpoint: checkpoints/rsac_two_lstm/seed2
  what: as rsac_two_lstm_seed1, seed 2
- name: sac_50k
  controller: sac
  checkpoint: checkpoints/ablations/sac_50k/seed0
  what: SAC-MLP, the paper's batch 64, one pair, 1 update per step, 50k env steps (before issue #11)
- name: rsac_prev_action_50k
  controller: rsac_prev_action
  checkpoint: checkpoints/ablations/rsac_prev_action_50k/seed0
  what: RSAC + previous action, the 50k one-pair form with recurrent critic (before issue #11), seed 0
- name: sac_seed1
  controller: sac
  checkpoint: checkpoints/sac/seed1
  what: the shipped SAC-MLP (the shipped RSAC's budget and privileged critic, batch 1,024), seed 1 (the figures use seed 0)
- name: sac_seed2
  controller: sac
  checkpoint: checkpoints/sac/seed2
  what: as sac_seed1, seed 2
- name: rsac_fast_update_seed0
  controller: rsac
  checkpoint: checkpoints/ablations/rsac_fast_update/seed0
  what: "issue 26 item 4: the nominal rsac recipe with the residual's faster update (batch 128, 0.02 updates/step, burn-in 8, lr 6e-4, tau 0.05, a collection worker), 300k env steps, seed 0"
- name: rsac_fast_update_seed1
  controller: rsac
  checkpoint: checkpoints/ablations/rsac_fast_update/seed1
  what: as rsac_fast_update_seed0, seed 1
- name: rsac_fast_update_seed2
  controller: rsac
  checkpoint: checkpoints/ablations/rsac_fast_update/seed2
  what: as rsac_fast_update_seed0, seed 2
