# A reference, not a paper controller: pid_observer_string, the observer PID (repro/control/observer.py)
# re-tuned for long columns under the paper's predecessor topology: no integral, partial feedforward.
# Written by `repro tune string`; the procedure and the whole grid are under `tuning`.
x:
  kp: 0.5
  ki: 0.0
  kd: 0.0
y:
  kp: 0.5
  ki: 0.0
  kd: 0.0
z:
  kp: 0.5
  ki: 0.0
  kd: 0.0
observer:
  accel_psd: 0.1
  yaw_accel_psd: 0.1
  feedforward: 0.8
tuning:
  procedure: 'repro tune string (repro/experiments/strings.py): grid {''kp'': (0.5, 1.0, 2.0), ''feedforward'': (0.5, 0.8,
    1.0)} on column-20, tuning seeds [1000, 1001] (no evaluation uses them), score = column mean distance error + 1.0 m per
    lost follower + 0.1 m per unit of last/first mean ratio above 1'
  best:
    kp: 0.5
    feedforward: 0.8
    score: 0.2597
    distance_m: 0.2597
    last_over_first_mean: 0.9933
    lost: 0
  grid:
  - kp: 0.5
    feedforward: 0.5
    score: 0.48452
    distance_m: 0.48452
    last_over_first_mean: 0.6489
    lost: 0
  - kp: 0.5
    feedforward: 0.8
    score: 0.2597
    distance_m: 0.2597
    last_over_first_mean: 0.9933
    lost: 0
  - kp: 0.5
    feedforward: 1.0
    score: 0.8516
    distance_m: 0.23623
    last_over_first_mean: 7.1537
    lost: 0
  - kp: 1.0
    feedforward: 0.5
    score: 0.2798
    distance_m: 0.2798
    last_over_first_mean: 0.8857
    lost: 0
  - kp: 1.0
    feedforward: 0.8
    score: 0.28772
    distance_m: 0.18581
    last_over_first_mean: 2.0191
    lost: 0
  - kp: 1.0
    feedforward: 1.0
    score: 13.71493
    distance_m: 0.4517
    last_over_first_mean: 23.6323
    lost: 11
  - kp: 2.0
    feedforward: 0.5
    score: 4.32441
    distance_m: 0.20547
    last_over_first_mean: 2.1894
    lost: 4
  - kp: 2.0
    feedforward: 0.8
    score: 18.10666
    distance_m: 0.57728
    last_over_first_mean: 16.2938
    lost: 16
  - kp: 2.0
    feedforward: 1.0
    score: 30.69425
    distance_m: 0.78136
    last_over_first_mean: 50.1289
    lost: 25
  git_commit: 5b528df14351d1b3962f758b93b7f65f44ee45c1-dirty
  wall_time_s: 48.8
  command: repro tune string
