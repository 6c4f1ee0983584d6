# A reference, not a paper controller: the same PID with gains re-tuned by hand on this robot.
# It shows what a simple feedback law reaches on this task.
x: {kp: 2.0, ki: 1.0, kd: 0.01}
y: {kp: 2.0, ki: 1.0, kd: 0.01}
z: {kp: 2.0, ki: 1.0, kd: 0.01}
