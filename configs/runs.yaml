# The run catalogue: one row per run folder under checkpoints/ (weights + policy.json), read by repro/runs.py.
#   id      the folder under checkpoints/ (checkpoints/<id>)
#   role    shipped: a registry entry's weights (repro/registry.py); ablation: a measured variant or a diagnosis run;
#           snapshot: an earlier release's shipped weights, or a run continued from another, kept to compare with
#   config  the training config it was made with (null: the run's policy.json is its only record, its train_config)
#   commit  the git commit it was trained at (policy.json's git_commit; "-dirty": uncommitted changes then)
#   tags    what selects it in the pages (repro.runs.runs(tag=...)); label: its line in the pages, labels: per tag
# Order: the shipped runs in registry order, then each table's runs in the order its table reads.
# `repro runs list [--json]` prints it; tests/test_runs.py fails on a weights folder missing here, or a row without one.
runs:
- id: rsac/seed0
  role: shipped
  config: configs/ablations/rsac_asym_300k.yaml
  commit: 2e157461ede8f322608dc1bcdc8b68c5a4a0f03a
  seed: 0
  tags:
  - rsac
  label: RSAC
- id: rsac/seed1
  role: shipped
  config: configs/ablations/rsac_asym_300k.yaml
  commit: 2e157461ede8f322608dc1bcdc8b68c5a4a0f03a
  seed: 1
  tags:
  - rsac
  - variant
  label: RSAC
- id: rsac/seed2
  role: shipped
  config: configs/ablations/rsac_asym_300k.yaml
  commit: 2e157461ede8f322608dc1bcdc8b68c5a4a0f03a
  seed: 2
  tags:
  - rsac
  - variant
  label: RSAC
- id: rsac_prev_action/seed0
  role: shipped
  config: configs/train/rsac_prev_action.yaml
  commit: d7426dce820a736cf9f134056d0c0085dc853d49
  seed: 0
  tags:
  - rsac_prev_action
  label: RSAC + prev. action
- id: rsac_prev_action/seed1
  role: shipped
  config: configs/train/rsac_prev_action.yaml
  commit: d7426dce820a736cf9f134056d0c0085dc853d49
  seed: 1
  tags:
  - rsac_prev_action
  - variant
  label: RSAC + prev. action
- id: rsac_prev_action/seed2
  role: shipped
  config: configs/train/rsac_prev_action.yaml
  commit: 47fb166731e242ee1fc3998a26b7a1729c5734be
  seed: 2
  tags:
  - rsac_prev_action
  - variant
  label: RSAC + prev. action
- id: rsac_two_lstm/seed0
  role: shipped
  config: configs/train/rsac.yaml
  commit: a381d730b48dfa5be89013416f29592a135be864
  seed: 0
  tags:
  - rsac_two_lstm
  - variant
  label: RSAC, two LSTMs (paper form)
- id: rsac_two_lstm/seed1
  role: shipped
  config: configs/train/rsac.yaml
  commit: c5383addfbe8335335762a0b3f25910f916e3ab9-dirty
  seed: 1
  tags:
  - rsac_two_lstm
  - variant
  label: RSAC, two LSTMs (paper form)
- id: rsac_two_lstm/seed2
  role: shipped
  config: configs/train/rsac.yaml
  commit: a30528f1525b7b80b346af3c53ebf1c9fcd09a90
  seed: 2
  tags:
  - rsac_two_lstm
  - variant
  label: RSAC, two LSTMs (paper form)
- id: sac/seed0
  role: shipped
  config: configs/train/sac.yaml
  commit: 47fb166731e242ee1fc3998a26b7a1729c5734be
  seed: 0
  tags:
  - sac
  label: SAC-MLP
- id: sac/seed1
  role: shipped
  config: configs/train/sac.yaml
  commit: 47fb166731e242ee1fc3998a26b7a1729c5734be
  seed: 1
  tags:
  - sac
  - variant
  label: SAC-MLP
- id: sac/seed2
  role: shipped
  config: configs/train/sac.yaml
  commit: 47fb166731e242ee1fc3998a26b7a1729c5734be
  seed: 2
  tags:
  - sac
  - variant
  label: SAC-MLP
- id: rsac_adaptive/seed0
  role: shipped
  config: configs/train/rsac_adaptive.yaml
  commit: 34ab9ad79561115543b341b3970c641d3955b0d4
  seed: 0
  tags:
  - rsac_adaptive
  label: RSAC adaptive
- id: rsac_adaptive/seed1
  role: shipped
  config: configs/train/rsac_adaptive.yaml
  commit: 34ab9ad79561115543b341b3970c641d3955b0d4
  seed: 1
  tags:
  - rsac_adaptive
  label: RSAC adaptive
- id: rsac_adaptive/seed2
  role: shipped
  config: configs/train/rsac_adaptive.yaml
  commit: 34ab9ad79561115543b341b3970c641d3955b0d4
  seed: 2
  tags:
  - rsac_adaptive
  label: RSAC adaptive
- id: rsac_prev_action_adaptive/seed0
  role: shipped
  config: configs/train/rsac_prev_action_adaptive.yaml
  commit: 34ab9ad79561115543b341b3970c641d3955b0d4
  seed: 0
  tags:
  - rsac_prev_action_adaptive
  label: RSAC + prev. action, adaptive
- id: rsac_prev_action_adaptive/seed1
  role: shipped
  config: configs/train/rsac_prev_action_adaptive.yaml
  commit: 34ab9ad79561115543b341b3970c641d3955b0d4
  seed: 1
  tags:
  - rsac_prev_action_adaptive
  label: RSAC + prev. action, adaptive
- id: rsac_prev_action_adaptive/seed2
  role: shipped
  config: configs/train/rsac_prev_action_adaptive.yaml
  commit: 34ab9ad79561115543b341b3970c641d3955b0d4
  seed: 2
  tags:
  - rsac_prev_action_adaptive
  label: RSAC + prev. action, adaptive
- id: sac_adaptive/seed0
  role: shipped
  config: configs/train/sac_adaptive.yaml
  commit: 34ab9ad79561115543b341b3970c641d3955b0d4
  seed: 0
  tags:
  - sac_adaptive
  label: SAC-MLP adaptive
- id: sac_adaptive/seed1
  role: shipped
  config: configs/train/sac_adaptive.yaml
  commit: 34ab9ad79561115543b341b3970c641d3955b0d4
  seed: 1
  tags:
  - sac_adaptive
  label: SAC-MLP adaptive
- id: sac_adaptive/seed2
  role: shipped
  config: configs/train/sac_adaptive.yaml
  commit: 34ab9ad79561115543b341b3970c641d3955b0d4
  seed: 2
  tags:
  - sac_adaptive
  label: SAC-MLP adaptive
- id: rsac_chain/seed0
  role: shipped
  config: configs/train/rsac_chain.yaml
  commit: cbf9ab5f924bc1b20ca05f06cc3afe74c936d5b0
  seed: 0
  tags:
  - rsac_chain
  label: RSAC chain-trained
- id: rsac_chain/seed1
  role: shipped
  config: configs/train/rsac_chain.yaml
  commit: cbf9ab5f924bc1b20ca05f06cc3afe74c936d5b0
  seed: 1
  tags:
  - rsac_chain
  label: RSAC chain-trained
- id: rsac_chain/seed2
  role: shipped
  config: configs/train/rsac_chain.yaml
  commit: cbf9ab5f924bc1b20ca05f06cc3afe74c936d5b0
  seed: 2
  tags:
  - rsac_chain
  label: RSAC chain-trained
- id: rsac_chain_lp/seed0
  role: shipped
  config: configs/train/rsac_chain_lp.yaml
  commit: cbf9ab5f924bc1b20ca05f06cc3afe74c936d5b0
  seed: 0
  tags:
  - rsac_chain_lp
  label: RSAC chain-trained, leader-predecessor
- id: rsac_chain_lp/seed1
  role: shipped
  config: configs/train/rsac_chain_lp.yaml
  commit: cbf9ab5f924bc1b20ca05f06cc3afe74c936d5b0
  seed: 1
  tags:
  - rsac_chain_lp
  label: RSAC chain-trained, leader-predecessor
- id: rsac_chain_lp/seed2
  role: shipped
  config: configs/train/rsac_chain_lp.yaml
  commit: cbf9ab5f924bc1b20ca05f06cc3afe74c936d5b0
  seed: 2
  tags:
  - rsac_chain_lp
  label: RSAC chain-trained, leader-predecessor
- id: td3/seed0
  role: shipped
  config: configs/train/td3.yaml
  commit: 47fb166731e242ee1fc3998a26b7a1729c5734be
  seed: 0
  tags:
  - td3
  label: TD3
- id: ddpg/seed0
  role: shipped
  config: configs/train/ddpg.yaml
  commit: 47fb166731e242ee1fc3998a26b7a1729c5734be
  seed: 0
  tags:
  - ddpg
  label: DDPG
- id: sb3_sac/seed0
  role: shipped
  config: configs/train/sb3_sac.yaml
  commit: df980f8d1b615d17757e21bc5ab36ee08e76b14a
  seed: 0
  tags:
  - sb3_sac
  label: SB3 SAC
- id: ablations/rsac_residual_tau005_scale10/seed0
  role: ablation
  config: configs/train/rsac_residual.yaml
  commit: 1eb98a30bb60c1114b838a0989617767b0f07c1e
  seed: 0
  tags:
  - residual-attempt
  label: tau 0.005, reward scale 10 (base forgetting 0.98)
- id: ablations/rsac_residual_tau005_scale10/seed1
  role: ablation
  config: configs/train/rsac_residual.yaml
  commit: 1eb98a30bb60c1114b838a0989617767b0f07c1e
  seed: 1
  tags:
  - residual-attempt
  label: tau 0.005, reward scale 10 (base forgetting 0.98)
- id: ablations/rsac_residual_tau005/seed0
  role: ablation
  config: configs/train/rsac_residual.yaml
  commit: ac3be64cf865b8b2444aa07ca793f4629e536970
  seed: 0
  tags:
  - residual-attempt
  label: tau 0.005, reward scale 1
- id: ablations/rsac_residual_tau005/seed1
  role: ablation
  config: configs/train/rsac_residual.yaml
  commit: ac3be64cf865b8b2444aa07ca793f4629e536970
  seed: 1
  tags:
  - residual-attempt
  label: tau 0.005, reward scale 1
- id: ablations/rsac_residual_v090/seed0
  role: ablation
  config: configs/train/rsac_residual.yaml
  commit: 84c0226a36fb5fe08b2853d89100ad4ee1fc7b2a
  seed: 0
  tags:
  - residual-attempt
  label: tau 0.05, reward scale 1; base told its own command (0.9.0)
- id: ablations/rsac_residual_v090/seed1
  role: ablation
  config: configs/train/rsac_residual.yaml
  commit: 84c0226a36fb5fe08b2853d89100ad4ee1fc7b2a
  seed: 1
  tags:
  - residual-attempt
  label: tau 0.05, reward scale 1; base told its own command (0.9.0)
- id: ablations/rsac_residual_v090/seed2
  role: ablation
  config: configs/train/rsac_residual.yaml
  commit: 84c0226a36fb5fe08b2853d89100ad4ee1fc7b2a
  seed: 2
  tags:
  - residual-attempt
  label: tau 0.05, reward scale 1; base told its own command (0.9.0)
- id: ablations/rsac_residual_nopenalty/seed0
  role: ablation
  config: configs/train/rsac_residual.yaml
  commit: 1a86be1bf3c803718c7da7452336dd0bb0fa5096
  seed: 0
  tags:
  - residual-attempt
  label: base told the total command, no residual penalty
- id: ablations/rsac_residual_nopenalty/seed1
  role: ablation
  config: configs/train/rsac_residual.yaml
  commit: 1a86be1bf3c803718c7da7452336dd0bb0fa5096
  seed: 1
  tags:
  - residual-attempt
  label: base told the total command, no residual penalty
- id: ablations/rsac_residual_nopenalty/seed2
  role: ablation
  config: configs/train/rsac_residual.yaml
  commit: 1a86be1bf3c803718c7da7452336dd0bb0fa5096
  seed: 2
  tags:
  - residual-attempt
  label: base told the total command, no residual penalty
- id: ablations/rsac_residual_v0100/seed0
  role: ablation
  config: null
  commit: 1a86be1bf3c803718c7da7452336dd0bb0fa5096
  seed: 0
  tags:
  - residual-attempt
  label: base told the total command, residual penalty 0.3, collected in-process (0.10.0)
- id: ablations/rsac_residual_v0100/seed1
  role: ablation
  config: null
  commit: 1a86be1bf3c803718c7da7452336dd0bb0fa5096
  seed: 1
  tags:
  - residual-attempt
  label: base told the total command, residual penalty 0.3, collected in-process (0.10.0)
- id: ablations/rsac_residual_v0100/seed2
  role: ablation
  config: null
  commit: 1a86be1bf3c803718c7da7452336dd0bb0fa5096
  seed: 2
  tags:
  - residual-attempt
  label: base told the total command, residual penalty 0.3, collected in-process (0.10.0)
- id: ablations/rsac_residual_v0110/seed0
  role: ablation
  config: configs/train/rsac_residual.yaml
  commit: 2818cff9d476be65f7a39d973588c6a0cbcc924e
  seed: 0
  tags:
  - residual-attempt
  label: the same, collected by a worker process while the main one learns (0.11.0-0.12.0)
- id: ablations/rsac_residual_v0110/seed1
  role: ablation
  config: configs/train/rsac_residual.yaml
  commit: 2818cff9d476be65f7a39d973588c6a0cbcc924e
  seed: 1
  tags:
  - residual-attempt
  label: the same, collected by a worker process while the main one learns (0.11.0-0.12.0)
- id: ablations/rsac_residual_v0110/seed2
  role: ablation
  config: configs/train/rsac_residual.yaml
  commit: 2818cff9d476be65f7a39d973588c6a0cbcc924e
  seed: 2
  tags:
  - residual-attempt
  label: the same, collected by a worker process while the main one learns (0.11.0-0.12.0)
- id: ablations/rsac_residual_base035/seed0
  role: ablation
  config: configs/train/rsac_residual.yaml
  commit: 2153af5d45f56f16f66e32f94d4638bd737d3e37
  seed: 0
  tags:
  - residual-attempt
  label: the same on a base retuned with randomised draws, x0.35 (0.12.0, not shipped)
- id: ablations/rsac_residual_base035/seed1
  role: ablation
  config: configs/train/rsac_residual.yaml
  commit: 2153af5d45f56f16f66e32f94d4638bd737d3e37
  seed: 1
  tags:
  - residual-attempt
  label: the same on a base retuned with randomised draws, x0.35 (0.12.0, not shipped)
- id: ablations/rsac_residual_base035/seed2
  role: ablation
  config: configs/train/rsac_residual.yaml
  commit: 2153af5d45f56f16f66e32f94d4638bd737d3e37
  seed: 2
  tags:
  - residual-attempt
  label: the same on a base retuned with randomised draws, x0.35 (0.12.0, not shipped)
- id: ablations/rsac_residual_noise_input/seed0
  role: ablation
  config: configs/ablations/rsac_residual_noise_input.yaml
  commit: 19d28074b9cebaeddba31dfd7a16368b02f1983e
  seed: 0
  tags:
  - residual-attempt
  label: the 0.11.0 recipe reading its base's sigma hypothesis (0.12.0, not shipped)
- id: ablations/rsac_residual_noise_input/seed1
  role: ablation
  config: configs/ablations/rsac_residual_noise_input.yaml
  commit: 19d28074b9cebaeddba31dfd7a16368b02f1983e
  seed: 1
  tags:
  - residual-attempt
  label: the 0.11.0 recipe reading its base's sigma hypothesis (0.12.0, not shipped)
- id: ablations/rsac_residual_noise_input/seed2
  role: ablation
  config: configs/ablations/rsac_residual_noise_input.yaml
  commit: 19d28074b9cebaeddba31dfd7a16368b02f1983e
  seed: 2
  tags:
  - residual-attempt
  label: the 0.11.0 recipe reading its base's sigma hypothesis (0.12.0, not shipped)
- id: ablations/rsac_residual_pred120k/seed0
  role: ablation
  config: configs/train/rsac_residual.yaml
  commit: 45a6234919cf2066f2529ea89fa4346a760e0108
  seed: 0
  tags:
  - residual-attempt
  label: the 0.11.0 recipe on the base scored by prediction (0.13.0 candidate)
- id: ablations/rsac_residual_pred120k/seed1
  role: ablation
  config: configs/train/rsac_residual.yaml
  commit: 45a6234919cf2066f2529ea89fa4346a760e0108
  seed: 1
  tags:
  - residual-attempt
  label: the 0.11.0 recipe on the base scored by prediction (0.13.0 candidate)
- id: ablations/rsac_residual_pred120k/seed2
  role: ablation
  config: configs/train/rsac_residual.yaml
  commit: 45a6234919cf2066f2529ea89fa4346a760e0108
  seed: 2
  tags:
  - residual-attempt
  label: the 0.11.0 recipe on the base scored by prediction (0.13.0 candidate)
- id: ablations/rsac_residual_select20/seed0
  role: snapshot
  config: configs/ablations/rsac_residual_select20.yaml
  commit: b213c4c07d85962e746731227ab5fead9911d03e
  seed: 0
  tags:
  - residual-attempt
  label: 0.14.0's shipped rsac_residual weights
  labels:
    residual-attempt: the same at 240k env steps (0.13.0-0.14.0; since 0.14.0 the weights chosen on the tuning seeds)
- id: ablations/rsac_residual_select20/seed1
  role: snapshot
  config: configs/ablations/rsac_residual_select20.yaml
  commit: b213c4c07d85962e746731227ab5fead9911d03e
  seed: 1
  tags:
  - residual-attempt
  label: 0.14.0's shipped rsac_residual weights
  labels:
    residual-attempt: the same at 240k env steps (0.13.0-0.14.0; since 0.14.0 the weights chosen on the tuning seeds)
- id: ablations/rsac_residual_select20/seed2
  role: snapshot
  config: configs/ablations/rsac_residual_select20.yaml
  commit: b213c4c07d85962e746731227ab5fead9911d03e
  seed: 2
  tags:
  - residual-attempt
  label: 0.14.0's shipped rsac_residual weights
  labels:
    residual-attempt: the same at 240k env steps (0.13.0-0.14.0; since 0.14.0 the weights chosen on the tuning seeds)
- id: ablations/rsac_residual_hold/seed0
  role: snapshot
  config: configs/train/rsac_residual.yaml
  commit: 2f2b6198e276fa2abc23ca22e579090549a89944
  seed: 0
  tags:
  - residual-attempt
  label: 0.15.0's shipped rsac_residual weights
  labels:
    residual-attempt: the same recipe on the base that holds its nominal sigma at an episode start (0.15.0)
- id: ablations/rsac_residual_hold/seed1
  role: snapshot
  config: configs/train/rsac_residual.yaml
  commit: 2f2b6198e276fa2abc23ca22e579090549a89944
  seed: 1
  tags:
  - residual-attempt
  label: 0.15.0's shipped rsac_residual weights
  labels:
    residual-attempt: the same recipe on the base that holds its nominal sigma at an episode start (0.15.0)
- id: ablations/rsac_residual_hold/seed2
  role: snapshot
  config: configs/train/rsac_residual.yaml
  commit: 2f2b6198e276fa2abc23ca22e579090549a89944
  seed: 2
  tags:
  - residual-attempt
  label: 0.15.0's shipped rsac_residual weights
  labels:
    residual-attempt: the same recipe on the base that holds its nominal sigma at an episode start (0.15.0)
- id: ablations/rsac_residual_blend/seed0
  role: ablation
  config: null
  commit: 17ceeb890e937c83ea8eef9fd4c9ba390a3cac84
  seed: 0
  tags:
  - residual-attempt
  label: 0.18.0-0.20.0's shipped rsac_residual weights (on the straight-line base with the blend)
  labels:
    residual-attempt: the same with the residual penalty at 1.0, chosen by its ratio to the base (0.16.0-0.20.0)
- id: ablations/rsac_residual_blend/seed1
  role: ablation
  config: null
  commit: 17ceeb890e937c83ea8eef9fd4c9ba390a3cac84
  seed: 1
  tags:
  - residual-attempt
  label: 0.18.0-0.20.0's shipped rsac_residual weights (on the straight-line base with the blend)
  labels:
    residual-attempt: the same with the residual penalty at 1.0, chosen by its ratio to the base (0.16.0-0.20.0)
- id: ablations/rsac_residual_blend/seed2
  role: ablation
  config: null
  commit: 17ceeb890e937c83ea8eef9fd4c9ba390a3cac84
  seed: 2
  tags:
  - residual-attempt
  label: 0.18.0-0.20.0's shipped rsac_residual weights (on the straight-line base with the blend)
  labels:
    residual-attempt: the same with the residual penalty at 1.0, chosen by its ratio to the base (0.16.0-0.20.0)
- id: ablations/rsac_residual_turn/seed0
  role: ablation
  config: configs/ablations/rsac_residual_turn.yaml
  commit: 834975ab4b91aace5a41f8b56e91e427a70375ca
  seed: 0
  tags:
  - residual-attempt
  label: 0.21.0-0.23.0's shipped rsac_residual weights (on the coordinated-turn base)
  labels:
    residual-attempt: the same recipe retrained on the coordinated-turn base (0.21.0-0.23.0)
- id: ablations/rsac_residual_turn/seed1
  role: ablation
  config: configs/ablations/rsac_residual_turn.yaml
  commit: 834975ab4b91aace5a41f8b56e91e427a70375ca
  seed: 1
  tags:
  - residual-attempt
  label: 0.21.0-0.23.0's shipped rsac_residual weights (on the coordinated-turn base)
  labels:
    residual-attempt: the same recipe retrained on the coordinated-turn base (0.21.0-0.23.0)
- id: ablations/rsac_residual_turn/seed2
  role: ablation
  config: configs/ablations/rsac_residual_turn.yaml
  commit: 834975ab4b91aace5a41f8b56e91e427a70375ca
  seed: 2
  tags:
  - residual-attempt
  label: 0.21.0-0.23.0's shipped rsac_residual weights (on the coordinated-turn base)
  labels:
    residual-attempt: the same recipe retrained on the coordinated-turn base (0.21.0-0.23.0)
- id: ablations/rsac_residual_schedule/seed0
  role: ablation
  config: configs/ablations/rsac_residual_schedule.yaml
  commit: 074def4f8c0aa8ce55e6939c5ddf1a6d64fec2cb
  seed: 0
  tags:
  - residual-attempt
  label: rsac_residual retrained on the stage-7 base (0.25.0, not shipped)
  labels:
    residual-attempt: the same recipe retrained on the stage-7 base (0.25.0, not adopted)
- id: ablations/rsac_residual_schedule/seed1
  role: ablation
  config: configs/ablations/rsac_residual_schedule.yaml
  commit: 074def4f8c0aa8ce55e6939c5ddf1a6d64fec2cb
  seed: 1
  tags:
  - residual-attempt
  label: rsac_residual retrained on the stage-7 base (0.25.0, not shipped)
  labels:
    residual-attempt: the same recipe retrained on the stage-7 base (0.25.0, not adopted)
- id: ablations/rsac_residual_schedule/seed2
  role: ablation
  config: configs/ablations/rsac_residual_schedule.yaml
  commit: 074def4f8c0aa8ce55e6939c5ddf1a6d64fec2cb
  seed: 2
  tags:
  - residual-attempt
  label: rsac_residual retrained on the stage-7 base (0.25.0, not shipped)
  labels:
    residual-attempt: the same recipe retrained on the stage-7 base (0.25.0, not adopted)
- id: ablations/rsac_residual_delay0/seed0
  role: ablation
  config: configs/ablations/rsac_residual_delay0.yaml
  commit: d22df3dbfb9346fbee95a57dd4ef09fef4aa735e
  seed: 0
  tags:
  - residual-delay0
  label: rsac_residual trained with no delay in any draw (0.26.0 diagnosis, not shipped)
- id: ablations/rsac_residual_delay0/seed1
  role: ablation
  config: configs/ablations/rsac_residual_delay0.yaml
  commit: d22df3dbfb9346fbee95a57dd4ef09fef4aa735e
  seed: 1
  tags:
  - residual-delay0
  label: rsac_residual trained with no delay in any draw (0.26.0 diagnosis, not shipped)
- id: ablations/rsac_residual_delay0_nopenalty/seed0
  role: ablation
  config: configs/ablations/rsac_residual_delay0_nopenalty.yaml
  commit: 5b3c0cba494768412df3baf877abfa8996ddf51d
  seed: 0
  tags:
  - residual-delay0
  label: the same with the residual penalty off (0.26.0 diagnosis, not shipped)
- id: ablations/rsac_residual_delay0_nopenalty/seed1
  role: ablation
  config: configs/ablations/rsac_residual_delay0_nopenalty.yaml
  commit: 5b3c0cba494768412df3baf877abfa8996ddf51d
  seed: 1
  tags:
  - residual-delay0
  label: the same with the residual penalty off (0.26.0 diagnosis, not shipped)
- id: ablations/rsac_residual_delay0_nocaps/seed0
  role: ablation
  config: configs/ablations/rsac_residual_delay0_nocaps.yaml
  commit: fa2442d60e1bbd8e4b9b03ad10fbb615e5ef891c
  seed: 0
  tags:
  - residual-delay0
  label: the same without the penalty and without CAPS (0.26.0 diagnosis, not shipped)
- id: ablations/rsac_residual_delay0_nocaps/seed1
  role: ablation
  config: configs/ablations/rsac_residual_delay0_nocaps.yaml
  commit: fa2442d60e1bbd8e4b9b03ad10fbb615e5ef891c
  seed: 1
  tags:
  - residual-delay0
  label: the same without the penalty and without CAPS (0.26.0 diagnosis, not shipped)
- id: rsac_residual/seed0
  role: shipped
  config: configs/ablations/rsac_residual_startup.yaml
  commit: f548c12303ed0269b588baef0d3f84e1299bef3f
  seed: 0
  tags:
  - rsac_residual
  - residual-attempt
  label: RSAC residual on the adaptive observer
  labels:
    residual-attempt: the same recipe retrained on the base with the start-up hold (0.24.0, shipped)
- id: rsac_residual/seed1
  role: shipped
  config: configs/ablations/rsac_residual_startup.yaml
  commit: f548c12303ed0269b588baef0d3f84e1299bef3f
  seed: 1
  tags:
  - rsac_residual
  - residual-attempt
  label: RSAC residual on the adaptive observer
  labels:
    residual-attempt: the same recipe retrained on the base with the start-up hold (0.24.0, shipped)
- id: rsac_residual/seed2
  role: shipped
  config: configs/ablations/rsac_residual_startup.yaml
  commit: f548c12303ed0269b588baef0d3f84e1299bef3f
  seed: 2
  tags:
  - rsac_residual
  - residual-attempt
  label: RSAC residual on the adaptive observer
  labels:
    residual-attempt: the same recipe retrained on the base with the start-up hold (0.24.0, shipped)
- id: ablations/rsac_residual_ratio/seed0
  role: ablation
  config: null
  commit: fbdff858936ca76eca496647b1ed31bb7d93055c
  seed: 0
  tags:
  - residual-ratio
  label: 0.15.0's recipe, chosen by the ratio (the same weights)
- id: ablations/rsac_residual_caps0/seed0
  role: ablation
  config: configs/ablations/rsac_residual_caps0.yaml
  commit: 833fd4ed1eea855cd68d82869f742bec6450c10d
  seed: 0
  tags:
  - residual-ratio
  label: the same without CAPS
- id: ablations/rsac_residual_penalty1/seed0
  role: snapshot
  config: configs/ablations/rsac_residual_penalty1.yaml
  commit: 5098e78b1aebc3b140b8f4a656a8bae5c028b119
  seed: 0
  tags:
  - residual-ratio
  label: 0.16.0's shipped rsac_residual weights (0.18.0 retrained them on the blended base)
  labels:
    residual-ratio: 0.15.0's recipe with the residual penalty at 1.0 (0.16.0)
- id: ablations/rsac_residual_penalty1/seed1
  role: snapshot
  config: configs/ablations/rsac_residual_penalty1.yaml
  commit: 5098e78b1aebc3b140b8f4a656a8bae5c028b119
  seed: 1
  tags:
  - residual-ratio
  label: 0.16.0's shipped rsac_residual weights (0.18.0 retrained them on the blended base)
  labels:
    residual-ratio: 0.15.0's recipe with the residual penalty at 1.0 (0.16.0)
- id: ablations/rsac_residual_penalty1/seed2
  role: snapshot
  config: configs/ablations/rsac_residual_penalty1.yaml
  commit: 5098e78b1aebc3b140b8f4a656a8bae5c028b119
  seed: 2
  tags:
  - residual-ratio
  label: 0.16.0's shipped rsac_residual weights (0.18.0 retrained them on the blended base)
  labels:
    residual-ratio: 0.15.0's recipe with the residual penalty at 1.0 (0.16.0)
- id: ablations/rsac_residual_penalty05/seed0
  role: ablation
  config: configs/ablations/rsac_residual_penalty05.yaml
  commit: 56965b93a858502bb3a1b2c0545ca139318dce90
  seed: 0
  tags:
  - residual-penalty05
  label: penalty 0.5, never above the base (0.17.0)
- id: ablations/rsac_residual_penalty05/seed1
  role: ablation
  config: configs/ablations/rsac_residual_penalty05.yaml
  commit: 56965b93a858502bb3a1b2c0545ca139318dce90
  seed: 1
  tags:
  - residual-penalty05
  label: penalty 0.5, never above the base (0.17.0)
- id: ablations/rsac_residual_penalty05/seed2
  role: ablation
  config: configs/ablations/rsac_residual_penalty05.yaml
  commit: 56965b93a858502bb3a1b2c0545ca139318dce90
  seed: 2
  tags:
  - residual-penalty05
  label: penalty 0.5, never above the base (0.17.0)
- id: ablations/ddpg_50k/seed0
  role: ablation
  config: configs/train/ddpg.yaml
  commit: c247c9029054a81e4035d9f62ed99250fe524041
  seed: 0
  tags: []
  label: ddpg 50k
- id: ablations/rsac_asym_1m/seed0
  role: ablation
  config: configs/ablations/rsac_asym_1m.yaml
  commit: 0b0e1827bf148c2876a09fcfedcd4f75fd1b5691-dirty
  seed: 0
  tags:
  - variant
  label: rsac_asym_50k (now `rsac`'s critic) with 8 pairs and 0.2 updates per env step, a 1M-step budget stopped at ~240k
    (best checkpoint, 220k)
- id: ablations/rsac_asym_ent9/seed0
  role: ablation
  config: configs/ablations/rsac_asym_ent9.yaml
  commit: 3d364d9daf4e5269c328dd654153154e575ab965-dirty
  seed: 0
  tags:
  - variant
  label: rsac_asym_50k (now `rsac`'s critic) with entropy target -9 instead of -3 (less exploration noise)
- id: ablations/rsac_asym_fast/seed0
  role: ablation
  config: configs/ablations/rsac_asym_fast.yaml
  commit: 3d364d9daf4e5269c328dd654153154e575ab965-dirty
  seed: 0
  tags:
  - variant
  label: rsac_asym_ent9 with 8 pairs collected together and 0.2 updates per env step (stopped at ~80k env steps; best checkpoint)
- id: ablations/rsac_critic_prev/seed0
  role: ablation
  config: configs/ablations/rsac_critic_prev.yaml
  commit: 79ffd62d5997db7ba4d92bce58a5182f74d3e803
  seed: 0
  tags:
  - variant
  label: RSAC whose critic also reads the previous action (the actor reads the observation only), 50k steps
- id: ablations/rsac_critic_prev_100k/seed1
  role: ablation
  config: configs/ablations/rsac_critic_prev.yaml
  commit: 79ffd62d5997db7ba4d92bce58a5182f74d3e803
  seed: 1
  tags:
  - variant
  label: as rsac_critic_prev, 100k steps
- id: ablations/rsac_critic_prev_noterm/seed0
  role: ablation
  config: configs/ablations/rsac_critic_prev.yaml
  commit: 79ffd62d5997db7ba4d92bce58a5182f74d3e803
  seed: 0
  tags: []
  label: rsac critic prev noterm
- id: ablations/rsac_critic_prev_obs10/seed0
  role: ablation
  config: configs/ablations/rsac_critic_prev_obs10.yaml
  commit: 83cf0d6ce325b3ec974a0fa4ab00caa5e873d4c3
  seed: 0
  tags:
  - variant
  label: as rsac_critic_prev, input gain 10 on the observation
- id: ablations/rsac_critic_prev_whole_episodes/seed0
  role: ablation
  config: configs/ablations/rsac_critic_prev_whole_episodes.yaml
  commit: f09676d0b733ed2957680a2fa250bd69a4267f8a
  seed: 0
  tags:
  - variant
  label: as rsac_whole_episodes, the critic also reads the previous action
- id: ablations/rsac_ent9/seed0
  role: ablation
  config: configs/ablations/rsac_ent9.yaml
  commit: f4de1850ea7c78ce7ab199081586ed29fb38d208
  seed: 0
  tags:
  - variant
  label: RSAC (paper inputs), the default config with entropy target -9 instead of -3
- id: ablations/rsac_fast/seed0
  role: ablation
  config: configs/ablations/rsac_fast.yaml
  commit: a9245b62830041488d3985f08c9fa787bc33906a-dirty
  seed: 0
  tags:
  - variant
  label: RSAC, 8 pairs collected together, 0.1 updates per env step, 200k env steps (20k updates)
- id: ablations/rsac_fast_g09/seed0
  role: ablation
  config: configs/ablations/rsac_fast_g09.yaml
  commit: a9245b62830041488d3985f08c9fa787bc33906a-dirty
  seed: 0
  tags:
  - variant
  label: as rsac_fast with gamma 0.9 (the value with which RSAC solves Pendulum-P)
- id: ablations/rsac_fast_update/seed0
  role: ablation
  config: configs/ablations/rsac_fast_update.yaml
  commit: 202e728a1293bddc8f433a3ba626b95ab33af72a
  seed: 0
  tags:
  - variant
  label: 'issue 26 item 4: the nominal rsac recipe with the residual''s faster update (batch 128, 0.02 updates/step, burn-in
    8, lr 6e-4, tau 0.05, a collection worker), 300k env steps, seed 0'
- id: ablations/rsac_fast_update/seed1
  role: ablation
  config: configs/ablations/rsac_fast_update.yaml
  commit: 202e728a1293bddc8f433a3ba626b95ab33af72a
  seed: 1
  tags:
  - variant
  label: as rsac_fast_update_seed0, seed 1
- id: ablations/rsac_fast_update/seed2
  role: ablation
  config: configs/ablations/rsac_fast_update.yaml
  commit: 202e728a1293bddc8f433a3ba626b95ab33af72a
  seed: 2
  tags:
  - variant
  label: as rsac_fast_update_seed0, seed 2
- id: ablations/rsac_g09/seed0
  role: ablation
  config: configs/ablations/rsac_g09.yaml
  commit: 6939eb304a46930b2cd403cf4c69555e2a0ab5ec-dirty
  seed: 0
  tags:
  - variant
  label: RSAC (paper inputs), the default config with gamma 0.9 instead of 0.99
- id: ablations/rsac_paper_slices/seed0
  role: ablation
  config: configs/ablations/rsac_paper_slices.yaml
  commit: 153613486545b21cf7db8adbb592debf7fca71e2
  seed: 0
  tags:
  - variant
  label: RSAC, the paper's slice scheme (48-step windows from a zero state, no burn-in)
- id: ablations/rsac_prev_action_50k/seed0
  role: ablation
  config: configs/train/rsac_prev_action.yaml
  commit: 5c273fb252f3d751c7e5dc205a1bd4e66ffcf0d2-dirty
  seed: 0
  tags:
  - variant
  label: RSAC + previous action (50k form), leader max speed 0.05 m/s
- id: ablations/rsac_prev_action_50k/seed1
  role: ablation
  config: configs/train/rsac_prev_action.yaml
  commit: 153613486545b21cf7db8adbb592debf7fca71e2
  seed: 1
  tags:
  - variant
  label: RSAC + previous action, the 50k one-pair form (before issue
- id: ablations/rsac_prev_action_adaptive_1m/seed0
  role: ablation
  config: configs/train/rsac_prev_action_adaptive.yaml
  commit: 125a836646eabb88b919e9240a3e7e94c5e7f81f
  seed: 0
  tags: []
  label: rsac prev action adaptive 1m
- id: ablations/rsac_prev_action_adaptive_600k/seed0
  role: ablation
  config: configs/train/rsac_prev_action_adaptive.yaml
  commit: 125a836646eabb88b919e9240a3e7e94c5e7f81f
  seed: 0
  tags: []
  label: rsac prev action adaptive 600k
- id: ablations/rsac_prev_action_adaptive_600k/seed1
  role: ablation
  config: configs/train/rsac_prev_action_adaptive.yaml
  commit: 125a836646eabb88b919e9240a3e7e94c5e7f81f
  seed: 1
  tags: []
  label: rsac prev action adaptive 600k
- id: ablations/rsac_prev_action_adaptive_600k/seed2
  role: ablation
  config: configs/train/rsac_prev_action_adaptive.yaml
  commit: 125a836646eabb88b919e9240a3e7e94c5e7f81f
  seed: 2
  tags: []
  label: rsac prev action adaptive 600k
- id: ablations/rsac_prev_action_adaptive_caps01/seed0
  role: ablation
  config: configs/ablations/rsac_prev_action_adaptive_caps01.yaml
  commit: 0c7579d63bf20e494cdd996ca6fc6f486408fd16
  seed: 0
  tags: []
  label: rsac prev action adaptive caps01
- id: ablations/rsac_prev_action_adaptive_geometry/seed0
  role: ablation
  config: configs/ablations/rsac_prev_action_adaptive_geometry.yaml
  commit: 4bae8df48c6b51f2e39a4f9eadd3e76ad60be7f5
  seed: 0
  tags: []
  label: rsac prev action adaptive geometry
- id: ablations/rsac_prev_action_adaptive_hidden128/seed0
  role: ablation
  config: configs/ablations/rsac_prev_action_adaptive_hidden128.yaml
  commit: cdf610b6e1ee42a49cb7f0ecd62aba786a4bf36e
  seed: 0
  tags: []
  label: rsac prev action adaptive hidden128
- id: ablations/rsac_prev_action_adaptive_nocaps/seed0
  role: ablation
  config: configs/ablations/rsac_prev_action_adaptive_nocaps.yaml
  commit: a22053ff12f12706decbc716acfe45994d8d9f9c
  seed: 0
  tags: []
  label: rsac prev action adaptive nocaps
- id: ablations/rsac_prev_action_adaptive_nominal_env/seed0
  role: ablation
  config: configs/ablations/rsac_prev_action_adaptive_nominal_env.yaml
  commit: c15efffbe827faec02ad33564d98e00256eea7e1
  seed: 0
  tags: []
  label: rsac prev action adaptive nominal env
- id: ablations/rsac_prev_action_adaptive_noslot/seed0
  role: ablation
  config: configs/ablations/rsac_prev_action_adaptive_noslot.yaml
  commit: c15efffbe827faec02ad33564d98e00256eea7e1
  seed: 0
  tags: []
  label: rsac prev action adaptive noslot
- id: ablations/rsac_prev_action_adaptive_noslot/seed1
  role: ablation
  config: configs/ablations/rsac_prev_action_adaptive_noslot.yaml
  commit: 0c7579d63bf20e494cdd996ca6fc6f486408fd16
  seed: 1
  tags: []
  label: rsac prev action adaptive noslot
- id: ablations/rsac_prev_action_adaptive_noslot_caps01/seed0
  role: ablation
  config: configs/ablations/rsac_prev_action_adaptive_noslot_caps01.yaml
  commit: cdf610b6e1ee42a49cb7f0ecd62aba786a4bf36e
  seed: 0
  tags: []
  label: rsac prev action adaptive noslot caps01
- id: ablations/rsac_prev_action_adaptive_sensing/seed0
  role: ablation
  config: configs/ablations/rsac_prev_action_adaptive_sensing.yaml
  commit: 4bae8df48c6b51f2e39a4f9eadd3e76ad60be7f5
  seed: 0
  tags: []
  label: rsac prev action adaptive sensing
- id: ablations/rsac_prev_action_adaptive_slot/seed0
  role: ablation
  config: configs/ablations/rsac_prev_action_adaptive_slot.yaml
  commit: 4afc6c0a88dc04ca7b69e379d2ab544790e8bad3
  seed: 0
  tags: []
  label: rsac prev action adaptive slot
- id: ablations/rsac_prev_action_adaptive_slot_velocity/seed0
  role: ablation
  config: configs/ablations/rsac_prev_action_adaptive_slot_velocity.yaml
  commit: 4afc6c0a88dc04ca7b69e379d2ab544790e8bad3
  seed: 0
  tags: []
  label: rsac prev action adaptive slot velocity
- id: ablations/rsac_prev_action_obs10/seed0
  role: ablation
  config: configs/ablations/rsac_prev_action_obs10.yaml
  commit: 83cf0d6ce325b3ec974a0fa4ab00caa5e873d4c3
  seed: 0
  tags:
  - variant
  label: RSAC + previous action, input gain 10 on the observation
- id: ablations/rsac_priv_critic/seed0
  role: ablation
  config: configs/ablations/rsac_priv_critic.yaml
  commit: 2cff31549dd233e1dbf31afead2400e715c8e80f-dirty
  seed: 0
  tags:
  - variant
  label: RSAC whose recurrent critic also reads privileged state (true pose error, leader and follower twists), 50k steps
- id: ablations/rsac_priv_mlp_critic/seed0
  role: ablation
  config: configs/ablations/rsac_priv_mlp_critic.yaml
  commit: 2cff31549dd233e1dbf31afead2400e715c8e80f-dirty
  seed: 0
  tags:
  - variant
  label: RSAC with a feed-forward critic on observation + privileged state, one pair, 1 update per step, 50k steps, seed 0
- id: ablations/rsac_priv_mlp_critic/seed1
  role: ablation
  config: configs/ablations/rsac_priv_mlp_critic.yaml
  commit: 272f1ceaeec615b68e3f0ed32d7349a883dfb957-dirty
  seed: 1
  tags:
  - variant
  label: as rsac_asym_50k, seed 1
- id: ablations/rsac_priv_mlp_critic/seed2
  role: ablation
  config: configs/ablations/rsac_priv_mlp_critic.yaml
  commit: 272f1ceaeec615b68e3f0ed32d7349a883dfb957-dirty
  seed: 2
  tags:
  - variant
  label: as rsac_asym_50k, seed 2
- id: ablations/rsac_residual_eval20/seed0
  role: ablation
  config: configs/ablations/rsac_residual_eval20.yaml
  commit: abcb09add1bd877197df17c0e376b86ca11b485e
  seed: 0
  tags: []
  label: rsac residual eval20
- id: ablations/rsac_residual_eval20/seed1
  role: ablation
  config: configs/ablations/rsac_residual_eval20.yaml
  commit: abcb09add1bd877197df17c0e376b86ca11b485e
  seed: 1
  tags: []
  label: rsac residual eval20
- id: ablations/rsac_residual_eval20/seed2
  role: ablation
  config: configs/ablations/rsac_residual_eval20.yaml
  commit: abcb09add1bd877197df17c0e376b86ca11b485e
  seed: 2
  tags: []
  label: rsac residual eval20
- id: ablations/rsac_residual_hold_unreleased/seed0
  role: ablation
  config: configs/train/rsac_residual.yaml
  commit: 3d37d00e1a40634939cf260709d6aa4f422b10f3
  seed: 0
  tags: []
  label: rsac residual hold unreleased
- id: ablations/rsac_residual_hold_unreleased/seed1
  role: ablation
  config: configs/train/rsac_residual.yaml
  commit: 3d37d00e1a40634939cf260709d6aa4f422b10f3
  seed: 1
  tags: []
  label: rsac residual hold unreleased
- id: ablations/rsac_residual_hold_unreleased/seed2
  role: ablation
  config: configs/train/rsac_residual.yaml
  commit: 3d37d00e1a40634939cf260709d6aa4f422b10f3
  seed: 2
  tags: []
  label: rsac residual hold unreleased
- id: ablations/rsac_residual_select5/seed0
  role: ablation
  config: configs/ablations/rsac_residual_select.yaml
  commit: a8fec089ab99fe550d2c86fae6285951e1b94c1a
  seed: 0
  tags: []
  label: rsac residual select5
- id: ablations/rsac_residual_select5/seed1
  role: ablation
  config: configs/ablations/rsac_residual_select.yaml
  commit: a8fec089ab99fe550d2c86fae6285951e1b94c1a
  seed: 1
  tags: []
  label: rsac residual select5
- id: ablations/rsac_residual_select5/seed2
  role: ablation
  config: configs/ablations/rsac_residual_select.yaml
  commit: a8fec089ab99fe550d2c86fae6285951e1b94c1a
  seed: 2
  tags: []
  label: rsac residual select5
- id: ablations/rsac_residual_v0130/seed0
  role: ablation
  config: configs/ablations/rsac_residual_240k.yaml
  commit: a9cbcb0e1f0f94d1e81c60d6383c980b427449c5
  seed: 0
  tags: []
  label: rsac residual v0130
- id: ablations/rsac_residual_v0130/seed1
  role: ablation
  config: configs/ablations/rsac_residual_240k.yaml
  commit: a9cbcb0e1f0f94d1e81c60d6383c980b427449c5
  seed: 1
  tags: []
  label: rsac residual v0130
- id: ablations/rsac_residual_v0130/seed2
  role: ablation
  config: configs/ablations/rsac_residual_240k.yaml
  commit: a9cbcb0e1f0f94d1e81c60d6383c980b427449c5
  seed: 2
  tags: []
  label: rsac residual v0130
- id: ablations/rsac_two_lstm_300k/seed0
  role: ablation
  config: configs/ablations/rsac_two_lstm_300k.yaml
  commit: 81bcd732f01b6ee70110a8519bfc12d2dac95541
  seed: 0
  tags:
  - variant
  label: 'fidelity: the paper''s two-LSTM RSAC exactly as written, at the shipped budget (8 pairs, 0.2 updates/step, 300k
    env steps)'
- id: ablations/rsac_whole_episodes/seed0
  role: ablation
  config: configs/ablations/rsac_whole_episodes.yaml
  commit: f09676d0b733ed2957680a2fa250bd69a4267f8a
  seed: 0
  tags:
  - variant
  label: RSAC (paper inputs) trained on whole episodes from step 0, batch 8 episodes
- id: ablations/sac_50k/seed0
  role: ablation
  config: configs/train/sac.yaml
  commit: a381d730b48dfa5be89013416f29592a135be864
  seed: 0
  tags:
  - variant
  label: SAC-MLP (50k form), leader max speed 0.05 m/s
- id: ablations/sac_50k/seed1
  role: ablation
  config: configs/train/sac.yaml
  commit: 5c273fb252f3d751c7e5dc205a1bd4e66ffcf0d2-dirty
  seed: 1
  tags: []
  label: sac 50k
- id: ablations/sac_50k/seed2
  role: ablation
  config: configs/train/sac.yaml
  commit: a0586795d944f9dd3039669b2dcfdf2d06f3b945
  seed: 2
  tags: []
  label: sac 50k
- id: ablations/sac_obs_scale10/seed0
  role: ablation
  config: null
  commit: 2ce8895790bb226d618c7624bb8112a27870de10-dirty
  seed: 0
  tags:
  - variant
  label: SAC-MLP with a fixed input gain of 10 on the Eq. (9) observation
- id: ablations/sac_obs_scale10_theta30/seed0
  role: ablation
  config: null
  commit: 2ce8895790bb226d618c7624bb8112a27870de10-dirty
  seed: 0
  tags:
  - variant
  label: SAC-MLP, input gain 10 and heading bound 30°
- id: ablations/sac_theta30/seed0
  role: ablation
  config: configs/train/sac.yaml
  commit: 2ce8895790bb226d618c7624bb8112a27870de10-dirty
  seed: 0
  tags:
  - variant
  label: SAC-MLP, heading bound 30° instead of 90°
- id: ablations/sac_tight/seed0
  role: ablation
  config: configs/train/sac.yaml
  commit: c5383addfbe8335335762a0b3f25910f916e3ab9-dirty
  seed: 0
  tags:
  - variant
  label: SAC-MLP, bounds 0.5 m / 30° and smaller start offsets (its own, easier start offsets)
- id: ablations/td3_50k/seed0
  role: ablation
  config: configs/train/td3.yaml
  commit: c247c9029054a81e4035d9f62ed99250fe524041
  seed: 0
  tags: []
  label: td3 50k
- id: rsac_prev_action_100k/seed1
  role: snapshot
  config: configs/train/rsac_prev_action.yaml
  commit: c651da48039cf116fe4779a6f62493d2e81e37ac
  seed: 1
  tags:
  - variant
  label: rsac_prev_action seed 1 continued from 50k to 100k env steps
- id: ladder/a/rsac_two_lstm/seed0
  role: ablation
  config: null
  commit: d1af1723733705f615534d17fb3dbeb3b98c9ded-dirty
  seed: 0
  tags:
  - ladder
  - rung-a
  label: 'difficulty ladder rung a: rsac_two_lstm'
- id: ladder/a/sac/seed0
  role: ablation
  config: null
  commit: f4de1850ea7c78ce7ab199081586ed29fb38d208
  seed: 0
  tags:
  - ladder
  - rung-a
  label: 'difficulty ladder rung a: sac'
- id: ladder/b/rsac_two_lstm/seed0
  role: ablation
  config: null
  commit: f4de1850ea7c78ce7ab199081586ed29fb38d208
  seed: 0
  tags:
  - ladder
  - rung-b
  label: 'difficulty ladder rung b: rsac_two_lstm'
- id: ladder/b/sac/seed0
  role: ablation
  config: null
  commit: bbbe547034a177ee5878ec33afc244a26035c7b4-dirty
  seed: 0
  tags:
  - ladder
  - rung-b
  label: 'difficulty ladder rung b: sac'
- id: ladder/c/rsac_two_lstm/seed0
  role: ablation
  config: null
  commit: d1af1723733705f615534d17fb3dbeb3b98c9ded-dirty
  seed: 0
  tags:
  - ladder
  - rung-c
  label: 'difficulty ladder rung c: rsac_two_lstm'
- id: ladder/c/sac/seed0
  role: ablation
  config: null
  commit: f4de1850ea7c78ce7ab199081586ed29fb38d208
  seed: 0
  tags:
  - ladder
  - rung-c
  label: 'difficulty ladder rung c: sac'
- id: ladder/d/rsac_two_lstm/seed0
  role: ablation
  config: null
  commit: f4de1850ea7c78ce7ab199081586ed29fb38d208
  seed: 0
  tags:
  - ladder
  - rung-d
  label: 'difficulty ladder rung d: rsac_two_lstm'
- id: ladder/d/sac/seed0
  role: ablation
  config: null
  commit: bbbe547034a177ee5878ec33afc244a26035c7b4-dirty
  seed: 0
  tags:
  - ladder
  - rung-d
  label: 'difficulty ladder rung d: sac'
- id: ladder/e/rsac_two_lstm/seed0
  role: ablation
  config: configs/train/rsac.yaml
  commit: a381d730b48dfa5be89013416f29592a135be864
  seed: 0
  tags:
  - ladder
  - rung-e
  label: 'difficulty ladder rung e: rsac_two_lstm'
- id: ladder/e/sac/seed0
  role: ablation
  config: configs/train/sac.yaml
  commit: a381d730b48dfa5be89013416f29592a135be864
  seed: 0
  tags:
  - ladder
  - rung-e
  label: 'difficulty ladder rung e: sac'

- id: ablations/rsac_residual_network/seed0
  role: ablation
  config: configs/ablations/rsac_residual_network.yaml
  commit: 8343e8c15e432fc8fb8a717a7555db033a7ee499
  seed: 0
  tags:
  - residual-network
  label: rsac_residual retrained on per-episode link schedules, on the stage-4 base (issue 39 item 5; 2 of 3 seeds, trained
    in a worktree at /tmp, copied here)
- id: ablations/rsac_residual_network/seed1
  role: ablation
  config: configs/ablations/rsac_residual_network.yaml
  commit: 8343e8c15e432fc8fb8a717a7555db033a7ee499
  seed: 1
  tags:
  - residual-network
  label: rsac_residual retrained on per-episode link schedules, on the stage-4 base (issue 39 item 5; 2 of 3 seeds, trained
    in a worktree at /tmp, copied here)
- id: ablations/rsac_residual_network/seed2
  role: ablation
  config: configs/ablations/rsac_residual_network.yaml
  commit: 4037a618be868a3c215948ecf7190dfa88fe92ac
  seed: 2
  tags:
  - residual-network
  label: rsac_residual retrained on per-episode link schedules, on the stage-4 base (issue 39 item 5; seed 2, trained in a
    worktree at this commit)
- id: ablations/rsac_residual_string_all_axes/seed0
  role: ablation
  config: configs/ablations/rsac_residual_string_all_axes.yaml
  commit: 6d39bf3810490654e91f7e42414913211a023624
  seed: 0
  tags:
  - residual-string-attempt
  label: 'residual on all three channels, chains 1-5 (the first recipe)'
- id: ablations/rsac_residual_string_all_axes/seed1
  role: ablation
  config: configs/ablations/rsac_residual_string_all_axes.yaml
  commit: 6d39bf3810490654e91f7e42414913211a023624
  seed: 1
  tags: []
  label: 'residual on all three channels, chains 1-5 (the first recipe), seed 1'
- id: ablations/rsac_residual_string_all_axes/seed2
  role: ablation
  config: configs/ablations/rsac_residual_string_all_axes.yaml
  commit: 6d39bf3810490654e91f7e42414913211a023624
  seed: 2
  tags: []
  label: 'residual on all three channels, chains 1-5 (the first recipe), seed 2'
- id: ablations/rsac_residual_string_penalty2/seed0
  role: ablation
  config: configs/ablations/rsac_residual_string_penalty2.yaml
  commit: 0e6e83bbf38a6ad84b6305c00e8566d3996f4bb4
  seed: 0
  tags:
  - residual-string-attempt
  label: 'all channels, string_penalty 2'
- id: ablations/rsac_residual_string_penalty5/seed0
  role: ablation
  config: configs/ablations/rsac_residual_string_penalty5.yaml
  commit: 0e6e83bbf38a6ad84b6305c00e8566d3996f4bb4
  seed: 0
  tags:
  - residual-string-attempt
  label: 'all channels, string_penalty 5'
- id: ablations/rsac_residual_string_vx/seed0
  role: ablation
  config: configs/ablations/rsac_residual_string_vx.yaml
  commit: 089d8a31e9d4aa5aff0f173d4c48cdf9fd2e88a7
  seed: 0
  tags:
  - residual-string-attempt
  label: 'vx only (the one change from the first recipe)'
- id: ablations/rsac_residual_string_vx_pen10/seed0
  role: ablation
  config: configs/ablations/rsac_residual_string_vx_pen10.yaml
  commit: ab9c6dec61504566fef9b4ea061a34186f2568ab
  seed: 0
  tags:
  - residual-string-attempt
  label: 'vx only, string_penalty 10'
- id: ablations/rsac_residual_forming_bound025/seed0
  role: ablation
  config: configs/ablations/rsac_residual_forming_bound025.yaml
  commit: 9bb9e9345b69beb27498dcd512e1a2e6f72c77cd
  seed: 0
  tags:
  - residual-forming-attempt
  label: 'bound 0.25, Fig. 7 start offsets, chains 1-5 (the first recipe)'
- id: ablations/rsac_residual_forming_bound075/seed0
  role: ablation
  config: configs/ablations/rsac_residual_forming_bound075.yaml
  commit: 77d0637f02ee3cecd232cb020cf3a6bd73320768
  seed: 0
  tags:
  - residual-forming-attempt
  label: 'bound 0.75'
- id: ablations/rsac_residual_forming_bound1_8s/seed0
  role: ablation
  config: configs/ablations/rsac_residual_forming_bound1_8s.yaml
  commit: 3d5a19179963fadf46e34dc26926e707356f14c4
  seed: 0
  tags:
  - residual-forming-attempt
  label: 'bound 1.0, 8 s episodes'
- id: rsac_residual_string/seed0
  role: shipped
  config: configs/train/rsac_residual_string.yaml
  commit: 9d9df6ad873e7d24de5af7afa292406956acea1c
  seed: 0
  tags: []
  label: 'rsac_residual_string, vx residual in chains of 5/10/15 (issue 40)'
- id: rsac_residual_string/seed1
  role: shipped
  config: configs/train/rsac_residual_string.yaml
  commit: 9d9df6ad873e7d24de5af7afa292406956acea1c
  seed: 1
  tags: []
  label: 'rsac_residual_string, vx residual in chains of 5/10/15 (issue 40)'
- id: rsac_residual_string/seed2
  role: shipped
  config: configs/train/rsac_residual_string.yaml
  commit: 9d9df6ad873e7d24de5af7afa292406956acea1c
  seed: 2
  tags: []
  label: 'rsac_residual_string, vx residual in chains of 5/10/15 (issue 40)'
- id: ablations/rsac_residual_string_vx_pen2/seed0
  role: ablation
  config: configs/ablations/rsac_residual_string_vx_pen2.yaml
  commit: 089d8a31e9d4aa5aff0f173d4c48cdf9fd2e88a7
  seed: 0
  tags:
  - residual-string-attempt
  label: 'vx only, string_penalty 2 (the runner-up: tuning score median 0.213)'
- id: ablations/rsac_residual_string_vx_pen2/seed1
  role: ablation
  config: configs/ablations/rsac_residual_string_vx_pen2.yaml
  commit: 3d5a19179963fadf46e34dc26926e707356f14c4
  seed: 1
  tags: []
  label: 'vx only, string_penalty 2, seed 1'
- id: ablations/rsac_residual_string_vx_pen2/seed2
  role: ablation
  config: configs/ablations/rsac_residual_string_vx_pen2.yaml
  commit: 3d5a19179963fadf46e34dc26926e707356f14c4
  seed: 2
  tags: []
  label: 'vx only, string_penalty 2, seed 2'
- id: ablations/rsac_residual_forming_final/seed0
  role: ablation
  config: configs/ablations/rsac_residual_forming_final.yaml
  commit: 8569c5ae729c52498e4327d20e40d71f6117c43a
  seed: 0
  tags:
  - residual-forming-attempt
  label: 'bound 1.0, its last weights (shipped in 0.20.0-0.21.0)'
- id: ablations/rsac_residual_forming_bound1_480k/seed0
  role: ablation
  config: configs/ablations/rsac_residual_forming_bound1_480k.yaml
  commit: d454583d0b23bac45c2efcc9d88ed995f6821e67
  seed: 0
  tags:
  - residual-forming-attempt
  label: 'bound 1.0, 480k env steps'
- id: ablations/rsac_residual_forming_final/seed1
  role: ablation
  config: configs/ablations/rsac_residual_forming_final.yaml
  commit: fa7f726c38577271369ad7a643997369e28dae9d
  seed: 1
  tags:
  - residual-forming-attempt
  label: 'bound 1.0, its last weights (shipped in 0.20.0-0.21.0)'
- id: ablations/rsac_residual_forming_final/seed2
  role: ablation
  config: configs/ablations/rsac_residual_forming_final.yaml
  commit: fa7f726c38577271369ad7a643997369e28dae9d
  seed: 2
  tags:
  - residual-forming-attempt
  label: 'bound 1.0, its last weights (shipped in 0.20.0-0.21.0)'
- id: ablations/rsac_residual_forming_pen025/seed0
  role: ablation
  config: configs/ablations/rsac_residual_forming_pen025.yaml
  commit: 1bdcef216605cb96084ea16dd9a1b086989dd9de
  seed: 0
  tags:
  - residual-forming-attempt
  label: 'bound 1.0, residual L2 penalty 0.25'
- id: ablations/rsac_residual_forming_caps025/seed0
  role: ablation
  config: configs/ablations/rsac_residual_forming_caps025.yaml
  commit: 1bdcef216605cb96084ea16dd9a1b086989dd9de
  seed: 0
  tags:
  - residual-forming-attempt
  label: 'bound 1.0, CAPS 0.25'
- id: ablations/rsac_residual_forming_turn/seed0
  role: ablation
  config: configs/train/rsac_residual_forming.yaml
  commit: f7e318cf74e1581b3dc9865c5eb6f9f1db7e644c
  seed: 0
  tags:
  - residual-forming-attempt
  label: 'bound 1.0 on the coordinated-turn base (0.21.0)'
- id: ablations/rsac_residual_network_turn/seed0
  role: ablation
  config: configs/ablations/rsac_residual_network_turn.yaml
  commit: f7e318cf74e1581b3dc9865c5eb6f9f1db7e644c
  seed: 0
  tags:
  - residual-network-turn
  label: 'rsac_residual retrained on per-episode link schedules, on the coordinated-turn base (issue 39, 0.21.0)'
- id: ablations/rsac_residual_network_turn/seed1
  role: ablation
  config: configs/ablations/rsac_residual_network_turn.yaml
  commit: f7e318cf74e1581b3dc9865c5eb6f9f1db7e644c
  seed: 1
  tags:
  - residual-network-turn
  label: 'rsac_residual retrained on per-episode link schedules, on the coordinated-turn base (issue 39, 0.21.0)'
- id: ablations/rsac_residual_network_turn/seed2
  role: ablation
  config: configs/ablations/rsac_residual_network_turn.yaml
  commit: f7e318cf74e1581b3dc9865c5eb6f9f1db7e644c
  seed: 2
  tags:
  - residual-network-turn
  label: 'rsac_residual retrained on per-episode link schedules, on the coordinated-turn base (issue 39, 0.21.0)'
- id: ablations/rsac_residual_forming_vselect/seed0
  role: ablation
  config: configs/ablations/rsac_residual_forming_vselect.yaml
  commit: bc40ecc706f8f15d8294b0c528d6e4577c87c90c
  seed: 0
  tags:
  - residual-forming-attempt
  label: 'bound 1.0, the weights chosen on 10 perturbed V starts (0.22.0)'
- id: ablations/rsac_residual_forming_vselect/seed1
  role: ablation
  config: configs/ablations/rsac_residual_forming_vselect.yaml
  commit: bc40ecc706f8f15d8294b0c528d6e4577c87c90c
  seed: 1
  tags:
  - residual-forming-attempt
  label: 'bound 1.0, the weights chosen on 10 perturbed V starts (0.22.0)'
- id: ablations/rsac_residual_forming_vselect/seed2
  role: ablation
  config: configs/ablations/rsac_residual_forming_vselect.yaml
  commit: 85bed4be4c5e931c6fd4c253db0bcb55b9415273
  seed: 2
  tags:
  - residual-forming-attempt
  label: 'bound 1.0, the weights chosen on 10 perturbed V starts (0.22.0)'
- id: ablations/rsac_residual_forming_vselect_caps025/seed0
  role: ablation
  config: configs/ablations/rsac_residual_forming_vselect_caps025.yaml
  commit: 0d0d79ca4dd571b683957b87fa3412f8f3b120b2
  seed: 0
  tags:
  - residual-forming-attempt
  label: 'chosen on perturbed V starts, CAPS 0.25'
- id: ablations/rsac_residual_forming_vselect_480k/seed0
  role: ablation
  config: configs/ablations/rsac_residual_forming_vselect_480k.yaml
  commit: 85bed4be4c5e931c6fd4c253db0bcb55b9415273
  seed: 0
  tags:
  - residual-forming-attempt
  label: 'chosen on 10 perturbed V starts, 480k env steps (shipped in 0.22.0)'
- id: ablations/rsac_residual_forming_vselect_480k/seed1
  role: ablation
  config: configs/ablations/rsac_residual_forming_vselect_480k.yaml
  commit: 85bed4be4c5e931c6fd4c253db0bcb55b9415273
  seed: 1
  tags:
  - residual-forming-attempt
  label: 'chosen on 10 perturbed V starts, 480k env steps (shipped in 0.22.0)'
- id: ablations/rsac_residual_forming_vselect_480k/seed2
  role: ablation
  config: configs/ablations/rsac_residual_forming_vselect_480k.yaml
  commit: 85bed4be4c5e931c6fd4c253db0bcb55b9415273
  seed: 2
  tags:
  - residual-forming-attempt
  label: 'chosen on 10 perturbed V starts, 480k env steps (shipped in 0.22.0)'
- id: rsac_residual_forming/seed0
  role: shipped
  config: configs/train/rsac_residual_forming.yaml
  commit: a9d11f24eb65defd010093d4a26dccea2faf2df4
  seed: 0
  tags: []
  label: 'rsac_residual_forming, bound 1.0, Fig. 7 start offsets, chains 1-5, follower_share 0.5, 480k env steps, the weights chosen on 10 perturbed V starts (issue 40, 0.23.0)'
- id: rsac_residual_forming/seed1
  role: shipped
  config: configs/train/rsac_residual_forming.yaml
  commit: a9d11f24eb65defd010093d4a26dccea2faf2df4
  seed: 1
  tags: []
  label: 'rsac_residual_forming, bound 1.0, Fig. 7 start offsets, chains 1-5, follower_share 0.5, 480k env steps, the weights chosen on 10 perturbed V starts (issue 40, 0.23.0)'
- id: rsac_residual_forming/seed2
  role: shipped
  config: configs/train/rsac_residual_forming.yaml
  commit: a9d11f24eb65defd010093d4a26dccea2faf2df4
  seed: 2
  tags: []
  label: 'rsac_residual_forming, bound 1.0, Fig. 7 start offsets, chains 1-5, follower_share 0.5, 480k env steps, the weights chosen on 10 perturbed V starts (issue 40, 0.23.0)'
# ---------------------------------------------------------------------------------------------------------------
# variants: the measured variants of RESULTS.md (repro eval ablations; ./reproduce.sh ablations), read by
# repro.experiments.ablations through repro.runs.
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

# ---------------------------------------------------------------------------------------------------------------
# diagnosis: the one-change diagnosis runs of the adaptive RSAC (docs/diagnosis.md reads them through repro.runs)
diagnosis:
# The one-change diagnosis runs of the adaptive RSAC (issue 17), as data: docs/diagnosis.md reads them from here.
  # Each run is a folder under results/diagnostics/<run>/<point> (the sweep's protocol at the bar's points), made by
  #   repro eval random-motion --controller rsac_prev_action_adaptive --checkpoint DIR --max-speed 1.0 --episodes 10 \
  #     --delay S --loss P --noise M --out results/diagnostics/<run>/<point>
  # `seed`: the shipped seed it starts from or is compared with. Adding a run is one entry here (and its folder).
  points:
    paper:
      axis: delay_s
      value: 0.1
      delay_s: 0.1
      loss: 0.0
      noise_m: 0.005
    delay0.3:
      axis: delay_s
      value: 0.3
      delay_s: 0.3
      loss: 0.0
      noise_m: 0.005
    delay0.5:
      axis: delay_s
      value: 0.5
      delay_s: 0.5
      loss: 0.0
      noise_m: 0.005
    loss0.3:
      axis: packet_loss
      value: 0.3
      delay_s: 0.1
      loss: 0.3
      noise_m: 0.005
    loss0.5:
      axis: packet_loss
      value: 0.5
      delay_s: 0.1
      loss: 0.5
      noise_m: 0.005
    noise0.03:
      axis: noise_m
      value: 0.03
      delay_s: 0.1
      loss: 0.0
      noise_m: 0.03
    noise0.05:
      axis: noise_m
      value: 0.05
      delay_s: 0.1
      loss: 0.0
      noise_m: 0.05
  budget:
    adaptive_600k:
      what: budget 600k env steps
      seed: 0
    adaptive_600k_seed1:
      what: budget 600k env steps
      seed: 1
    adaptive_600k_seed2:
      what: budget 600k env steps
      seed: 2
    adaptive_1m:
      what: budget 1M env steps
      seed: 0
    adaptive_1m_final:
      what: budget 1M env steps, its last checkpoint (not the selected best)
      seed: 0
    adaptive_nocaps:
      what: no CAPS terms (300k)
      seed: 0
    adaptive_caps01:
      what: a tenth of the CAPS weights (300k)
      seed: 0
  split:
    adaptive_sensing:
      what: only the sensing randomised (delay, loss, noise)
      seed: 0
    adaptive_geometry:
      what: only the leader speed, slot and plant randomised
      seed: 0
    adaptive_noslot:
      what: all but the slot randomised
      seed: 0
    adaptive_noslot_seed1:
      what: all but the slot randomised
      seed: 1
    adaptive_nominal_env:
      what: nothing randomised (the nominal env, CAPS kept)
      seed: 0
  next:
    adaptive_hidden128:
      what: twice the width (hidden 128)
      seed: 0
    adaptive_noslot:
      what: all but the slot randomised
      seed: 0
    adaptive_noslot_caps01:
      what: all but the slot randomised, a tenth of the CAPS weights
      seed: 0
  inputs:  # issue 26 item 2: what the observer-PID has, given to the actor (configs/ablations/rsac_prev_action_adaptive_slot*.yaml)
    adaptive_slot:
      what: its slot as an actor input
      seed: 0
    adaptive_slot_velocity:
      what: its slot and the observer's slot velocity as actor inputs
      seed: 0
