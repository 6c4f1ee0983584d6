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
    1.5] m/s, tuning seeds [1000, 1001, 1002, 1003, 1004] (no evaluation uses them), score = mean distance error + 0.01 m/deg
    x mean heading error'
  best:
    forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 0.0
    prior_nats: 0.0
    noise_window: 30
    noise_min_samples: 10
    score: 0.11123
    distance_m: 0.10238
    angle_deg: 0.8852
  grid:
  - forgetting: 0.99
    noise_gain_scale: 1.0
    switch_margin: 0.0
    prior_nats: 0.0
    noise_window: 0
    noise_min_samples: 7
    score: 0.12251
    distance_m: 0.11316
    angle_deg: 0.9342
  - forgetting: 0.99
    noise_gain_scale: 1.0
    switch_margin: 0.0
    prior_nats: 0.0
    noise_window: 30
    noise_min_samples: 5
    score: 0.11867
    distance_m: 0.10953
    angle_deg: 0.9148
  - forgetting: 0.99
    noise_gain_scale: 1.0
    switch_margin: 0.0
    prior_nats: 0.0
    noise_window: 30
    noise_min_samples: 7
    score: 0.11845
    distance_m: 0.10927
    angle_deg: 0.9175
  - forgetting: 0.99
    noise_gain_scale: 1.0
    switch_margin: 0.0
    prior_nats: 0.0
    noise_window: 30
    noise_min_samples: 10
    score: 0.11893
    distance_m: 0.10973
    angle_deg: 0.9205
  - forgetting: 0.99
    noise_gain_scale: 0.7
    switch_margin: 0.0
    prior_nats: 0.0
    noise_window: 0
    noise_min_samples: 7
    score: 0.11615
    distance_m: 0.10707
    angle_deg: 0.9077
  - forgetting: 0.99
    noise_gain_scale: 0.7
    switch_margin: 0.0
    prior_nats: 0.0
    noise_window: 30
    noise_min_samples: 5
    score: 0.11428
    distance_m: 0.10528
    angle_deg: 0.9005
  - forgetting: 0.99
    noise_gain_scale: 0.7
    switch_margin: 0.0
    prior_nats: 0.0
    noise_window: 30
    noise_min_samples: 7
    score: 0.11428
    distance_m: 0.1052
    angle_deg: 0.9077
  - forgetting: 0.99
    noise_gain_scale: 0.7
    switch_margin: 0.0
    prior_nats: 0.0
    noise_window: 30
    noise_min_samples: 10
    score: 0.11397
    distance_m: 0.10491
    angle_deg: 0.9058
  - forgetting: 0.99
    noise_gain_scale: 0.5
    switch_margin: 0.0
    prior_nats: 0.0
    noise_window: 0
    noise_min_samples: 7
    score: 0.11472
    distance_m: 0.10561
    angle_deg: 0.9116
  - forgetting: 0.99
    noise_gain_scale: 0.5
    switch_margin: 0.0
    prior_nats: 0.0
    noise_window: 30
    noise_min_samples: 5
    score: 0.11295
    distance_m: 0.10403
    angle_deg: 0.8919
  - forgetting: 0.99
    noise_gain_scale: 0.5
    switch_margin: 0.0
    prior_nats: 0.0
    noise_window: 30
    noise_min_samples: 7
    score: 0.11205
    distance_m: 0.10313
    angle_deg: 0.8914
  - forgetting: 0.99
    noise_gain_scale: 0.5
    switch_margin: 0.0
    prior_nats: 0.0
    noise_window: 30
    noise_min_samples: 10
    score: 0.11225
    distance_m: 0.10336
    angle_deg: 0.8886
  - forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 0.0
    prior_nats: 0.0
    noise_window: 0
    noise_min_samples: 7
    score: 0.11481
    distance_m: 0.10552
    angle_deg: 0.929
  - forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 0.0
    prior_nats: 0.0
    noise_window: 30
    noise_min_samples: 5
    score: 0.11285
    distance_m: 0.10396
    angle_deg: 0.8891
  - forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 0.0
    prior_nats: 0.0
    noise_window: 30
    noise_min_samples: 7
    score: 0.11143
    distance_m: 0.10253
    angle_deg: 0.8895
  - forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 0.0
    prior_nats: 0.0
    noise_window: 30
    noise_min_samples: 10
    score: 0.11123
    distance_m: 0.10238
    angle_deg: 0.8852
  git_commit: a4ccf8146d7f64945d6498522b743afe45015ef3
  wall_time_s: 149.3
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
  noise_window: 30
  noise_min_samples: 10
