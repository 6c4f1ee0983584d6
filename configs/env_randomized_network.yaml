# configs/env_randomized.yaml with a per-episode link schedule (issue 39 item 5): besides its draws, each episode draws
# a latency jitter (std) up to 0.1 s, a loss-burst factor up to 10 (the loss is the drawn packet_loss on average), and
# one step of the delay, up or down, to anywhere in 0-0.5 s at a time in 2-18 s. For the residual retrained on a
# changing world (configs/ablations/rsac_residual_network.yaml); not trained yet.
robot: robot.yaml
world: world.yaml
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
  delay_s: {low: 0.0, high: 0.5}          # 0..5 control periods, each equally likely
  packet_loss: {low: 0.0, high: 0.5}
  noise_m: {low: 0.0, high: 0.05}         # position sigma [m]; the angle's sigma [rad] takes the same number
  leader_max_speed: {low: 0.2, high: 1.5} # [m/s]
  bearing_deg: {low: -90.0, high: 90.0}
  distance_m: {low: 1.0, high: 2.5}
  mass_scale: {low: 0.7, high: 1.3}       # follower base-link mass (SAPIEN set_mass between episodes)
  accel_limit_scale: {low: 0.7, high: 1.3} # follower drive force limit (PhysX drive property)
  link:
    jitter_s: {low: 0.0, high: 0.1}
    burst_len: {low: 1.0, high: 10.0}
    delay_step_to_s: {low: 0.0, high: 0.5}
    delay_step_at_s: {low: 2.0, high: 18.0}
