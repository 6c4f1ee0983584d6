# Ladder rung (b) = (a) + the robot's acceleration limits (3 m/s^2, 6 rad/s^2, configs/robot.yaml).
robot: ../robot.yaml
world: ../world.yaml
sensing: {position_noise_std: 0.0, angle_noise_std: 0.0, delay_s: 0.0}
leader: {modes: [straight]}
