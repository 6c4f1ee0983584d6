# Fig. 7: V shape, 5 robots. R1 leads R2 and R3; R2 leads R4; R3 leads R5.
# r = 2 m and theta = 0 for every edge (paper). The paper gives no bearing: we place each
# follower 30 deg off the leader's rear axis, so the leader appears at bearing -30 deg (R2, R4:
# leader ahead-right, follower on the left wing) or +30 deg (R3, R5) in the follower frame.
name: v-shape
robots: [R1, R2, R3, R4, R5]
edges:
  - {leader: R1, follower: R2, distance: 2.0, bearing_deg: -30.0, heading_deg: 0.0}
  - {leader: R1, follower: R3, distance: 2.0, bearing_deg: 30.0, heading_deg: 0.0}
  - {leader: R2, follower: R4, distance: 2.0, bearing_deg: -30.0, heading_deg: 0.0}
  - {leader: R3, follower: R5, distance: 2.0, bearing_deg: 30.0, heading_deg: 0.0}
# "Poor initial positions": the followers start bunched in a rough line behind the leader,
# with wrong headings, up to ~1.4 m and 40 deg from their slots.
initial_poses:
  R1: {x: 0.0, y: 0.0, theta_deg: 0.0}
  R2: {x: -1.0, y: 0.2, theta_deg: 25.0}
  R3: {x: -1.4, y: -0.4, theta_deg: -30.0}
  R4: {x: -2.6, y: 1.2, theta_deg: 40.0}
  R5: {x: -3.0, y: -1.0, theta_deg: -20.0}
# The leader's path (paper: not given): straight at 0.5 m/s for 8 s, then a gentle left arc.
leader_path:
  - {duration_s: 8.0, vx: 0.5, vy: 0.0, wz: 0.0}
  - {duration_s: 7.0, vx: 0.5, vy: 0.0, wz: 0.15}
duration_s: 15.0
