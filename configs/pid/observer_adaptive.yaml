# A reference, not a paper controller: pid_observer_adaptive (repro/control/adaptive_observer.py), the
# observer-PID over a bank of (delay, sensor sigma) hypotheses, each scored every period (MMAE).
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
  procedure: 'repro tune observer-adaptive (repro/experiments/tune_observer.py): grid over the bank''s evidence (likelihood,
    or prediction 2 or 3 periods ahead) x forgetting x noise gain scale x switch margin x nominal prior, then (stage 2, over
    the winner) the periods the nominal sigma is held at an episode start [0, 5, 10, 15, 20]; gains and densities from pid_observer;
    conditions: delays [0.0, 0.1, 0.2, 0.3, 0.4, 0.5] s at the nominal noise and noises [0.0, 0.025, 0.05] m at the nominal
    delay, x speeds [0.8, 1.5] m/s, tuning seeds [1000, 1001, 1002, 1003, 1004] (no evaluation uses them), score = mean distance
    error + 0.01 m/deg x mean heading error; then (stage 3, over the winner, the same conditions plus packet losses [0.3,
    0.5]) no blend toward a raw PID, or one of window [50, 100] x min noise samples [2, 10] x observer weight at high noise
    [0.0, 0.5] x at high loss [0.5, 1.0]'
  best:
    evidence: prediction
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 2.0
    prior_nats: 0.0
    noise_hold_periods: 10
    score: 0.10051
    distance_m: 0.09228
    angle_deg: 0.823
  grid:
  - evidence: likelihood
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 1.0
    switch_margin: 0.0
    prior_nats: 0.0
    noise_hold_periods: 0
    score: 0.12251
    distance_m: 0.11316
    angle_deg: 0.9342
  - evidence: likelihood
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 1.0
    switch_margin: 0.0
    prior_nats: 3.0
    noise_hold_periods: 0
    score: 0.1253
    distance_m: 0.11573
    angle_deg: 0.9577
  - evidence: likelihood
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 1.0
    switch_margin: 2.0
    prior_nats: 0.0
    noise_hold_periods: 0
    score: 0.126
    distance_m: 0.11645
    angle_deg: 0.9551
  - evidence: likelihood
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 1.0
    switch_margin: 2.0
    prior_nats: 3.0
    noise_hold_periods: 0
    score: 0.13045
    distance_m: 0.12083
    angle_deg: 0.9629
  - evidence: likelihood
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.7
    switch_margin: 0.0
    prior_nats: 0.0
    noise_hold_periods: 0
    score: 0.11615
    distance_m: 0.10707
    angle_deg: 0.9077
  - evidence: likelihood
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.7
    switch_margin: 0.0
    prior_nats: 3.0
    noise_hold_periods: 0
    score: 0.11876
    distance_m: 0.10941
    angle_deg: 0.935
  - evidence: likelihood
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.7
    switch_margin: 2.0
    prior_nats: 0.0
    noise_hold_periods: 0
    score: 0.11965
    distance_m: 0.11028
    angle_deg: 0.9374
  - evidence: likelihood
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.7
    switch_margin: 2.0
    prior_nats: 3.0
    noise_hold_periods: 0
    score: 0.12392
    distance_m: 0.11446
    angle_deg: 0.9459
  - evidence: likelihood
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.5
    switch_margin: 0.0
    prior_nats: 0.0
    noise_hold_periods: 0
    score: 0.11472
    distance_m: 0.10561
    angle_deg: 0.9116
  - evidence: likelihood
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.5
    switch_margin: 0.0
    prior_nats: 3.0
    noise_hold_periods: 0
    score: 0.11669
    distance_m: 0.10726
    angle_deg: 0.9428
  - evidence: likelihood
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.5
    switch_margin: 2.0
    prior_nats: 0.0
    noise_hold_periods: 0
    score: 0.11675
    distance_m: 0.10732
    angle_deg: 0.9425
  - evidence: likelihood
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.5
    switch_margin: 2.0
    prior_nats: 3.0
    noise_hold_periods: 0
    score: 0.12232
    distance_m: 0.11274
    angle_deg: 0.9577
  - evidence: likelihood
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 0.0
    prior_nats: 0.0
    noise_hold_periods: 0
    score: 0.11481
    distance_m: 0.10552
    angle_deg: 0.929
  - evidence: likelihood
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 0.0
    prior_nats: 3.0
    noise_hold_periods: 0
    score: 0.11681
    distance_m: 0.10703
    angle_deg: 0.9778
  - evidence: likelihood
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 2.0
    prior_nats: 0.0
    noise_hold_periods: 0
    score: 0.11656
    distance_m: 0.10677
    angle_deg: 0.9788
  - evidence: likelihood
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 2.0
    prior_nats: 3.0
    noise_hold_periods: 0
    score: 0.1225
    distance_m: 0.11246
    angle_deg: 1.0039
  - evidence: likelihood
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.25
    switch_margin: 0.0
    prior_nats: 0.0
    noise_hold_periods: 0
    score: 0.11691
    distance_m: 0.10731
    angle_deg: 0.9606
  - evidence: likelihood
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.25
    switch_margin: 0.0
    prior_nats: 3.0
    noise_hold_periods: 0
    score: 0.11957
    distance_m: 0.10923
    angle_deg: 1.0338
  - evidence: likelihood
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.25
    switch_margin: 2.0
    prior_nats: 0.0
    noise_hold_periods: 0
    score: 0.1189
    distance_m: 0.10858
    angle_deg: 1.0325
  - evidence: likelihood
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.25
    switch_margin: 2.0
    prior_nats: 3.0
    noise_hold_periods: 0
    score: 0.12536
    distance_m: 0.1147
    angle_deg: 1.0661
  - evidence: prediction
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 1.0
    switch_margin: 0.0
    prior_nats: 0.0
    noise_hold_periods: 0
    score: 0.11076
    distance_m: 0.10184
    angle_deg: 0.8916
  - evidence: prediction
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 1.0
    switch_margin: 0.0
    prior_nats: 3.0
    noise_hold_periods: 0
    score: 0.11052
    distance_m: 0.10162
    angle_deg: 0.8896
  - evidence: prediction
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 1.0
    switch_margin: 2.0
    prior_nats: 0.0
    noise_hold_periods: 0
    score: 0.1105
    distance_m: 0.10159
    angle_deg: 0.8912
  - evidence: prediction
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 1.0
    switch_margin: 2.0
    prior_nats: 3.0
    noise_hold_periods: 0
    score: 0.11007
    distance_m: 0.10117
    angle_deg: 0.8895
  - evidence: prediction
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.7
    switch_margin: 0.0
    prior_nats: 0.0
    noise_hold_periods: 0
    score: 0.10529
    distance_m: 0.09668
    angle_deg: 0.8608
  - evidence: prediction
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.7
    switch_margin: 0.0
    prior_nats: 3.0
    noise_hold_periods: 0
    score: 0.105
    distance_m: 0.09642
    angle_deg: 0.8578
  - evidence: prediction
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.7
    switch_margin: 2.0
    prior_nats: 0.0
    noise_hold_periods: 0
    score: 0.10493
    distance_m: 0.09632
    angle_deg: 0.8607
  - evidence: prediction
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.7
    switch_margin: 2.0
    prior_nats: 3.0
    noise_hold_periods: 0
    score: 0.10517
    distance_m: 0.09659
    angle_deg: 0.8579
  - evidence: prediction
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.5
    switch_margin: 0.0
    prior_nats: 0.0
    noise_hold_periods: 0
    score: 0.1029
    distance_m: 0.09447
    angle_deg: 0.8425
  - evidence: prediction
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.5
    switch_margin: 0.0
    prior_nats: 3.0
    noise_hold_periods: 0
    score: 0.10257
    distance_m: 0.09417
    angle_deg: 0.8405
  - evidence: prediction
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.5
    switch_margin: 2.0
    prior_nats: 0.0
    noise_hold_periods: 0
    score: 0.1025
    distance_m: 0.09408
    angle_deg: 0.8423
  - evidence: prediction
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.5
    switch_margin: 2.0
    prior_nats: 3.0
    noise_hold_periods: 0
    score: 0.10274
    distance_m: 0.09434
    angle_deg: 0.84
  - evidence: prediction
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 0.0
    prior_nats: 0.0
    noise_hold_periods: 0
    score: 0.10164
    distance_m: 0.09333
    angle_deg: 0.8316
  - evidence: prediction
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 0.0
    prior_nats: 3.0
    noise_hold_periods: 0
    score: 0.10163
    distance_m: 0.09336
    angle_deg: 0.8275
  - evidence: prediction
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 2.0
    prior_nats: 0.0
    noise_hold_periods: 0
    score: 0.10116
    distance_m: 0.09288
    angle_deg: 0.8276
  - evidence: prediction
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 2.0
    prior_nats: 3.0
    noise_hold_periods: 0
    score: 0.10146
    distance_m: 0.09324
    angle_deg: 0.8217
  - evidence: prediction
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.25
    switch_margin: 0.0
    prior_nats: 0.0
    noise_hold_periods: 0
    score: 0.10335
    distance_m: 0.09499
    angle_deg: 0.8363
  - evidence: prediction
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.25
    switch_margin: 0.0
    prior_nats: 3.0
    noise_hold_periods: 0
    score: 0.10332
    distance_m: 0.09502
    angle_deg: 0.8297
  - evidence: prediction
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.25
    switch_margin: 2.0
    prior_nats: 0.0
    noise_hold_periods: 0
    score: 0.1029
    distance_m: 0.09458
    angle_deg: 0.8324
  - evidence: prediction
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.25
    switch_margin: 2.0
    prior_nats: 3.0
    noise_hold_periods: 0
    score: 0.1036
    distance_m: 0.09536
    angle_deg: 0.8241
  - evidence: prediction
    evidence_horizon: 3
    forgetting: 0.99
    noise_gain_scale: 1.0
    switch_margin: 0.0
    prior_nats: 0.0
    noise_hold_periods: 0
    score: 0.10999
    distance_m: 0.10113
    angle_deg: 0.8858
  - evidence: prediction
    evidence_horizon: 3
    forgetting: 0.99
    noise_gain_scale: 1.0
    switch_margin: 0.0
    prior_nats: 3.0
    noise_hold_periods: 0
    score: 0.10974
    distance_m: 0.10088
    angle_deg: 0.8858
  - evidence: prediction
    evidence_horizon: 3
    forgetting: 0.99
    noise_gain_scale: 1.0
    switch_margin: 2.0
    prior_nats: 0.0
    noise_hold_periods: 0
    score: 0.10972
    distance_m: 0.10087
    angle_deg: 0.8858
  - evidence: prediction
    evidence_horizon: 3
    forgetting: 0.99
    noise_gain_scale: 1.0
    switch_margin: 2.0
    prior_nats: 3.0
    noise_hold_periods: 0
    score: 0.1097
    distance_m: 0.10085
    angle_deg: 0.8853
  - evidence: prediction
    evidence_horizon: 3
    forgetting: 0.99
    noise_gain_scale: 0.7
    switch_margin: 0.0
    prior_nats: 0.0
    noise_hold_periods: 0
    score: 0.10536
    distance_m: 0.09675
    angle_deg: 0.8612
  - evidence: prediction
    evidence_horizon: 3
    forgetting: 0.99
    noise_gain_scale: 0.7
    switch_margin: 0.0
    prior_nats: 3.0
    noise_hold_periods: 0
    score: 0.1051
    distance_m: 0.0965
    angle_deg: 0.8605
  - evidence: prediction
    evidence_horizon: 3
    forgetting: 0.99
    noise_gain_scale: 0.7
    switch_margin: 2.0
    prior_nats: 0.0
    noise_hold_periods: 0
    score: 0.10492
    distance_m: 0.09633
    angle_deg: 0.8594
  - evidence: prediction
    evidence_horizon: 3
    forgetting: 0.99
    noise_gain_scale: 0.7
    switch_margin: 2.0
    prior_nats: 3.0
    noise_hold_periods: 0
    score: 0.10467
    distance_m: 0.09609
    angle_deg: 0.8579
  - evidence: prediction
    evidence_horizon: 3
    forgetting: 0.99
    noise_gain_scale: 0.5
    switch_margin: 0.0
    prior_nats: 0.0
    noise_hold_periods: 0
    score: 0.10391
    distance_m: 0.09541
    angle_deg: 0.8499
  - evidence: prediction
    evidence_horizon: 3
    forgetting: 0.99
    noise_gain_scale: 0.5
    switch_margin: 0.0
    prior_nats: 3.0
    noise_hold_periods: 0
    score: 0.10367
    distance_m: 0.09517
    angle_deg: 0.8492
  - evidence: prediction
    evidence_horizon: 3
    forgetting: 0.99
    noise_gain_scale: 0.5
    switch_margin: 2.0
    prior_nats: 0.0
    noise_hold_periods: 0
    score: 0.10345
    distance_m: 0.09496
    angle_deg: 0.8487
  - evidence: prediction
    evidence_horizon: 3
    forgetting: 0.99
    noise_gain_scale: 0.5
    switch_margin: 2.0
    prior_nats: 3.0
    noise_hold_periods: 0
    score: 0.10315
    distance_m: 0.09467
    angle_deg: 0.8473
  - evidence: prediction
    evidence_horizon: 3
    forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 0.0
    prior_nats: 0.0
    noise_hold_periods: 0
    score: 0.1031
    distance_m: 0.09469
    angle_deg: 0.8404
  - evidence: prediction
    evidence_horizon: 3
    forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 0.0
    prior_nats: 3.0
    noise_hold_periods: 0
    score: 0.10277
    distance_m: 0.09437
    angle_deg: 0.8402
  - evidence: prediction
    evidence_horizon: 3
    forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 2.0
    prior_nats: 0.0
    noise_hold_periods: 0
    score: 0.10283
    distance_m: 0.0944
    angle_deg: 0.8421
  - evidence: prediction
    evidence_horizon: 3
    forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 2.0
    prior_nats: 3.0
    noise_hold_periods: 0
    score: 0.10264
    distance_m: 0.09424
    angle_deg: 0.8397
  - evidence: prediction
    evidence_horizon: 3
    forgetting: 0.99
    noise_gain_scale: 0.25
    switch_margin: 0.0
    prior_nats: 0.0
    noise_hold_periods: 0
    score: 0.10445
    distance_m: 0.09599
    angle_deg: 0.8458
  - evidence: prediction
    evidence_horizon: 3
    forgetting: 0.99
    noise_gain_scale: 0.25
    switch_margin: 0.0
    prior_nats: 3.0
    noise_hold_periods: 0
    score: 0.10408
    distance_m: 0.09562
    angle_deg: 0.846
  - evidence: prediction
    evidence_horizon: 3
    forgetting: 0.99
    noise_gain_scale: 0.25
    switch_margin: 2.0
    prior_nats: 0.0
    noise_hold_periods: 0
    score: 0.10411
    distance_m: 0.09562
    angle_deg: 0.8494
  - evidence: prediction
    evidence_horizon: 3
    forgetting: 0.99
    noise_gain_scale: 0.25
    switch_margin: 2.0
    prior_nats: 3.0
    noise_hold_periods: 0
    score: 0.10398
    distance_m: 0.0955
    angle_deg: 0.8475
  stage2:
  - evidence: prediction
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 2.0
    prior_nats: 0.0
    noise_hold_periods: 5
    score: 0.10075
    distance_m: 0.09254
    angle_deg: 0.8207
  - evidence: prediction
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 2.0
    prior_nats: 0.0
    noise_hold_periods: 10
    score: 0.10051
    distance_m: 0.09228
    angle_deg: 0.823
  - evidence: prediction
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 2.0
    prior_nats: 0.0
    noise_hold_periods: 15
    score: 0.10142
    distance_m: 0.09299
    angle_deg: 0.8431
  - evidence: prediction
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 2.0
    prior_nats: 0.0
    noise_hold_periods: 20
    score: 0.10212
    distance_m: 0.09371
    angle_deg: 0.8401
  stage3:
  - evidence: prediction
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 2.0
    prior_nats: 0.0
    noise_hold_periods: 10
    blend: null
    score: 0.10032
    distance_m: 0.09219
    angle_deg: 0.8128
  - evidence: prediction
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 2.0
    prior_nats: 0.0
    noise_hold_periods: 10
    blend:
      pid_config: configs/pid/tuned.yaml
      window: 50
      min_noise_samples: 2
      min_loss_samples: 10
      noise_low: 0.01
      noise_high: 0.04
      weight_at_noise_high: 0.0
      loss_low: 0.2
      loss_high: 0.45
      weight_at_loss_high: 0.5
    score: 0.09594
    distance_m: 0.08703
    angle_deg: 0.8903
  - evidence: prediction
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 2.0
    prior_nats: 0.0
    noise_hold_periods: 10
    blend:
      pid_config: configs/pid/tuned.yaml
      window: 50
      min_noise_samples: 2
      min_loss_samples: 10
      noise_low: 0.01
      noise_high: 0.04
      weight_at_noise_high: 0.0
      loss_low: 0.2
      loss_high: 0.45
      weight_at_loss_high: 1.0
    score: 0.09679
    distance_m: 0.08802
    angle_deg: 0.8767
  - evidence: prediction
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 2.0
    prior_nats: 0.0
    noise_hold_periods: 10
    blend:
      pid_config: configs/pid/tuned.yaml
      window: 50
      min_noise_samples: 2
      min_loss_samples: 10
      noise_low: 0.01
      noise_high: 0.04
      weight_at_noise_high: 0.5
      loss_low: 0.2
      loss_high: 0.45
      weight_at_loss_high: 0.5
    score: 0.09557
    distance_m: 0.08697
    angle_deg: 0.8593
  - evidence: prediction
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 2.0
    prior_nats: 0.0
    noise_hold_periods: 10
    blend:
      pid_config: configs/pid/tuned.yaml
      window: 50
      min_noise_samples: 2
      min_loss_samples: 10
      noise_low: 0.01
      noise_high: 0.04
      weight_at_noise_high: 0.5
      loss_low: 0.2
      loss_high: 0.45
      weight_at_loss_high: 1.0
    score: 0.09636
    distance_m: 0.088
    angle_deg: 0.8366
  - evidence: prediction
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 2.0
    prior_nats: 0.0
    noise_hold_periods: 10
    blend:
      pid_config: configs/pid/tuned.yaml
      window: 50
      min_noise_samples: 10
      min_loss_samples: 10
      noise_low: 0.01
      noise_high: 0.04
      weight_at_noise_high: 0.0
      loss_low: 0.2
      loss_high: 0.45
      weight_at_loss_high: 0.5
    score: 0.09774
    distance_m: 0.08878
    angle_deg: 0.8962
  - evidence: prediction
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 2.0
    prior_nats: 0.0
    noise_hold_periods: 10
    blend:
      pid_config: configs/pid/tuned.yaml
      window: 50
      min_noise_samples: 10
      min_loss_samples: 10
      noise_low: 0.01
      noise_high: 0.04
      weight_at_noise_high: 0.0
      loss_low: 0.2
      loss_high: 0.45
      weight_at_loss_high: 1.0
    score: 0.09799
    distance_m: 0.08926
    angle_deg: 0.8732
  - evidence: prediction
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 2.0
    prior_nats: 0.0
    noise_hold_periods: 10
    blend:
      pid_config: configs/pid/tuned.yaml
      window: 50
      min_noise_samples: 10
      min_loss_samples: 10
      noise_low: 0.01
      noise_high: 0.04
      weight_at_noise_high: 0.5
      loss_low: 0.2
      loss_high: 0.45
      weight_at_loss_high: 0.5
    score: 0.09673
    distance_m: 0.08803
    angle_deg: 0.8693
  - evidence: prediction
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 2.0
    prior_nats: 0.0
    noise_hold_periods: 10
    blend:
      pid_config: configs/pid/tuned.yaml
      window: 50
      min_noise_samples: 10
      min_loss_samples: 10
      noise_low: 0.01
      noise_high: 0.04
      weight_at_noise_high: 0.5
      loss_low: 0.2
      loss_high: 0.45
      weight_at_loss_high: 1.0
    score: 0.0973
    distance_m: 0.0889
    angle_deg: 0.8401
  - evidence: prediction
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 2.0
    prior_nats: 0.0
    noise_hold_periods: 10
    blend:
      pid_config: configs/pid/tuned.yaml
      window: 100
      min_noise_samples: 2
      min_loss_samples: 10
      noise_low: 0.01
      noise_high: 0.04
      weight_at_noise_high: 0.0
      loss_low: 0.2
      loss_high: 0.45
      weight_at_loss_high: 0.5
    score: 0.09607
    distance_m: 0.08717
    angle_deg: 0.8898
  - evidence: prediction
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 2.0
    prior_nats: 0.0
    noise_hold_periods: 10
    blend:
      pid_config: configs/pid/tuned.yaml
      window: 100
      min_noise_samples: 2
      min_loss_samples: 10
      noise_low: 0.01
      noise_high: 0.04
      weight_at_noise_high: 0.0
      loss_low: 0.2
      loss_high: 0.45
      weight_at_loss_high: 1.0
    score: 0.09672
    distance_m: 0.08794
    angle_deg: 0.8784
  - evidence: prediction
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 2.0
    prior_nats: 0.0
    noise_hold_periods: 10
    blend: &id001
      pid_config: configs/pid/tuned.yaml
      window: 100
      min_noise_samples: 2
      min_loss_samples: 10
      noise_low: 0.01
      noise_high: 0.04
      weight_at_noise_high: 0.5
      loss_low: 0.2
      loss_high: 0.45
      weight_at_loss_high: 0.5
    score: 0.09535
    distance_m: 0.0868
    angle_deg: 0.8552
  - evidence: prediction
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 2.0
    prior_nats: 0.0
    noise_hold_periods: 10
    blend:
      pid_config: configs/pid/tuned.yaml
      window: 100
      min_noise_samples: 2
      min_loss_samples: 10
      noise_low: 0.01
      noise_high: 0.04
      weight_at_noise_high: 0.5
      loss_low: 0.2
      loss_high: 0.45
      weight_at_loss_high: 1.0
    score: 0.09636
    distance_m: 0.08797
    angle_deg: 0.8388
  - evidence: prediction
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 2.0
    prior_nats: 0.0
    noise_hold_periods: 10
    blend:
      pid_config: configs/pid/tuned.yaml
      window: 100
      min_noise_samples: 10
      min_loss_samples: 10
      noise_low: 0.01
      noise_high: 0.04
      weight_at_noise_high: 0.0
      loss_low: 0.2
      loss_high: 0.45
      weight_at_loss_high: 0.5
    score: 0.0975
    distance_m: 0.08857
    angle_deg: 0.8928
  - evidence: prediction
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 2.0
    prior_nats: 0.0
    noise_hold_periods: 10
    blend:
      pid_config: configs/pid/tuned.yaml
      window: 100
      min_noise_samples: 10
      min_loss_samples: 10
      noise_low: 0.01
      noise_high: 0.04
      weight_at_noise_high: 0.0
      loss_low: 0.2
      loss_high: 0.45
      weight_at_loss_high: 1.0
    score: 0.09794
    distance_m: 0.08919
    angle_deg: 0.8745
  - evidence: prediction
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 2.0
    prior_nats: 0.0
    noise_hold_periods: 10
    blend:
      pid_config: configs/pid/tuned.yaml
      window: 100
      min_noise_samples: 10
      min_loss_samples: 10
      noise_low: 0.01
      noise_high: 0.04
      weight_at_noise_high: 0.5
      loss_low: 0.2
      loss_high: 0.45
      weight_at_loss_high: 0.5
    score: 0.0965
    distance_m: 0.08784
    angle_deg: 0.8653
  - evidence: prediction
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 2.0
    prior_nats: 0.0
    noise_hold_periods: 10
    blend:
      pid_config: configs/pid/tuned.yaml
      window: 100
      min_noise_samples: 10
      min_loss_samples: 10
      noise_low: 0.01
      noise_high: 0.04
      weight_at_noise_high: 0.5
      loss_low: 0.2
      loss_high: 0.45
      weight_at_loss_high: 1.0
    score: 0.09707
    distance_m: 0.08867
    angle_deg: 0.8405
  best_stage3:
    evidence: prediction
    evidence_horizon: 2
    forgetting: 0.99
    noise_gain_scale: 0.35
    switch_margin: 2.0
    prior_nats: 0.0
    noise_hold_periods: 10
    blend: *id001
    score: 0.09535
    distance_m: 0.0868
    angle_deg: 0.8552
  git_commit: fbe72775db5ae9878a7cbf575b0643276b798188-dirty
  wall_time_s: 161.0
  command: repro tune observer-adaptive --blend-only
  stage4:
  - forgetting: 0.99
    outage: null
    score: 0.10756
    distance_m: 0.09785
    angle_deg: 0.9707
  - forgetting: 0.99
    outage:
    - 1
    - 5
    - 0.3
    score: 0.11024
    distance_m: 0.10036
    angle_deg: 0.988
  - forgetting: 0.99
    outage:
    - 2
    - 10
    - 0.0
    score: 0.11119
    distance_m: 0.10114
    angle_deg: 1.0053
  - forgetting: 0.97
    outage: null
    score: 0.10123
    distance_m: 0.09202
    angle_deg: 0.9209
  - forgetting: 0.97
    outage:
    - 1
    - 5
    - 0.3
    score: 0.10394
    distance_m: 0.09445
    angle_deg: 0.9488
  - forgetting: 0.97
    outage:
    - 2
    - 10
    - 0.0
    score: 0.10436
    distance_m: 0.09479
    angle_deg: 0.9569
  - forgetting: 0.95
    outage: null
    score: 0.09939
    distance_m: 0.09027
    angle_deg: 0.9122
  - forgetting: 0.95
    outage:
    - 1
    - 5
    - 0.3
    score: 0.10375
    distance_m: 0.09402
    angle_deg: 0.9729
  - forgetting: 0.95
    outage:
    - 2
    - 10
    - 0.0
    score: 0.10318
    distance_m: 0.09362
    angle_deg: 0.9557
  - forgetting: 0.92
    outage: null
    score: 0.09939
    distance_m: 0.09006
    angle_deg: 0.9327
  - forgetting: 0.92
    outage:
    - 1
    - 5
    - 0.3
    score: 0.10089
    distance_m: 0.09139
    angle_deg: 0.9494
  - forgetting: 0.92
    outage:
    - 2
    - 10
    - 0.0
    score: 0.10298
    distance_m: 0.09336
    angle_deg: 0.9622
  - forgetting: 0.9
    outage: null
    score: 0.09884
    distance_m: 0.08952
    angle_deg: 0.9325
  - forgetting: 0.9
    outage:
    - 1
    - 5
    - 0.3
    score: 0.09985
    distance_m: 0.09029
    angle_deg: 0.9556
  - forgetting: 0.9
    outage:
    - 2
    - 10
    - 0.0
    score: 0.10177
    distance_m: 0.09207
    angle_deg: 0.9694
  - forgetting: 0.85
    outage: null
    score: 0.09866
    distance_m: 0.08929
    angle_deg: 0.9366
  - forgetting: 0.85
    outage:
    - 1
    - 5
    - 0.3
    score: 0.10038
    distance_m: 0.09089
    angle_deg: 0.9496
  - forgetting: 0.85
    outage:
    - 2
    - 10
    - 0.0
    score: 0.10269
    distance_m: 0.09295
    angle_deg: 0.9735
  - forgetting: 0.8
    outage: null
    score: 0.0982
    distance_m: 0.08879
    angle_deg: 0.9406
  - forgetting: 0.8
    outage:
    - 1
    - 5
    - 0.3
    score: 0.09986
    distance_m: 0.0902
    angle_deg: 0.9656
  - forgetting: 0.8
    outage:
    - 2
    - 10
    - 0.0
    score: 0.10148
    distance_m: 0.09173
    angle_deg: 0.975
  best_stage4:
    forgetting: 0.8
    outage: null
    score: 0.0982
    distance_m: 0.08879
    angle_deg: 0.9406
  procedure_stage4: 'repro tune observer-adaptive --network-only (0.19.0, issue 39): over the recorded winner, the bank''s
    forgetting [0.99, 0.97, 0.95, 0.92, 0.9, 0.85, 0.8] x the blend''s outage ramp [None, (1, 5, 0.3), (2, 10, 0.0)] (packets
    lost in a row: from 1 at outage_low to weight_at_outage_high at outage_high; None: off), on stage 3''s conditions plus
    a delay step 0.1 -> 0.35 s and 0.35 -> 0.1 s at t = 10 s, bursts (factor 5) at 30 % loss and 0.07 s of jitter, x speeds
    [0.8, 1.5] m/s, tuning seeds [1000, 1001, 1002, 1003, 1004]; the choice: the lowest score'
  git_commit_stage4: 2dbbe600fb7536b66d71655569809720e2cbcb76-dirty
  wall_time_s_stage4: 175.3
  stage5:
  - motion_model: constant_velocity
    forgetting: 0.8
    score: 0.0982
    distance_m: 0.08879
    angle_deg: 0.9406
  - motion_model: constant_velocity
    forgetting: 0.9
    score: 0.09884
    distance_m: 0.08952
    angle_deg: 0.9325
  - motion_model: constant_velocity
    forgetting: 0.95
    score: 0.09939
    distance_m: 0.09027
    angle_deg: 0.9122
  - motion_model: constant_velocity
    forgetting: 0.99
    score: 0.10756
    distance_m: 0.09785
    angle_deg: 0.9707
  - motion_model: coordinated_turn
    forgetting: 0.8
    score: 0.087
    distance_m: 0.07769
    angle_deg: 0.9302
  - motion_model: coordinated_turn
    forgetting: 0.9
    score: 0.0874
    distance_m: 0.07824
    angle_deg: 0.9155
  - motion_model: coordinated_turn
    forgetting: 0.95
    score: 0.08806
    distance_m: 0.07918
    angle_deg: 0.8882
  - motion_model: coordinated_turn
    forgetting: 0.99
    score: 0.09908
    distance_m: 0.08959
    angle_deg: 0.9494
  best_stage5:
    motion_model: coordinated_turn
    forgetting: 0.8
    score: 0.087
    distance_m: 0.07769
    angle_deg: 0.9302
  procedure_stage5: 'repro tune observer-adaptive --motion-only (0.21.0, issue 39): over the recorded stage-4 winner, the
    filters'' motion model [''constant_velocity'', ''coordinated_turn''] x the bank''s forgetting [0.8, 0.9, 0.95, 0.99],
    on stage 4''s conditions, x speeds [0.8, 1.5] m/s, tuning seeds [1000, 1001, 1002, 1003, 1004]; the choice: the lowest
    score'
  git_commit_stage5: 0cb9c9ae2d47cd3b65cb307eb82dbf7842d55e65
  wall_time_s_stage5: 138.9
  stage6:
  - hold_slot_until_packets: 0
    score: 0.087
    distance_m: 0.07769
    angle_deg: 0.9302
  - hold_slot_until_packets: 2
    score: 0.08693
    distance_m: 0.07764
    angle_deg: 0.9287
  - hold_slot_until_packets: 3
    score: 0.08693
    distance_m: 0.07765
    angle_deg: 0.9287
  - hold_slot_until_packets: 5
    score: 0.08696
    distance_m: 0.07765
    angle_deg: 0.9316
  best_stage6:
    hold_slot_until_packets: 2
    score: 0.08693
    distance_m: 0.07764
    angle_deg: 0.9287
  procedure_stage6: 'repro tune observer-adaptive --startup-only (0.24.0, issue 39): over the recorded stage-5 winner, the
    blend''s start-up hold [0, 2, 3, 5] (until that many packets have arrived, a lost packet''s raw PID holds the last measured
    slot seen from the odometry pose instead of repeating the last error; 0: off), on stage 4''s conditions, x speeds [0.8,
    1.5] m/s, tuning seeds [1000, 1001, 1002, 1003, 1004]; the choice: the lowest score'
  git_commit_stage6: b829154a326fb9c7560457832a0fb1cd552f129b-dirty
  wall_time_s_stage6: 59.9
bank:
  delay_s:
    low: 0.0
    high: 0.5
  noise_m:
    low: 0.005
    high: 0.05
  noise_levels: 3
  forgetting: 0.8
  noise_gain_scale: 0.35
  switch_margin: 2.0
  prior_nats: 0.0
  noise_window: 0
  noise_min_samples: 10
  evidence: prediction
  evidence_horizon: 2
  noise_hold_periods: 10
  blend:
    pid_config: configs/pid/tuned.yaml
    window: 100
    min_noise_samples: 2
    min_loss_samples: 10
    noise_low: 0.01
    noise_high: 0.04
    weight_at_noise_high: 0.5
    loss_low: 0.2
    loss_high: 0.45
    weight_at_loss_high: 0.5
    hold_slot_until_packets: 2
  motion_model: coordinated_turn
