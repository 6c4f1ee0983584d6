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
    score: 0.0255
    distance_m: 0.0255
    last_over_first_mean: 0.8469
    lost: 0
  grid:
  - predecessor_kp: 0.5
    leader_kp: 0.0
    leader_ki: 0.0
    score: 0.07275
    distance_m: 0.061
    last_over_first_mean: 1.1175
    lost: 0
  - predecessor_kp: 0.5
    leader_kp: 0.0
    leader_ki: 0.05
    score: 0.06352
    distance_m: 0.06352
    last_over_first_mean: 0.7208
    lost: 0
  - predecessor_kp: 0.5
    leader_kp: 0.1
    leader_ki: 0.0
    score: 0.03104
    distance_m: 0.03104
    last_over_first_mean: 0.6072
    lost: 0
  - predecessor_kp: 0.5
    leader_kp: 0.1
    leader_ki: 0.05
    score: 0.04225
    distance_m: 0.04225
    last_over_first_mean: 0.7076
    lost: 0
  - predecessor_kp: 0.5
    leader_kp: 0.3
    leader_ki: 0.0
    score: 0.0255
    distance_m: 0.0255
    last_over_first_mean: 0.8469
    lost: 0
  - predecessor_kp: 0.5
    leader_kp: 0.3
    leader_ki: 0.05
    score: 0.035
    distance_m: 0.035
    last_over_first_mean: 0.8069
    lost: 0
  - predecessor_kp: 0.5
    leader_kp: 1.0
    leader_ki: 0.0
    score: 0.13247
    distance_m: 0.02931
    last_over_first_mean: 2.0316
    lost: 0
  - predecessor_kp: 0.5
    leader_kp: 1.0
    leader_ki: 0.05
    score: 0.09034
    distance_m: 0.03286
    last_over_first_mean: 1.5748
    lost: 0
  - predecessor_kp: 1.0
    leader_kp: 0.0
    leader_ki: 0.0
    score: 0.12366
    distance_m: 0.04387
    last_over_first_mean: 1.7979
    lost: 0
  - predecessor_kp: 1.0
    leader_kp: 0.0
    leader_ki: 0.05
    score: 0.11805
    distance_m: 0.05065
    last_over_first_mean: 1.674
    lost: 0
  - predecessor_kp: 1.0
    leader_kp: 0.1
    leader_ki: 0.0
    score: 0.02723
    distance_m: 0.02723
    last_over_first_mean: 0.8653
    lost: 0
  - predecessor_kp: 1.0
    leader_kp: 0.1
    leader_ki: 0.05
    score: 0.03189
    distance_m: 0.03189
    last_over_first_mean: 0.8176
    lost: 0
  - predecessor_kp: 1.0
    leader_kp: 0.3
    leader_ki: 0.0
    score: 0.02607
    distance_m: 0.02243
    last_over_first_mean: 1.0364
    lost: 0
  - predecessor_kp: 1.0
    leader_kp: 0.3
    leader_ki: 0.05
    score: 0.026
    distance_m: 0.026
    last_over_first_mean: 0.9045
    lost: 0
  - predecessor_kp: 1.0
    leader_kp: 1.0
    leader_ki: 0.0
    score: 0.15793
    distance_m: 0.02939
    last_over_first_mean: 2.2854
    lost: 0
  - predecessor_kp: 1.0
    leader_kp: 1.0
    leader_ki: 0.05
    score: 0.11799
    distance_m: 0.03085
    last_over_first_mean: 1.8714
    lost: 0
  - predecessor_kp: 2.0
    leader_kp: 0.0
    leader_ki: 0.0
    score: 0.25682
    distance_m: 0.04973
    last_over_first_mean: 3.0709
    lost: 0
  - predecessor_kp: 2.0
    leader_kp: 0.0
    leader_ki: 0.05
    score: 0.26844
    distance_m: 0.0568
    last_over_first_mean: 3.1164
    lost: 0
  - predecessor_kp: 2.0
    leader_kp: 0.1
    leader_ki: 0.0
    score: 0.16303
    distance_m: 0.04079
    last_over_first_mean: 2.2225
    lost: 0
  - predecessor_kp: 2.0
    leader_kp: 0.1
    leader_ki: 0.05
    score: 0.16414
    distance_m: 0.04504
    last_over_first_mean: 2.191
    lost: 0
  - predecessor_kp: 2.0
    leader_kp: 0.3
    leader_ki: 0.0
    score: 0.12345
    distance_m: 0.03484
    last_over_first_mean: 1.8861
    lost: 0
  - predecessor_kp: 2.0
    leader_kp: 0.3
    leader_ki: 0.05
    score: 0.11505
    distance_m: 0.0368
    last_over_first_mean: 1.7825
    lost: 0
  - predecessor_kp: 2.0
    leader_kp: 1.0
    leader_ki: 0.0
    score: 0.21313
    distance_m: 0.03971
    last_over_first_mean: 2.7342
    lost: 0
  - predecessor_kp: 2.0
    leader_kp: 1.0
    leader_ki: 0.05
    score: 0.20144
    distance_m: 0.04029
    last_over_first_mean: 2.6115
    lost: 0
  git_commit: 52d30a455675f9ca8a3309c72fe6879010ba2dbd-dirty
  wall_time_s: 95.5
  command: repro tune string
