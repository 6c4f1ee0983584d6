# A reference, not a paper controller: pid_observer (repro/control/observer.py), a PID on the
# delay-compensated error plus the Kalman-estimated slot velocity as feedforward.
# Written by `repro tune observer`; the procedure and the whole grid are under `tuning`.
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
  procedure: 'repro tune observer (repro/experiments/tune_observer.py): grid kp x accel_psd, ki 0.5, speeds [0.8, 1.5] m/s,
    tuning seeds [1000, 1001, 1002, 1003, 1004] (no evaluation uses them), score = mean distance error + 0.01 m/deg x mean
    heading error'
  best:
    kp: 3.0
    accel_psd: 0.1
    score: 0.05512
    distance_m: 0.05029
    angle_deg: 0.4822
  grid:
  - kp: 1.0
    accel_psd: 0.03
    score: 0.07411
    distance_m: 0.0653
    angle_deg: 0.881
  - kp: 1.0
    accel_psd: 0.1
    score: 0.07154
    distance_m: 0.06298
    angle_deg: 0.856
  - kp: 1.0
    accel_psd: 0.3
    score: 0.07105
    distance_m: 0.06263
    angle_deg: 0.843
  - kp: 1.0
    accel_psd: 1.0
    score: 0.07185
    distance_m: 0.06347
    angle_deg: 0.8382
  - kp: 1.0
    accel_psd: 3.0
    score: 0.07363
    distance_m: 0.06525
    angle_deg: 0.8381
  - kp: 2.0
    accel_psd: 0.03
    score: 0.05695
    distance_m: 0.05114
    angle_deg: 0.5816
  - kp: 2.0
    accel_psd: 0.1
    score: 0.05568
    distance_m: 0.04998
    angle_deg: 0.5705
  - kp: 2.0
    accel_psd: 0.3
    score: 0.05595
    distance_m: 0.05028
    angle_deg: 0.5671
  - kp: 2.0
    accel_psd: 1.0
    score: 0.05717
    distance_m: 0.0515
    angle_deg: 0.567
  - kp: 2.0
    accel_psd: 3.0
    score: 0.05896
    distance_m: 0.05328
    angle_deg: 0.5684
  - kp: 3.0
    accel_psd: 0.03
    score: 0.05534
    distance_m: 0.0505
    angle_deg: 0.4842
  - kp: 3.0
    accel_psd: 0.1
    score: 0.05512
    distance_m: 0.05029
    angle_deg: 0.4822
  - kp: 3.0
    accel_psd: 0.3
    score: 0.05582
    distance_m: 0.05098
    angle_deg: 0.4837
  - kp: 3.0
    accel_psd: 1.0
    score: 0.05769
    distance_m: 0.05282
    angle_deg: 0.4868
  - kp: 3.0
    accel_psd: 3.0
    score: 0.05977
    distance_m: 0.05488
    angle_deg: 0.4892
  - kp: 4.0
    accel_psd: 0.03
    score: 0.05892
    distance_m: 0.05435
    angle_deg: 0.4575
  - kp: 4.0
    accel_psd: 0.1
    score: 0.0591
    distance_m: 0.0545
    angle_deg: 0.4602
  - kp: 4.0
    accel_psd: 0.3
    score: 0.06093
    distance_m: 0.05629
    angle_deg: 0.4647
  - kp: 4.0
    accel_psd: 1.0
    score: 0.06383
    distance_m: 0.05911
    angle_deg: 0.4712
  - kp: 4.0
    accel_psd: 3.0
    score: 0.06581
    distance_m: 0.06106
    angle_deg: 0.4753
  git_commit: 2cff31549dd233e1dbf31afead2400e715c8e80f-dirty
  wall_time_s: 43.1
  command: repro tune observer
