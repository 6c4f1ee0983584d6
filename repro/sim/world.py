"""The SAPIEN factory floor: ground, walls, racks and pillars, and N mecanum robots.

How a robot moves (the ManiSkill3 / Gazebo planar-move practice, see README "Robot model"):
the robot URDF (``urdf/mecanum.urdf``) is wrapped at load time in three virtual joints --
prismatic x, prismatic y, revolute yaw -- from a fixed world root. A body twist command goes
through mecanum inverse kinematics, is scaled down when a wheel would exceed its motor limit,
and is turned into world-frame velocity targets (rotated by the mid-substep yaw every physics
substep) for PhysX velocity drives whose force/torque limits come from mass x acceleration
limit, so the base has finite acceleration and mass matters. The wheel joints are driven at
the commanded wheel speeds (they turn, for the recording) but have no collision shapes and
never touch the floor: simulated rollers are slow and fragile.

Determinism: the scene is built once; ``reset`` only writes joint positions, velocities and
drive targets, so the same commands give bit-identical trajectories.
"""

from __future__ import annotations

import hashlib
import math
import tempfile
import warnings
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

with warnings.catch_warnings():  # SAPIEN falls back to its own libvulkan without a system one: not our user's problem
    warnings.filterwarnings("ignore", message="Failed to find system libvulkan")
    import sapien

from repro.config import EnvConfig, Obstacle, RobotConfig, WorldConfig, resolve_repo_path
from repro.io import atomic_write_text
from repro.sim.kinematics import mecanum_forward, saturate_twist, wrap_scalar

PLANAR_JOINTS = ("planar_x", "planar_y", "planar_yaw")
WHEEL_JOINTS = ("wheel_fl_joint", "wheel_fr_joint", "wheel_rl_joint", "wheel_rr_joint")


def planar_urdf(robot_urdf: Path, keep_visuals: bool = False) -> Path:
    """Write (once, cached by content) a copy of the robot URDF mounted on planar joints.

    Visuals are dropped unless ``keep_visuals``: SAPIEN's loader builds render materials while
    parsing ``<visual>`` and fails on machines with no render device. The URDF on disk keeps
    its visuals; the Rerun recording uses them.
    """
    text = robot_urdf.read_text()
    key = hashlib.sha1((text + str(keep_visuals)).encode()).hexdigest()[:12]
    out = Path(tempfile.gettempdir()) / f"repro_planar_{key}.urdf"
    if out.exists():
        return out
    root = ET.fromstring(text)
    if not keep_visuals:
        for link in root.findall("link"):
            for vis in link.findall("visual"):
                link.remove(vis)
    tiny = (
        '<inertial><mass value="0.01"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial>'
    )
    extra = [
        f'<link name="planar_root">{tiny}</link>',
        f'<link name="planar_x_link">{tiny}</link>',
        f'<link name="planar_y_link">{tiny}</link>',
        '<joint name="planar_x" type="prismatic"><parent link="planar_root"/><child link="planar_x_link"/>'
        '<axis xyz="1 0 0"/><limit lower="-1000" upper="1000" effort="1e6" velocity="100"/></joint>',
        '<joint name="planar_y" type="prismatic"><parent link="planar_x_link"/><child link="planar_y_link"/>'
        '<axis xyz="0 1 0"/><limit lower="-1000" upper="1000" effort="1e6" velocity="100"/></joint>',
        '<joint name="planar_yaw" type="continuous"><parent link="planar_y_link"/><child link="base_link"/>'
        '<axis xyz="0 0 1"/></joint>',
    ]
    for i, frag in enumerate(extra):
        root.insert(i, ET.fromstring(frag))
    atomic_write_text(out, ET.tostring(root, encoding="unicode"))  # a temp name of its own: trainings run side by side
    return out


def factory_obstacles(cfg: WorldConfig) -> list[Obstacle]:
    """Racks along two walls and a row of pillars, all outside the central working area."""
    if cfg.obstacles:
        return list(cfg.obstacles)
    h = cfg.floor_half_size
    obs = []
    for k, x in enumerate(np.linspace(-0.7 * h, 0.7 * h, 6)):
        obs.append(Obstacle(name=f"rack_n{k}", kind="rack", x=float(x), y=h - 2.0, size_x=4.0, size_y=1.0, height=2.5))
        obs.append(Obstacle(name=f"rack_s{k}", kind="rack", x=float(x), y=-h + 2.0, size_x=4.0, size_y=1.0, height=2.5))
    for k, y in enumerate(np.linspace(-0.6 * h, 0.6 * h, 4)):
        obs.append(
            Obstacle(name=f"pillar_e{k}", kind="pillar", x=h - 3.0, y=float(y), size_x=0.6, size_y=0.6, height=6.0)
        )
        obs.append(
            Obstacle(name=f"pillar_w{k}", kind="pillar", x=-h + 3.0, y=float(y), size_x=0.6, size_y=0.6, height=6.0)
        )
    return obs


def wall_boxes(cfg: WorldConfig) -> list[tuple[str, tuple[float, float, float], tuple[float, float, float]]]:
    """(name, centre, half extents) of the four boundary walls."""
    h, t, z = cfg.floor_half_size, cfg.wall_thickness, cfg.wall_height
    return [
        ("wall_n", (0.0, h + t / 2, z / 2), (h + t, t / 2, z / 2)),
        ("wall_s", (0.0, -h - t / 2, z / 2), (h + t, t / 2, z / 2)),
        ("wall_e", (h + t / 2, 0.0, z / 2), (t / 2, h, z / 2)),
        ("wall_w", (-h - t / 2, 0.0, z / 2), (t / 2, h, z / 2)),
    ]


def _set_robot_group(articulation, group: int) -> None:
    """Collision bits: robots touch the static scene and robots of their own group only."""
    bit = 1 << (1 + group % 31)
    for link in articulation.get_links():
        for shape in link.get_collision_shapes():
            shape.set_collision_groups([bit, 1 | bit, 0, 0])


@dataclass
class RobotHandle:
    name: str
    articulation: Any  # sapien.physx.PhysxArticulation (SAPIEN ships no type information)
    planar: list
    wheels: list
    mass: float
    yaw_inertia: float
    twist_cmd: np.ndarray
    wheel_cmd: np.ndarray
    body_links: tuple = ()  # (link, URDF mass, URDF inertia) of the chassis and wheels: the plant at mass_scale 1
    plant: tuple[float, float] = (1.0, 1.0)  # (mass_scale, accel_limit_scale) in force


class World:
    """One SAPIEN scene stepping ``len(names)`` mecanum robots at the control rate."""

    def __init__(self, cfg: EnvConfig, names: list[str], groups: list[int] | None = None):
        """``groups``: a group id per robot; robots of different groups never touch (K independent
        pairs can share one scene). Default: one group, every robot collides with every other."""
        self.cfg = cfg
        self.robot_cfg: RobotConfig = cfg.robot
        self.world_cfg: WorldConfig = cfg.world
        self.names = list(names)
        self.scene = sapien.Scene([sapien.physx.PhysxCpuSystem()])
        self.scene.set_timestep(self.world_cfg.physics_dt)
        mat = self.scene.create_physical_material(self.world_cfg.floor_friction, self.world_cfg.floor_friction, 0.0)
        self.scene.add_ground(0.0, render=False, material=mat)
        for name, centre, half in wall_boxes(self.world_cfg):
            self._static_box(name, centre, half)
        for ob in factory_obstacles(self.world_cfg):
            self._static_box(ob.name, (ob.x, ob.y, ob.height / 2), (ob.size_x / 2, ob.size_y / 2, ob.height / 2))
        urdf = planar_urdf(resolve_repo_path(self.robot_cfg.urdf))
        loader = self.scene.create_urdf_loader()
        loader.fix_root_link = True
        self.robots: list[RobotHandle] = []
        groups = list(groups) if groups is not None else [0] * len(self.names)
        for name, group in zip(self.names, groups, strict=True):
            art = loader.load(str(urdf))
            art.set_name(name)
            if len(set(groups)) > 1:
                _set_robot_group(art, group)
            joints = {j.get_name(): j for j in art.get_active_joints()}
            order = [j.get_name() for j in art.get_active_joints()]
            if order[:3] != list(PLANAR_JOINTS):
                raise RuntimeError(f"unexpected joint order {order}")
            links = {link.get_name(): link for link in art.get_links()}
            mass = sum(link.get_mass() for n, link in links.items() if n not in ("planar_root", "planar_x_link"))
            # yaw inertia about the base origin: each link's largest principal moment (the z
            # moment for the flat chassis) plus the parallel-axis term of the off-centre wheels
            yaw_inertia = sum(
                float(np.max(link.get_inertia())) for n, link in links.items() if not n.startswith("planar")
            )
            yaw_inertia += sum(
                links[f"wheel_{w}"].get_mass() * (self.robot_cfg.half_length**2 + self.robot_cfg.half_width**2)
                for w in ("fl", "fr", "rl", "rr")
            )
            self._configure_drives(joints, mass, yaw_inertia)
            body = tuple(
                (link, float(link.get_mass()), np.array(link.get_inertia(), dtype=np.float64))
                for n, link in links.items()
                if not n.startswith("planar")
            )
            self.robots.append(
                RobotHandle(
                    name,
                    art,
                    [joints[n] for n in PLANAR_JOINTS],
                    [joints[n] for n in WHEEL_JOINTS],
                    mass,
                    yaw_inertia,
                    np.zeros(3),
                    np.zeros(4),
                    body,
                )
            )
        self.time = 0.0
        if (self.robot_cfg.mass_scale, self.robot_cfg.accel_limit_scale) != (1.0, 1.0):
            for i in range(len(self.robots)):
                self.set_plant(i, self.robot_cfg.mass_scale, self.robot_cfg.accel_limit_scale)

    def _static_box(self, name, centre, half):
        b = self.scene.create_actor_builder()
        b.add_box_collision(half_size=list(half))
        actor = b.build_static(name=name)
        actor.set_pose(sapien.Pose(list(centre)))

    def _configure_drives(self, joints, mass: float, yaw_inertia: float) -> None:
        rc = self.robot_cfg
        tau = rc.drive_time_constant
        for n in ("planar_x", "planar_y"):
            joints[n].set_drive_property(0.0, mass / tau, mass * rc.max_linear_accel, "force")
            joints[n].set_friction(0.0)
        joints["planar_yaw"].set_drive_property(0.0, yaw_inertia / tau, yaw_inertia * rc.max_angular_accel, "force")
        joints["planar_yaw"].set_friction(0.0)
        for n in WHEEL_JOINTS:
            joints[n].set_drive_property(0.0, 5.0, 50.0, "force")
            joints[n].set_friction(0.0)

    def set_plant(self, index: int, mass_scale: float, accel_limit_scale: float) -> None:
        """Change robot ``index``'s payload and motors (a per-episode change: call between episodes).

        The chassis' and wheels' masses and inertias become ``mass_scale`` x the URDF's; the drives keep the
        nominal robot's gain (so the time constant grows with the mass) and get a force limit of
        ``accel_limit_scale`` x the nominal mass x acceleration limit (so the acceleration limit is
        ``accel_limit_scale / mass_scale`` x the configured one)."""
        r = self.robots[index]
        if r.plant == (float(mass_scale), float(accel_limit_scale)):
            return
        for link, m, inertia in r.body_links:
            link.set_mass(m * float(mass_scale))
            link.set_inertia((inertia * float(mass_scale)).astype(np.float32))
        rc = self.robot_cfg
        tau, a = rc.drive_time_constant, float(accel_limit_scale)
        for j in r.planar[:2]:
            j.set_drive_property(0.0, r.mass / tau, r.mass * rc.max_linear_accel * a, "force")
        r.planar[2].set_drive_property(0.0, r.yaw_inertia / tau, r.yaw_inertia * rc.max_angular_accel * a, "force")
        r.plant = (float(mass_scale), float(accel_limit_scale))

    # ------------------------------------------------------------------ state
    def reset(self, poses: np.ndarray, indices: list[int] | None = None) -> None:
        """Place robots ``indices`` (default: all) at ``poses``, at rest, with zero commands.

        Resetting every robot also sets the world clock to 0; a partial reset (one pair of a
        vectorised env) leaves the clock and the other robots alone."""
        idx = range(len(self.robots)) if indices is None else list(indices)
        for i, p in zip(idx, np.asarray(poses, float), strict=True):
            r = self.robots[i]
            q = np.zeros(r.articulation.dof, dtype=np.float32)
            q[:3] = [p[0], p[1], wrap_scalar(p[2])]
            r.articulation.set_qpos(q)
            r.articulation.set_qvel(np.zeros_like(q))
            r.twist_cmd[:] = 0.0
            r.wheel_cmd[:] = 0.0
            for j in r.planar + r.wheels:
                j.set_drive_velocity_target(0.0)
        if indices is None:
            self.time = 0.0

    def set_command(self, index: int, twist) -> np.ndarray:
        """Command body twist (vx, vy, wz) to robot ``index``; returns the twist after wheel saturation."""
        rc = self.robot_cfg
        twist = np.asarray(twist, float)
        if not np.all(np.isfinite(twist)):  # NaN never reaches a drive
            twist = np.where(np.isfinite(twist), twist, 0.0)
        sat, wheels = saturate_twist(twist, rc.half_length, rc.half_width, rc.wheel_radius, rc.max_wheel_speed)
        r = self.robots[index]
        r.twist_cmd[:] = sat
        r.wheel_cmd[:] = wheels
        for j, w in zip(r.wheels, wheels, strict=True):
            j.set_drive_velocity_target(float(w))
        return sat

    def step(self) -> None:
        """Advance one control period (``substeps`` physics steps)."""
        half_dt = 0.5 * self.world_cfg.physics_dt
        for _ in range(self.world_cfg.substeps):
            for r in self.robots:
                # rotate the body twist by the heading at the middle of the substep
                th = float(r.articulation.get_qpos()[2]) + half_dt * float(r.articulation.get_qvel()[2])
                c, s = math.cos(th), math.sin(th)
                vx, vy, wz = r.twist_cmd.tolist()
                r.planar[0].set_drive_velocity_target(vx * c - vy * s)
                r.planar[1].set_drive_velocity_target(vx * s + vy * c)
                r.planar[2].set_drive_velocity_target(wz)
            self.scene.step()
        self.time += self.world_cfg.control_dt

    def poses(self) -> np.ndarray:
        """(N, 3) world poses (x, y, theta), theta wrapped to (-pi, pi]."""
        out = np.empty((len(self.robots), 3))
        for i, r in enumerate(self.robots):
            q = r.articulation.get_qpos()
            out[i] = (q[0], q[1], wrap_scalar(q[2]))
        return out

    def body_twists(self) -> np.ndarray:
        """(N, 3) achieved body-frame twists from the planar joint velocities."""
        out = np.empty((len(self.robots), 3))
        for i, r in enumerate(self.robots):
            q, v = r.articulation.get_qpos(), r.articulation.get_qvel()
            c, s = np.cos(q[2]), np.sin(q[2])
            out[i] = (c * v[0] + s * v[1], -s * v[0] + c * v[1], v[2])
        return out

    def wheel_angles(self) -> np.ndarray:
        """(N, 4) wheel joint angles (FL, FR, RL, RR)."""
        return np.stack([np.asarray(r.articulation.get_qpos()[3:7], dtype=np.float64) for r in self.robots])

    def wheel_twist(self, index: int) -> np.ndarray:
        """Body twist implied by the wheel joint speeds (mecanum forward kinematics)."""
        rc = self.robot_cfg
        return mecanum_forward(
            self.robots[index].articulation.get_qvel()[3:7], rc.half_length, rc.half_width, rc.wheel_radius
        )
