# The mecanum platform (urdf/mecanum.urdf). The paper gives no robot data (SPEC section 8);
# these are the figures of a typical 20 kg indoor mecanum AGV.
urdf: urdf/mecanum.urdf
wheel_radius: 0.076        # m, a 152 mm mecanum wheel
half_length: 0.20          # m, wheel centre to chassis centre along x (lx)
half_width: 0.23           # m, wheel centre to chassis centre along y (ly)
max_wheel_speed: 40.0      # rad/s motor limit (~380 rpm): 3.0 m/s straight-line top speed
max_linear_accel: 3.0      # m/s^2: drive force limit = robot mass x this
max_angular_accel: 6.0     # rad/s^2: yaw torque limit = yaw inertia x this
drive_time_constant: 0.05  # s: velocity-drive damping = mass / this (first-order lag)
# Follower command limits, the range of Eq. (10). They exceed the leader's 1.5 m/s so a
# follower can catch up (SPEC section 8).
vx: {low: -2.0, high: 2.0}     # m/s
vy: {low: -2.0, high: 2.0}     # m/s
wz: {low: -1.5, high: 1.5}     # rad/s
