"""Generate ``mecanum.urdf``: a 4-wheel mecanum platform with visible rollers.

Run ``python urdf/generate_mecanum.py`` to regenerate; the URDF is committed.
Geometry (SI units) is the one ``configs/robot.yaml`` documents:
chassis 0.50 x 0.40 x 0.12 m, 16 kg; wheels r = 0.076 m, 0.05 m wide, 1 kg each,
centres at (+-0.20, +-0.23, 0.076) in ``base_link`` (base_link origin on the floor, z up).
Wheels have no collision geometry: the base moves on planar joints added by the
simulator (see ``repro/sim/world.py``), so wheels never touch the ground.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np

CHASSIS = (0.50, 0.40, 0.12)
CHASSIS_Z = 0.13  # centre height of the chassis box
CHASSIS_MASS = 16.0
WHEEL_R = 0.076
WHEEL_W = 0.05
WHEEL_MASS = 1.0
LX, LY = 0.20, 0.23
N_ROLLERS = 8
ROLLER_R = 0.012
ROLLER_LEN = 0.045
# (name, x, y, roller handedness) -- X configuration seen from above
WHEELS = [("fl", LX, LY, +1), ("fr", LX, -LY, -1), ("rl", -LX, LY, -1), ("rr", -LX, -LY, +1)]


def rpy_from_matrix(m: np.ndarray) -> tuple[float, float, float]:
    """URDF fixed-axis roll-pitch-yaw of a rotation matrix (R = Rz(y) Ry(p) Rx(r))."""
    pitch = math.asin(-max(-1.0, min(1.0, m[2, 0])))
    if abs(math.cos(pitch)) > 1e-9:
        roll = math.atan2(m[2, 1], m[2, 2])
        yaw = math.atan2(m[1, 0], m[0, 0])
    else:
        roll, yaw = math.atan2(-m[1, 2], m[1, 1]), 0.0
    return roll, pitch, yaw


def z_to(d: np.ndarray) -> np.ndarray:
    """A rotation matrix taking the z axis to unit vector ``d``."""
    z = d / np.linalg.norm(d)
    helper = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = np.cross(helper, z)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    return np.stack([x, y, z], axis=1)


def box_inertia(m, sx, sy, sz):
    return m / 12 * (sy**2 + sz**2), m / 12 * (sx**2 + sz**2), m / 12 * (sx**2 + sy**2)


def inertial(m, ixx, iyy, izz) -> str:
    return (f'    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="{m}"/>'
            f'<inertia ixx="{ixx:.6g}" ixy="0" ixz="0" iyy="{iyy:.6g}" iyz="0" izz="{izz:.6g}"/></inertial>\n')


def main() -> None:
    out = ['<?xml version="1.0"?>\n<robot name="mecanum_platform">\n',
           '  <material name="chassis_orange"><color rgba="0.93 0.45 0.10 1"/></material>\n',
           '  <material name="hub_grey"><color rgba="0.35 0.35 0.38 1"/></material>\n',
           '  <material name="roller_black"><color rgba="0.08 0.08 0.08 1"/></material>\n',
           '  <material name="lidar_blue"><color rgba="0.15 0.35 0.85 1"/></material>\n']
    sx, sy, sz = CHASSIS
    out.append('  <link name="base_link">\n')
    out.append(inertial(CHASSIS_MASS, *box_inertia(CHASSIS_MASS, sx, sy, sz)).replace(
        'origin xyz="0 0 0"', f'origin xyz="0 0 {CHASSIS_Z}"'))
    out.append(f'    <visual><origin xyz="0 0 {CHASSIS_Z}" rpy="0 0 0"/><geometry><box size="{sx} {sy} {sz}"/></geometry>'
               '<material name="chassis_orange"/></visual>\n')
    # a sensor puck on top marks the front of the robot
    out.append(f'    <visual><origin xyz="{sx/2-0.08} 0 {CHASSIS_Z+sz/2+0.03}" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.06"/></geometry>'
               '<material name="lidar_blue"/></visual>\n')
    out.append(f'    <collision><origin xyz="0 0 {CHASSIS_Z}" rpy="0 0 0"/><geometry><box size="{sx} {sy} {sz}"/></geometry></collision>\n')
    out.append('  </link>\n')
    i_axis = WHEEL_MASS * WHEEL_R**2 / 2
    i_side = WHEEL_MASS * (3 * WHEEL_R**2 + WHEEL_W**2) / 12
    for name, x, y, hand in WHEELS:
        out.append(f'  <link name="wheel_{name}">\n')
        out.append(inertial(WHEEL_MASS, i_side, i_axis, i_side))
        out.append(f'    <visual><origin xyz="0 0 0" rpy="{math.pi/2:.6f} 0 0"/><geometry><cylinder radius="{WHEEL_R-2*ROLLER_R:.4f}" length="{WHEEL_W}"/></geometry>'
                   '<material name="hub_grey"/></visual>\n')
        for k in range(N_ROLLERS):
            phi = 2 * math.pi * k / N_ROLLERS
            centre = np.array([(WHEEL_R - ROLLER_R) * math.cos(phi), 0.0, (WHEEL_R - ROLLER_R) * math.sin(phi)])
            tangent = np.array([-math.sin(phi), 0.0, math.cos(phi)])
            axis = tangent + hand * np.array([0.0, 1.0, 0.0])
            r, p, yw = rpy_from_matrix(z_to(axis))
            out.append(f'    <visual><origin xyz="{centre[0]:.5f} {centre[1]:.5f} {centre[2]:.5f}" rpy="{r:.5f} {p:.5f} {yw:.5f}"/>'
                       f'<geometry><cylinder radius="{ROLLER_R}" length="{ROLLER_LEN}"/></geometry><material name="roller_black"/></visual>\n')
        out.append('  </link>\n')
        out.append(f'  <joint name="wheel_{name}_joint" type="continuous"><parent link="base_link"/><child link="wheel_{name}"/>'
                   f'<origin xyz="{x} {y} {WHEEL_R}" rpy="0 0 0"/><axis xyz="0 1 0"/>'
                   '<limit effort="12" velocity="40"/><dynamics damping="0.01" friction="0"/></joint>\n')
    out.append('</robot>\n')
    Path(__file__).with_name("mecanum.urdf").write_text("".join(out))


if __name__ == "__main__":
    main()
