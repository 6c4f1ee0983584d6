# A reference, not a paper controller: pid_observer_adaptive (repro/control/adaptive_observer.py), the
# observer-PID over a bank of (delay, sensor sigma) hypotheses weighted by innovation likelihood (MMAE).
# Built from the nominal config plus the ranges under `bank` (the training ranges of
# configs/env_randomized.yaml); never told the run's condition. Gains and filter densities are
# pid_observer's; the forgetting is tuned by `repro tune observer-adaptive` (grid under `tuning`).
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
  procedure: 'repro tune observer-adaptive (repro/experiments/tune_observer.py): grid over the bank''s forgetting, gains and
    densities from pid_observer; delays [0.0, 0.1, 0.2, 0.3, 0.4, 0.5] s x speeds [0.8, 1.5] m/s, tuning seeds [1000, 1001,
    1002, 1003, 1004] (no evaluation uses them), score = mean distance error + 0.01 m/deg x mean heading error'
  best:
    forgetting: 0.99
    score: 0.12134
    distance_m: 0.11348
    angle_deg: 0.7868
  grid:
  - forgetting: 0.9
    score: 0.12479
    distance_m: 0.11643
    angle_deg: 0.8364
  - forgetting: 0.95
    score: 0.12395
    distance_m: 0.1158
    angle_deg: 0.8152
  - forgetting: 0.98
    score: 0.12279
    distance_m: 0.11487
    angle_deg: 0.7916
  - forgetting: 0.99
    score: 0.12134
    distance_m: 0.11348
    angle_deg: 0.7868
  - forgetting: 1.0
    score: 0.12142
    distance_m: 0.11351
    angle_deg: 0.7902
  git_commit: fb87bb954404a854ad6dcd4cb5da6a8421835fdb
  wall_time_s: 214.1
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
