# Ladder rung (a): the easiest task. Straight leader at a constant speed per episode, perfect
# sensing (no delay, no noise), and practically no acceleration limit (100 m/s^2, 200 rad/s^2).
# Unnamed robot fields keep configs/robot.yaml's values (the model defaults are the same).
robot: {max_linear_accel: 100.0, max_angular_accel: 200.0}
world: ../world.yaml
sensing: {position_noise_std: 0.0, angle_noise_std: 0.0, delay_s: 0.0}
leader: {modes: [straight]}
