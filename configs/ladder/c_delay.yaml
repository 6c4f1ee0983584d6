# Ladder rung (c) = (b) + the 0.1 s communication delay.
robot: ../robot.yaml
world: ../world.yaml
sensing: {position_noise_std: 0.0, angle_noise_std: 0.0, delay_s: 0.1}
leader: {modes: [straight]}
