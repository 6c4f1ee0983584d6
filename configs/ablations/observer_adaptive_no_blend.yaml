# Diagnosis only (issue 26, 0.18.0): configs/pid/observer_adaptive.yaml without its blend toward the raw PID
# (bank.blend), i.e. the base as shipped up to 0.17.0 -- the same gains, filter and bank settings. The reference of the
# blend's diagnosis: `repro eval validate --controller pid_observer_adaptive --classical-config
# configs/ablations/observer_adaptive_no_blend.yaml --episodes 20`.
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
  delay_s:
    low: 0.0
    high: 0.5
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
