# A reference, not a paper controller: pid_observer_adaptive (repro/control/adaptive_observer.py), the
# observer-PID over a bank of (delay, sensor sigma) hypotheses, weighted by innovation likelihood (MMAE).
# Built from the nominal config plus the ranges under `bank` (the training ranges of
# configs/env_randomized.yaml); never told the run's condition. The PID gains and filter densities are
# pid_observer's (configs/pid/observer.yaml); `repro tune observer-adaptive` tunes the bank's forgetting.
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
  delay_s: {low: 0.0, high: 0.5}
  noise_m: {low: 0.005, high: 0.05}
  noise_levels: 3
  forgetting: 0.98
