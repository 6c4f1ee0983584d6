# Diagnosis (issue 39, 0.26.0): configs/env_randomized.yaml with one change, the delay: every draw has none
# (delay_s in [0, 0.04] s rounds to 0 control periods; repro.sim.condition.draw_condition). The nominal figures are
# the same, so the pinned base is built as for the shipped residual. It asks whether a residual on the shipped base
# gains over it with no delay when it is trained there (configs/ablations/rsac_residual_delay0.yaml).
robot: ../robot.yaml
world: ../world.yaml
sensing:                      # the nominal values: what a controller built from this file assumes
  position_noise_std: 0.005
  angle_noise_std: 0.005
  delay_s: 0.1
leader:
  modes: [straight, lateral, diagonal, rotational, mixed]
  speed_min: 0.1
  speed_max: 1.5
  eval_speed_min_fraction: 0.5  # an episode of top speed V draws its leader speeds in [0.5 V, V]
  yaw_rate_per_speed: 0.5
  diagonal_angle_deg: {low: 30.0, high: 60.0}
  mixed_segment_s: 5.0
task:
  bound_x: 1.5
  bound_y: 1.5
  bound_theta: 1.5707963
  reward_offset: 1.0
  episode_s: 20.0
  terminate_on_bounds: true
  desired_distance: 2.0       # replaced per episode by randomize.distance_m
  desired_bearing_deg: {low: -45.0, high: 45.0}  # replaced per episode by randomize.bearing_deg
  desired_heading_deg: 0.0
  init_offset_xy: 0.5
  init_offset_theta: 0.3
randomize:
  delay_s: {low: 0.0, high: 0.04}        # the one change: 0 control periods in every draw (0..5 in the shipped file)
  packet_loss: {low: 0.0, high: 0.5}
  noise_m: {low: 0.0, high: 0.05}         # position sigma [m]; the angle's sigma [rad] takes the same number
  leader_max_speed: {low: 0.2, high: 1.5} # [m/s]
  bearing_deg: {low: -90.0, high: 90.0}
  distance_m: {low: 1.0, high: 2.5}
  mass_scale: {low: 0.7, high: 1.3}       # follower base-link mass (SAPIEN set_mass between episodes)
  accel_limit_scale: {low: 0.7, high: 1.3} # follower drive force limit (PhysX drive property)
