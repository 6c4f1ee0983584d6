# A reference, not a paper controller: pid_observer_adaptive (repro/control/adaptive_observer.py), the
# observer-PID over a bank of (delay, sensor sigma) hypotheses weighted by innovation likelihood (MMAE).
# Built from the nominal config plus the ranges under `bank` (the training ranges of
# configs/env_randomized.yaml); never told the run's condition. Gains and filter densities are
# pid_observer's; the bank's settings are tuned by `repro tune observer-adaptive` (grid under `tuning`).
x:
  kp: 3.0
  ki: 0.5
  kd: 0.0
y:
  kp: 3.0
  ki: 0.5
  kd: 0.0
z:
  kp: 3.0
  ki: 0.5
  kd: 0.0
observer:
  accel_psd: 0.1
  yaw_accel_psd: 0.1
  feedforward: 1.0
tuning:
  procedure: 'repro tune observer-adaptive (repro/experiments/tune_observer.py): grid over the bank''s forgetting x noise
    gain scale x switch margin x nominal prior x sigma estimate, gains and densities from pid_observer; conditions: delays
    [0.0, 0.1, 0.2, 0.3, 0.4, 0.5] s at the nominal noise and noises [0.0, 0.025, 0.05] m at the nominal delay, x speeds [0.8,
    1.5] m/s, tuning seeds [1000, 1001, 1002, 1003, 1004] (no evaluation uses them), and 40 draws of configs/env_randomized.yaml
    at 1.0 m/s, seeds 1000-1039; per part, mean distance error + 0.01 m/deg x mean heading error; score = the mean of the
    two parts'
  best:
    forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 0.0
    prior_nats: 0.0
    noise_window: 0
    noise_min_samples: 7
    score: 0.15203
    one_axis_score: 0.11481
    randomized_score: 0.18925
    distance_m: 0.10552
    angle_deg: 0.929
    randomized_distance_m: 0.17213
  grid:
  - forgetting: 0.99
    noise_gain_scale: 1.0
    switch_margin: 0.0
    prior_nats: 0.0
    noise_window: 0
    noise_min_samples: 7
    score: 0.18656
    one_axis_score: 0.12251
    randomized_score: 0.2506
    distance_m: 0.11316
    angle_deg: 0.9342
    randomized_distance_m: 0.23143
  - forgetting: 0.99
    noise_gain_scale: 1.0
    switch_margin: 0.0
    prior_nats: 0.0
    noise_window: 30
    noise_min_samples: 5
    score: 0.19535
    one_axis_score: 0.11876
    randomized_score: 0.27193
    distance_m: 0.1096
    angle_deg: 0.9164
    randomized_distance_m: 0.25216
  - forgetting: 0.99
    noise_gain_scale: 1.0
    switch_margin: 0.0
    prior_nats: 0.0
    noise_window: 30
    noise_min_samples: 7
    score: 0.19868
    one_axis_score: 0.11845
    randomized_score: 0.27892
    distance_m: 0.10928
    angle_deg: 0.9175
    randomized_distance_m: 0.2589
  - forgetting: 0.99
    noise_gain_scale: 1.0
    switch_margin: 0.0
    prior_nats: 0.0
    noise_window: 30
    noise_min_samples: 10
    score: 0.20361
    one_axis_score: 0.11891
    randomized_score: 0.28831
    distance_m: 0.10971
    angle_deg: 0.9205
    randomized_distance_m: 0.26771
  - forgetting: 0.99
    noise_gain_scale: 0.7
    switch_margin: 0.0
    prior_nats: 0.0
    noise_window: 0
    noise_min_samples: 7
    score: 0.16703
    one_axis_score: 0.11615
    randomized_score: 0.21791
    distance_m: 0.10707
    angle_deg: 0.9077
    randomized_distance_m: 0.19999
  - forgetting: 0.99
    noise_gain_scale: 0.7
    switch_margin: 0.0
    prior_nats: 0.0
    noise_window: 30
    noise_min_samples: 5
    score: 0.17553
    one_axis_score: 0.11438
    randomized_score: 0.23667
    distance_m: 0.10536
    angle_deg: 0.9026
    randomized_distance_m: 0.21823
  - forgetting: 0.99
    noise_gain_scale: 0.7
    switch_margin: 0.0
    prior_nats: 0.0
    noise_window: 30
    noise_min_samples: 7
    score: 0.17718
    one_axis_score: 0.1143
    randomized_score: 0.24005
    distance_m: 0.10522
    angle_deg: 0.9079
    randomized_distance_m: 0.22141
  - forgetting: 0.99
    noise_gain_scale: 0.7
    switch_margin: 0.0
    prior_nats: 0.0
    noise_window: 30
    noise_min_samples: 10
    score: 0.17876
    one_axis_score: 0.11397
    randomized_score: 0.24356
    distance_m: 0.10491
    angle_deg: 0.9058
    randomized_distance_m: 0.22404
  - forgetting: 0.99
    noise_gain_scale: 0.5
    switch_margin: 0.0
    prior_nats: 0.0
    noise_window: 0
    noise_min_samples: 7
    score: 0.15524
    one_axis_score: 0.11472
    randomized_score: 0.19577
    distance_m: 0.10561
    angle_deg: 0.9116
    randomized_distance_m: 0.17871
  - forgetting: 0.99
    noise_gain_scale: 0.5
    switch_margin: 0.0
    prior_nats: 0.0
    noise_window: 30
    noise_min_samples: 5
    score: 0.15967
    one_axis_score: 0.11307
    randomized_score: 0.20627
    distance_m: 0.10413
    angle_deg: 0.8947
    randomized_distance_m: 0.18853
  - forgetting: 0.99
    noise_gain_scale: 0.5
    switch_margin: 0.0
    prior_nats: 0.0
    noise_window: 30
    noise_min_samples: 7
    score: 0.16213
    one_axis_score: 0.11206
    randomized_score: 0.2122
    distance_m: 0.10314
    angle_deg: 0.8919
    randomized_distance_m: 0.19419
  - forgetting: 0.99
    noise_gain_scale: 0.5
    switch_margin: 0.0
    prior_nats: 0.0
    noise_window: 30
    noise_min_samples: 10
    score: 0.16425
    one_axis_score: 0.11228
    randomized_score: 0.21623
    distance_m: 0.10339
    angle_deg: 0.8886
    randomized_distance_m: 0.19755
  - forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 0.0
    prior_nats: 0.0
    noise_window: 0
    noise_min_samples: 7
    score: 0.15203
    one_axis_score: 0.11481
    randomized_score: 0.18925
    distance_m: 0.10552
    angle_deg: 0.929
    randomized_distance_m: 0.17213
  - forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 0.0
    prior_nats: 0.0
    noise_window: 30
    noise_min_samples: 5
    score: 0.15489
    one_axis_score: 0.11295
    randomized_score: 0.19683
    distance_m: 0.10403
    angle_deg: 0.892
    randomized_distance_m: 0.17906
  - forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 0.0
    prior_nats: 0.0
    noise_window: 30
    noise_min_samples: 7
    score: 0.15644
    one_axis_score: 0.11144
    randomized_score: 0.20145
    distance_m: 0.10253
    angle_deg: 0.8902
    randomized_distance_m: 0.18339
  - forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 0.0
    prior_nats: 0.0
    noise_window: 30
    noise_min_samples: 10
    score: 0.15886
    one_axis_score: 0.11129
    randomized_score: 0.20644
    distance_m: 0.10244
    angle_deg: 0.8853
    randomized_distance_m: 0.18777
  git_commit: 628f0060559a287cc2d51c9f73f97eead7e9fcf0-dirty
  wall_time_s: 207.3
  command: repro tune observer-adaptive
bank:
  delay_s:
    low: 0.0
    high: 0.5
  noise_m:
    low: 0.005
    high: 0.05
  noise_levels: 3
  forgetting: 0.99
  noise_gain_scale: 0.35
  switch_margin: 0.0
  prior_nats: 0.0
  noise_window: 0
  noise_min_samples: 7
