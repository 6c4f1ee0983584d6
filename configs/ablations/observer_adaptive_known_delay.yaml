# Diagnosis only (issue 26, 0.17.0), not a fair controller: configs/pid/observer_adaptive.yaml with its bank collapsed
# to the nominal delay (0.1 s), its sigma hypotheses kept -- the base a robot that knew its delay would run. Read it at
# the conditions whose delay is the nominal one: `repro eval validate --controller pid_observer_adaptive
# --classical-config configs/ablations/observer_adaptive_known_delay.yaml --episodes 20`.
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
bank:
  delay_s:  # every whole control period in the interval: 0.1 s only (an interval needs low < high)
    low: 0.1
    high: 0.14
  noise_m:
    low: 0.005
    high: 0.05
  noise_levels: 3
  forgetting: 0.99
  noise_gain_scale: 0.35
  switch_margin: 2.0
  prior_nats: 0.0
  noise_window: 0
  noise_min_samples: 10
  evidence: prediction
  evidence_horizon: 2
  noise_hold_periods: 10
