# PID with the paper's gains (paper 4.3.1): one loop per axis on the relative-pose error.
x: {kp: 0.7, ki: 0.07, kd: 0.01}
y: {kp: 0.7, ki: 0.07, kd: 0.01}
z: {kp: 0.6, ki: 0.04, kd: 0.01}
