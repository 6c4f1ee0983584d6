# Diagnosis (issue 18): the nominal env without angle noise -- is the leader-predecessor reference's slight growth
# down a 50-robot column the root's heading noise times the lever arm? One change: angle_noise_std 0 (was 0.005).
# The leader-follower task. Every value the paper leaves open (SPEC section 8) has its reason.
robot: ../robot.yaml
world: ../world.yaml
sensing:
  position_noise_std: 0.005   # m, 1 sigma: inside the paper's <= 0.01 m positioning error (4.4)
  angle_noise_std: 0.0          # rad: the one change (was 0.005)
  delay_s: 0.1                # s: the paper's <= 0.1 s communication delay, one control period
leader:
  modes: [straight, lateral, diagonal, rotational, mixed]   # paper 3.1
  speed_min: 0.1              # m/s, training draw lower limit
  speed_max: 1.5              # m/s, training draw upper limit = the paper's highest test speed
  eval_speed_min_fraction: 0.5  # with --max-speed V, speeds are drawn in [0.5 V, V]
  yaw_rate_per_speed: 0.5     # rad/s per m/s: rotational mode; a slot 2 m away then moves at the drawn speed
  diagonal_angle_deg: {low: 30.0, high: 60.0}
  mixed_segment_s: 5.0        # mixed mode re-draws a primitive mode every 5 s
task:
  bound_x: 1.5                # m, half-width of the x bound of Eq. (9)/(12) about x_e
  bound_y: 1.5                # m: wide enough for the PID's lag at 1.5 m/s, tight enough for a usable reward
  bound_theta: 1.5707963      # rad (90 deg)
  reward_offset: 1.0          # A of Eq. (11): rewards lie in [0, 1], so terminating is never attractive
  episode_s: 20.0             # s, 200 control steps
  terminate_on_bounds: true   # training; evaluations run whole episodes
  desired_distance: 2.0       # m, r = 2 m as in Fig. 7
  desired_bearing_deg: {low: -45.0, high: 45.0}  # training draws the slot bearing so one policy serves any shape
  desired_heading_deg: 0.0    # theta* = 0 as in Fig. 7
  init_offset_xy: 0.5         # m, follower start offset from its slot, per axis
  init_offset_theta: 0.3      # rad
