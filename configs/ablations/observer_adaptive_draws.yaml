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
    noise_min_samples: 10
    score: 0.15203
    one_axis_score: 0.11481
    randomized_score: 0.18925
    distance_m: 0.10552
    angle_deg: 0.929
    randomized_distance_m: 0.17213
  grid:
  - forgetting: 0.99
    noise_gain_scale: 0.7
    switch_margin: 0.0
    prior_nats: 0.0
    noise_window: 0
    noise_min_samples: 10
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
    noise_gain_scale: 0.5
    switch_margin: 0.0
    prior_nats: 0.0
    noise_window: 0
    noise_min_samples: 10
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
    noise_gain_scale: 0.35
    switch_margin: 0.0
    prior_nats: 0.0
    noise_window: 0
    noise_min_samples: 10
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
    noise_gain_scale: 0.25
    switch_margin: 0.0
    prior_nats: 0.0
    noise_window: 0
    noise_min_samples: 10
    score: 0.15324
    one_axis_score: 0.11691
    randomized_score: 0.18956
    distance_m: 0.10731
    angle_deg: 0.9606
    randomized_distance_m: 0.17182
  - forgetting: 0.99
    noise_gain_scale: 0.25
    switch_margin: 0.0
    prior_nats: 0.0
    noise_window: 30
    noise_min_samples: 5
    score: 0.15537
    one_axis_score: 0.1138
    randomized_score: 0.19694
    distance_m: 0.10482
    angle_deg: 0.8976
    randomized_distance_m: 0.17857
  - forgetting: 0.99
    noise_gain_scale: 0.18
    switch_margin: 0.0
    prior_nats: 0.0
    noise_window: 0
    noise_min_samples: 10
    score: 0.15946
    one_axis_score: 0.12083
    randomized_score: 0.19809
    distance_m: 0.11083
    angle_deg: 1.0007
    randomized_distance_m: 0.17913
  - forgetting: 0.99
    noise_gain_scale: 0.18
    switch_margin: 0.0
    prior_nats: 0.0
    noise_window: 30
    noise_min_samples: 5
    score: 0.1605
    one_axis_score: 0.11686
    randomized_score: 0.20413
    distance_m: 0.10767
    angle_deg: 0.9191
    randomized_distance_m: 0.18486
  git_commit: df763978b1a75c7bf8cae08c652c250c32e8548f
  wall_time_s: 129.8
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
  noise_min_samples: 10
