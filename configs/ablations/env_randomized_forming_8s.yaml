# Issue 40 attempt: configs/env_randomized_forming.yaml with 8 s episodes (the only change).
# configs/env_randomized.yaml with the start offsets widened to cover Fig. 7's poor initial positions (issue 40):
# the followers of the V start up to 1.4 m and 40 deg from their slots; here each axis draws up to 1.2 m (1.7 m on the
# diagonal, inside the 1.5 m per-axis bound that ends a training episode) and 0.7 rad. Everything else is unchanged.
# The leader-follower task across conditions (issue 17): configs/env.yaml plus a `randomize:` block.
# Per episode and per pair in the K-pair scene each quantity below is drawn uniformly from its
# interval (repro.sim.condition.draw_condition), seeded by the episode's seed, exposed in
# info["condition"] and read by the privileged critic only; the deployed actor reads Eq. (9).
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
  episode_s: 8.0             # the attempt: 8 s episodes, 2.5 x the forming starts per env step (20 s in env_randomized_forming)
  terminate_on_bounds: true
  desired_distance: 2.0       # replaced per episode by randomize.distance_m
  desired_bearing_deg: {low: -45.0, high: 45.0}  # replaced per episode by randomize.bearing_deg
  desired_heading_deg: 0.0
  init_offset_xy: 1.2           # issue 40: Fig. 7's start errors (up to 1.4 m, 40 deg) inside the draw (0.5 in env_randomized)
  init_offset_theta: 0.7        # rad (0.3 in env_randomized)
randomize:
  delay_s: {low: 0.0, high: 0.5}          # 0..5 control periods, each equally likely
  packet_loss: {low: 0.0, high: 0.5}
  noise_m: {low: 0.0, high: 0.05}         # position sigma [m]; the angle's sigma [rad] takes the same number
  leader_max_speed: {low: 0.2, high: 1.5} # [m/s]
  bearing_deg: {low: -90.0, high: 90.0}
  distance_m: {low: 1.0, high: 2.5}
  mass_scale: {low: 0.7, high: 1.3}       # follower base-link mass (SAPIEN set_mass between episodes)
  accel_limit_scale: {low: 0.7, high: 1.3} # follower drive force limit (PhysX drive property)
