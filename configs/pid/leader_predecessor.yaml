# A reference, not a paper controller: pid_leader_predecessor (repro/control/string_pid.py), for the
# leader_predecessor topology: own-leader and root-slot feedback, the root's broadcast twist fed forward.
# Written by `repro tune string`; the procedure and the whole grid are under `tuning`.
predecessor_kp:
  x: 0.5
  y: 0.5
  z: 0.5
leader_kp:
  x: 0.3
  y: 0.3
  z: 0.3
leader_ki:
  x: 0.0
  y: 0.0
  z: 0.0
feedforward: 1.0
tuning:
  procedure: 'repro tune string (repro/experiments/strings.py): grid {''predecessor_kp'': (0.5, 1.0, 2.0), ''leader_kp'':
    (0.0, 0.1, 0.3, 1.0), ''leader_ki'': (0.0, 0.05)} on column-20-lp, tuning seeds [1000, 1001] (no evaluation uses them),
    score = column mean distance error + 1.0 m per lost follower + 0.1 m per unit of last/first mean ratio above 1'
  best:
    predecessor_kp: 0.5
    leader_kp: 0.3
    leader_ki: 0.0
    score: 0.02525
    distance_m: 0.02525
    last_over_first_mean: 0.8709
    lost: 0
  grid:
  - predecessor_kp: 0.5
    leader_kp: 0.0
    leader_ki: 0.0
    score: 0.07474
    distance_m: 0.06147
    last_over_first_mean: 1.1328
    lost: 0
  - predecessor_kp: 0.5
    leader_kp: 0.0
    leader_ki: 0.05
    score: 0.06241
    distance_m: 0.06241
    last_over_first_mean: 0.7088
    lost: 0
  - predecessor_kp: 0.5
    leader_kp: 0.1
    leader_ki: 0.0
    score: 0.03086
    distance_m: 0.03086
    last_over_first_mean: 0.6219
    lost: 0
  - predecessor_kp: 0.5
    leader_kp: 0.1
    leader_ki: 0.05
    score: 0.04106
    distance_m: 0.04106
    last_over_first_mean: 0.6771
    lost: 0
  - predecessor_kp: 0.5
    leader_kp: 0.3
    leader_ki: 0.0
    score: 0.02525
    distance_m: 0.02525
    last_over_first_mean: 0.8709
    lost: 0
  - predecessor_kp: 0.5
    leader_kp: 0.3
    leader_ki: 0.05
    score: 0.03378
    distance_m: 0.03378
    last_over_first_mean: 0.788
    lost: 0
  - predecessor_kp: 0.5
    leader_kp: 1.0
    leader_ki: 0.0
    score: 0.14143
    distance_m: 0.02864
    last_over_first_mean: 2.128
    lost: 0
  - predecessor_kp: 0.5
    leader_kp: 1.0
    leader_ki: 0.05
    score: 0.09814
    distance_m: 0.03169
    last_over_first_mean: 1.6644
    lost: 0
  - predecessor_kp: 1.0
    leader_kp: 0.0
    leader_ki: 0.0
    score: 0.11226
    distance_m: 0.04299
    last_over_first_mean: 1.6927
    lost: 0
  - predecessor_kp: 1.0
    leader_kp: 0.0
    leader_ki: 0.05
    score: 0.11434
    distance_m: 0.05026
    last_over_first_mean: 1.6408
    lost: 0
  - predecessor_kp: 1.0
    leader_kp: 0.1
    leader_ki: 0.0
    score: 0.0269
    distance_m: 0.0269
    last_over_first_mean: 0.8664
    lost: 0
  - predecessor_kp: 1.0
    leader_kp: 0.1
    leader_ki: 0.05
    score: 0.03164
    distance_m: 0.03164
    last_over_first_mean: 0.8382
    lost: 0
  - predecessor_kp: 1.0
    leader_kp: 0.3
    leader_ki: 0.0
    score: 0.02799
    distance_m: 0.02241
    last_over_first_mean: 1.0557
    lost: 0
  - predecessor_kp: 1.0
    leader_kp: 0.3
    leader_ki: 0.05
    score: 0.02554
    distance_m: 0.02554
    last_over_first_mean: 0.9381
    lost: 0
  - predecessor_kp: 1.0
    leader_kp: 1.0
    leader_ki: 0.0
    score: 0.17078
    distance_m: 0.02912
    last_over_first_mean: 2.4166
    lost: 0
  - predecessor_kp: 1.0
    leader_kp: 1.0
    leader_ki: 0.05
    score: 0.13269
    distance_m: 0.03032
    last_over_first_mean: 2.0237
    lost: 0
  - predecessor_kp: 2.0
    leader_kp: 0.0
    leader_ki: 0.0
    score: 0.25302
    distance_m: 0.04914
    last_over_first_mean: 3.0388
    lost: 0
  - predecessor_kp: 2.0
    leader_kp: 0.0
    leader_ki: 0.05
    score: 0.27227
    distance_m: 0.05602
    last_over_first_mean: 3.1625
    lost: 0
  - predecessor_kp: 2.0
    leader_kp: 0.1
    leader_ki: 0.0
    score: 0.15559
    distance_m: 0.04041
    last_over_first_mean: 2.1518
    lost: 0
  - predecessor_kp: 2.0
    leader_kp: 0.1
    leader_ki: 0.05
    score: 0.16148
    distance_m: 0.04448
    last_over_first_mean: 2.17
    lost: 0
  - predecessor_kp: 2.0
    leader_kp: 0.3
    leader_ki: 0.0
    score: 0.10951
    distance_m: 0.0343
    last_over_first_mean: 1.7521
    lost: 0
  - predecessor_kp: 2.0
    leader_kp: 0.3
    leader_ki: 0.05
    score: 0.10538
    distance_m: 0.03626
    last_over_first_mean: 1.6912
    lost: 0
  - predecessor_kp: 2.0
    leader_kp: 1.0
    leader_ki: 0.0
    score: 0.21204
    distance_m: 0.03917
    last_over_first_mean: 2.7287
    lost: 0
  - predecessor_kp: 2.0
    leader_kp: 1.0
    leader_ki: 0.05
    score: 0.20509
    distance_m: 0.03973
    last_over_first_mean: 2.6536
    lost: 0
  git_commit: 5b528df14351d1b3962f758b93b7f65f44ee45c1-dirty
  wall_time_s: 94.5
  command: repro tune string
