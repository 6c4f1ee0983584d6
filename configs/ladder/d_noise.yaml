# Ladder rung (d) = (c) + pose noise (5 mm, 5 mrad): the paper's sensing, straight leader only.
robot: ../robot.yaml
world: ../world.yaml
sensing: {position_noise_std: 0.005, angle_noise_std: 0.005, delay_s: 0.1}
leader: {modes: [straight]}
