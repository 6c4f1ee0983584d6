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
    gain scale x switch margin x nominal prior, gains and densities from pid_observer; conditions: delays [0.0, 0.1, 0.2,
    0.3, 0.4, 0.5] s at the nominal noise and noises [0.0, 0.025, 0.05] m at the nominal delay, x speeds [0.8, 1.5] m/s, tuning
    seeds [1000, 1001, 1002, 1003, 1004] (no evaluation uses them), score = mean distance error + 0.01 m/deg x mean heading
    error'
  best:
    forgetting: 0.99
    noise_gain_scale: 0.5
    switch_margin: 0.0
    prior_nats: 0.0
    score: 0.11472
    distance_m: 0.10561
    angle_deg: 0.9116
  grid:
  - forgetting: 0.99
    noise_gain_scale: 1.0
    switch_margin: 0.0
    prior_nats: 0.0
    score: 0.12251
    distance_m: 0.11316
    angle_deg: 0.9342
  - forgetting: 0.99
    noise_gain_scale: 1.0
    switch_margin: 0.0
    prior_nats: 3.0
    score: 0.1253
    distance_m: 0.11573
    angle_deg: 0.9577
  - forgetting: 0.99
    noise_gain_scale: 1.0
    switch_margin: 2.0
    prior_nats: 0.0
    score: 0.126
    distance_m: 0.11645
    angle_deg: 0.9551
  - forgetting: 0.99
    noise_gain_scale: 1.0
    switch_margin: 2.0
    prior_nats: 3.0
    score: 0.13045
    distance_m: 0.12083
    angle_deg: 0.9629
  - forgetting: 0.99
    noise_gain_scale: 0.7
    switch_margin: 0.0
    prior_nats: 0.0
    score: 0.11615
    distance_m: 0.10707
    angle_deg: 0.9077
  - forgetting: 0.99
    noise_gain_scale: 0.7
    switch_margin: 0.0
    prior_nats: 3.0
    score: 0.11876
    distance_m: 0.10941
    angle_deg: 0.935
  - forgetting: 0.99
    noise_gain_scale: 0.7
    switch_margin: 2.0
    prior_nats: 0.0
    score: 0.11965
    distance_m: 0.11028
    angle_deg: 0.9374
  - forgetting: 0.99
    noise_gain_scale: 0.7
    switch_margin: 2.0
    prior_nats: 3.0
    score: 0.12392
    distance_m: 0.11446
    angle_deg: 0.9459
  - forgetting: 0.99
    noise_gain_scale: 0.5
    switch_margin: 0.0
    prior_nats: 0.0
    score: 0.11472
    distance_m: 0.10561
    angle_deg: 0.9116
  - forgetting: 0.99
    noise_gain_scale: 0.5
    switch_margin: 0.0
    prior_nats: 3.0
    score: 0.11669
    distance_m: 0.10726
    angle_deg: 0.9428
  - forgetting: 0.99
    noise_gain_scale: 0.5
    switch_margin: 2.0
    prior_nats: 0.0
    score: 0.11675
    distance_m: 0.10732
    angle_deg: 0.9425
  - forgetting: 0.99
    noise_gain_scale: 0.5
    switch_margin: 2.0
    prior_nats: 3.0
    score: 0.12232
    distance_m: 0.11274
    angle_deg: 0.9577
  - forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 0.0
    prior_nats: 0.0
    score: 0.11481
    distance_m: 0.10552
    angle_deg: 0.929
  - forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 0.0
    prior_nats: 3.0
    score: 0.11681
    distance_m: 0.10703
    angle_deg: 0.9778
  - forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 2.0
    prior_nats: 0.0
    score: 0.11656
    distance_m: 0.10677
    angle_deg: 0.9788
  - forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 2.0
    prior_nats: 3.0
    score: 0.1225
    distance_m: 0.11246
    angle_deg: 1.0039
  git_commit: 1786b32aff2e5b721396f6bb740b92a87730af2a-dirty
  wall_time_s: 237.8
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
  noise_gain_scale: 0.5
  switch_margin: 0.0
  prior_nats: 0.0
