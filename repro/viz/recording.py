"""Rerun recordings of formation traces: the robots on the factory floor beside the plots.

What a recording holds (entity paths):
- ``world/floor``, ``world/walls/*``, ``world/obstacles/*``   static scene, frame ``world``, Z up
- ``<robot>/...``            the robot URDF's visuals (chassis, wheels, rollers), via ``rr.urdf``
- ``tf/<robot>``             base pose every step (``world`` -> ``<robot>/base_link``)
- ``tf/<robot>/<joint>``     wheel joint transforms every step (wheels turn at the simulated speed)
- ``world/trajectories/<robot>``  the path so far: a strip that grows with ``sim_time`` (time-true)
- ``world/route_ghosts/<robot>``  the whole path, faint and static; hidden in the default blueprint
- ``world/slots/<follower>``      ghost box where the follower should be, every step
- ``metrics/distance_error/<f>``, ``metrics/angle_error_deg/<f>``, ``metrics/latency_us/<f>``
- ``velocity/<f>/commanded``, ``velocity/<f>/achieved``   (vx, vy, wz)
- ``relative_pose/<f>``      raw (x_lf, y_lf, theta_lf)
- ``leader/speed``, ``leader/mode``                        leader motion
- ``meta``                   text: experiment, controller, seed, commit, config; also recording properties
Timelines: ``sim_time`` (duration) and ``step`` (sequence). All time-varying data is written in
bulk with ``send_columns``; a default blueprint (3D view + error and latency plots) is stored.
"""

from __future__ import annotations

import json
import os
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import numpy as np
import rerun as rr
import rerun.blueprint as rrb

from repro.config import EnvConfig, resolve_repo_path
from repro.io import TMP_PREFIX, OutputError, RecordingError, git_commit
from repro.rollout import Trace
from repro.sim.world import factory_obstacles, wall_boxes

LABEL_OFFSET = (0.35, 0.35, 1.5)  # m: robot labels float well above and beside the body
SLOT_LABEL_Z = 0.0  # m: a slot's label lies on the floor, the other way from its robot's: the two never stack
TRAIL_POINTS = 100  # at most about this many points per time-true trajectory strip
PALETTE = [(230, 110, 30), (40, 120, 220), (40, 170, 90), (200, 60, 160), (150, 110, 40), (90, 90, 200)]


def urdf_root(pfx: str, name: str) -> str:
    """The entity a robot's URDF geometry is logged under. Rerun's URDF loader takes its prefix as one path part
    (``"pid/follower"`` would become the single part ``pid\\/follower``), so a prefixed robot is ``pid--follower``."""
    return f"{pfx.rstrip('/')}--{name}" if pfx else name


def _yaw_quat(theta: np.ndarray) -> np.ndarray:
    """xyzw quaternions of rotations about z."""
    z = np.zeros_like(theta)
    return np.stack([z, z, np.sin(theta / 2), np.cos(theta / 2)], axis=-1)


def camera(trace: Trace) -> rrb.EyeControls3D:
    """An orbit camera behind and above the area the robots cover."""
    xy = trace.poses[:, :, :2].reshape(-1, 2)
    lo, hi = xy.min(0), xy.max(0)
    centre = (lo + hi) / 2
    ext = max(float(np.max(hi - lo)), 6.0)
    heading = float(trace.poses[0, 0, 2])
    back = (
        -np.array([np.cos(heading), np.sin(heading)]) * 0.7 * ext
        + np.array([np.sin(heading), -np.cos(heading)]) * 0.35 * ext
    )
    return rrb.EyeControls3D(
        kind="Orbital",
        position=[centre[0] + back[0], centre[1] + back[1], 0.6 * ext],
        look_target=[centre[0], centre[1], 0.0],
        eye_up=[0, 0, 1],
    )


def blueprint(trace: Trace) -> rrb.Blueprint:
    varies, events = _link_varies(trace), bool(trace.meta.get("link_events"))
    shown = set(panel_followers(trace))
    string_views = (
        [
            rrb.Spatial2DView(name="string: distance error, follower x time", origin="/metrics/string/heat_strip"),
            rrb.BarChartView(name="string: distance error by follower [m]", origin="/metrics/string/by_follower"),
            rrb.TextDocumentView(name="string views", origin="/metrics/string/legend"),
        ]
        if len(trace.followers) >= STRING_VIEW_FROM
        else []
    )
    return rrb.Blueprint(
        rrb.Horizontal(
            rrb.Spatial3DView(
                name="factory floor",
                origin="/",
                spatial_information=rrb.SpatialInformation(target_frame="world"),
                contents=["/world/**", "/tf/**", "/tf_static/**"] + [f"/{n}/**" for n in trace.names],
                overrides={"/world/route_ghosts": rrb.EntityBehavior(visible=False)},
                eye_controls=camera(trace),
            ),
            rrb.Vertical(
                *string_views,  # a long formation's string first: its per-follower lines are noise
                rrb.TimeSeriesView(name="distance error [m]", origin="/metrics/distance_error"),
                rrb.TimeSeriesView(name="angle error [deg]", origin="/metrics/angle_error_deg"),
                rrb.TimeSeriesView(name="controller latency [us]", origin="/metrics/latency_us"),
                *[
                    rrb.TimeSeriesView(name=f"{f}: {g}", origin=f"/controller/{f}/{g}")
                    for f, tel in trace.telemetry.items()
                    if f in shown
                    for g, keys in TELEMETRY_GROUPS.items()
                    if any(k in tel for k in keys)
                ],
                *[
                    rrb.TimeSeriesView(name=f"{f}: link", origin=f"/link/{f}")
                    for f in trace.link
                    if varies and f in shown
                ],
                *([rrb.TextLogView(name="link events", origin="/link/events")] if events else []),
            ),
            column_shares=[3, 2],
        ),
        rrb.TimePanel(state="collapsed"),
        collapse_panels=True,
    )


def _scene(rec: rr.RecordingStream, env_cfg: EnvConfig) -> None:
    wc = env_cfg.world
    rec.log("world", rr.ViewCoordinates.RIGHT_HAND_Z_UP, rr.CoordinateFrame("world"), static=True)
    h = wc.floor_half_size
    rec.log(
        "world/floor",
        rr.Boxes3D(centers=[[0, 0, -0.01]], half_sizes=[[h, h, 0.01]], colors=[(120, 124, 128)], fill_mode="solid"),
        rr.CoordinateFrame("world"),
        static=True,
    )
    # painted aisle grid every 5 m
    lines = [[[x, -h, 0.001], [x, h, 0.001]] for x in np.arange(-h, h + 1e-6, 5.0)]
    lines += [[[-h, y, 0.001], [h, y, 0.001]] for y in np.arange(-h, h + 1e-6, 5.0)]
    rec.log(
        "world/floor_grid",
        rr.LineStrips3D(lines, colors=[(230, 200, 60)], radii=0.015),
        rr.CoordinateFrame("world"),
        static=True,
    )
    for name, c, half in wall_boxes(wc):
        rec.log(
            f"world/walls/{name}",
            rr.Boxes3D(centers=[c], half_sizes=[half], colors=[(170, 170, 175)], fill_mode="solid"),
            rr.CoordinateFrame("world"),
            static=True,
        )
    for ob in factory_obstacles(wc):
        color = (60, 90, 160) if ob.kind == "rack" else (200, 200, 40)
        rec.log(
            f"world/obstacles/{ob.name}",
            rr.Boxes3D(
                centers=[[ob.x, ob.y, ob.height / 2]],
                half_sizes=[[ob.size_x / 2, ob.size_y / 2, ob.height / 2]],
                colors=[color],
                fill_mode="solid",
            ),
            rr.CoordinateFrame("world"),
            static=True,
        )


def write_recording(trace: Trace, path: str | Path, env_cfg: EnvConfig, extra_meta: dict | None = None) -> dict:
    """Write ``trace`` to an .rrd file at ``path``; returns {"path", "bytes", "seconds"}."""
    t0 = time.perf_counter()
    path = Path(path)
    rid = f"{trace.experiment}-{trace.controller}-seed{trace.seed}"
    with _atomic_rrd(path, rid, blueprint(trace)) as rec:
        _write(rec, trace, env_cfg, extra_meta or {})
    return {"path": str(path), "bytes": path.stat().st_size, "seconds": time.perf_counter() - t0}


def follow_camera(trace: Trace, entity: str) -> rrb.EyeControls3D:
    """An orbit eye a few metres behind and above the pair at its start, tracking ``entity`` (the pair's centre):
    the robots fill their panel wherever the leader drives."""
    centre = trace.poses[0, :2, :2].mean(0)
    heading = float(trace.poses[0, 0, 2])
    back = -np.array([np.cos(heading), np.sin(heading)]) * 3.0 + np.array([np.sin(heading), -np.cos(heading)]) * 1.5
    return rrb.EyeControls3D(
        kind="Orbital",
        position=[centre[0] + back[0], centre[1] + back[1], 2.5],
        look_target=[centre[0], centre[1], 0.0],
        eye_up=[0, 0, 1],
        tracking_entity=entity,
    )


NAMED_COLOURS = {
    "red": (214, 39, 40),
    "orange": (255, 127, 14),
    "olive": (188, 189, 34),
    "blue": (31, 119, 180),
    "dark red": (123, 0, 0),
    "brown": (179, 89, 0),
    "teal": (23, 165, 137),
    "navy": (11, 61, 107),
    "purple": (94, 60, 153),
    "green": (44, 160, 44),
    "grey": (127, 127, 127),
    "pink": (227, 119, 194),
    "violet": (106, 61, 154),
    "light pink": (247, 182, 210),
    "ochre": (140, 109, 49),
    "indigo": (57, 59, 121),
}


def colour_name(hex_colour: str | None) -> str:
    """The nearest of a few named colours to a registry colour (the comparison panels name each line's colour)."""
    if not hex_colour:
        return "default"
    rgb = np.array([int(hex_colour[k : k + 2], 16) for k in (1, 3, 5)])
    return min(NAMED_COLOURS, key=lambda n: float(np.sum((np.array(NAMED_COLOURS[n]) - rgb) ** 2)))


def comparison_blueprint(traces: dict[str, Trace]) -> rrb.Blueprint:
    """One 3D view per controller (same start poses would overlap in one view), each following its own pair and
    named with its line colour; error plots overlaid, with no legend over the curves."""
    from repro import registry

    views = [
        rrb.Spatial3DView(
            name=f"{c} (plots: {colour_name(registry.color(c))})",
            origin="/",
            spatial_information=rrb.SpatialInformation(target_frame="world"),
            contents=["/world/**", f"/{c}/**", *[f"/{urdf_root(c + '/', n)}/**" for n in tr.names]],
            overrides={
                f"/{c}/world/route_ghosts": rrb.EntityBehavior(visible=False),
            },
            eye_controls=follow_camera(tr, f"/{c}/world/pair_centre"),
        )
        for c, tr in traces.items()
    ]
    legend = rrb.PlotLegend(visible=False)  # the panels' names say each controller's colour: no legend over the curves
    return rrb.Blueprint(
        rrb.Horizontal(
            rrb.Grid(*views),
            rrb.Vertical(
                rrb.TimeSeriesView(
                    name="distance error [m]",
                    origin="/",
                    plot_legend=legend,
                    contents=[f"/{c}/metrics/distance_error/**" for c in traces],
                ),
                rrb.TimeSeriesView(
                    name="angle error [deg]",
                    origin="/",
                    plot_legend=legend,
                    contents=[f"/{c}/metrics/angle_error_deg/**" for c in traces],
                ),
                rrb.TimeSeriesView(
                    name="command rate |dvx|+|dvy|+|dwz| per step",
                    origin="/",
                    plot_legend=legend,
                    contents=[f"/{c}/metrics/command_rate/**" for c in traces],
                ),
                # what an adaptive observer or a residual reports of itself: its delay estimate against the truth,
                # the base command, the residual and the total (forward axis)
                *[
                    rrb.TimeSeriesView(name=f"{c}: {g.replace('_', ' ')}", origin=f"/{c}/controller/{f}/{g}")
                    for c, tr in traces.items()
                    for f, tel in tr.telemetry.items()
                    for g in ("delay_s", "command_vx")
                    if any(k in tel for k in TELEMETRY_GROUPS[g])
                ],
            ),
            column_shares=[3, 2],
        ),
        rrb.TimePanel(state="collapsed"),
        collapse_panels=True,
    )


def write_comparison_recording(
    traces: dict[str, Trace], path: str | Path, env_cfg: EnvConfig, extra_meta: dict | None = None
) -> dict:
    """Several controllers' runs of the same episode in one recording, each under ``<controller>/``."""
    from repro import registry

    t0 = time.perf_counter()
    path = Path(path)
    first = next(iter(traces.values()))
    rid = f"{first.experiment}-compare-{'-'.join(traces)}-seed{first.seed}"
    with _atomic_rrd(path, rid, comparison_blueprint(traces)) as rec:
        rec.send_recording_name(f"{first.experiment} / {' vs '.join(traces)} / seed {first.seed}")
        rec.send_property(
            "repro",
            rr.AnyValues(
                controllers=json.dumps(list(traces)),
                seed=str(first.seed),
                experiment=first.experiment,
                commit=git_commit(),
            ),
        )
        _scene(rec, env_cfg)
        for c, tr in traces.items():
            col = registry.color(c)
            rgb = tuple(int(col[k : k + 2], 16) for k in (1, 3, 5)) if col else None
            _write(rec, tr, env_cfg, extra_meta or {}, pfx=f"{c}/", line_color=rgb)
    return {"path": str(path), "bytes": path.stat().st_size, "seconds": time.perf_counter() - t0}


@contextmanager
def _atomic_rrd(path: Path, recording_id: str, bp) -> Iterator[rr.RecordingStream]:
    """A recording stream saving to a temporary file that is renamed to ``path`` only when complete."""
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OutputError(f"{path}: cannot write here ({exc.strerror or exc})") from None
    tmp = path.with_name(f"{TMP_PREFIX}{path.name}")
    rec = rr.RecordingStream("repro", recording_id=recording_id)
    ok = False
    try:
        rec.save(str(tmp), default_blueprint=bp)
        yield rec
        rec.flush()
        ok = True
    finally:
        rec.disconnect()
        if ok and tmp.is_file() and tmp.stat().st_size > 0:
            os.replace(tmp, path)
        else:
            tmp.unlink(missing_ok=True)
            if ok:
                raise OutputError(f"{path}: the recording could not be written (disk full?)")


def _write(
    rec: rr.RecordingStream,
    trace: Trace,
    env_cfg: EnvConfig,
    extra: dict,
    pfx: str = "",
    line_color: tuple | None = None,
) -> None:
    """Log one trace. ``pfx`` ("ctrl/") puts every entity but the shared scene under a prefix (comparison
    recordings); ``line_color`` colours its metric lines (one colour per controller)."""
    n = len(trace.times)
    idx = [rr.TimeColumn("sim_time", duration=trace.times), rr.TimeColumn("step", sequence=np.arange(n))]
    idx_act = [rr.TimeColumn("sim_time", duration=trace.times[:-1]), rr.TimeColumn("step", sequence=np.arange(n - 1))]
    meta = {
        "experiment": trace.experiment,
        "controller": trace.controller,
        "seed": trace.seed,
        "commit": git_commit(),
        "robots": trace.names,
        "leader_of": trace.leader_of,
        **{k: v for k, v in trace.meta.items()},
        **extra,
    }
    if not pfx:
        rec.send_recording_name(f"{trace.experiment} / {trace.controller} / seed {trace.seed}")
        props: dict[str, Any] = {k: json.dumps(v, default=str) for k, v in meta.items()}
        rec.send_property("repro", rr.AnyValues(**props))
        _scene(rec, env_cfg)
    rec.log(
        f"{pfx}meta",
        rr.TextDocument(
            "```json\n" + json.dumps({**meta, "config": env_cfg.model_dump()}, indent=2, default=str) + "\n```",
            media_type="text/markdown",
        ),
        static=True,
    )

    for i, name in enumerate(trace.names):
        tree = rr.urdf.UrdfTree.from_file_path(
            resolve_repo_path(env_cfg.robot.urdf),
            entity_path_prefix=urdf_root(pfx, name),
            frame_prefix=f"{pfx}{name}/",
            static_transform_entity_path=f"/{pfx}tf_static/{name}",
        )
        tree.log_urdf_to_recording(rec)
        p = trace.poses[:, i]
        rec.send_columns(
            f"{pfx}tf/{name}",
            indexes=idx,
            columns=rr.Transform3D.columns(
                translation=np.stack([p[:, 0], p[:, 1], np.zeros(n)], 1),
                quaternion=_yaw_quat(p[:, 2]),
                parent_frame=["world"] * n,
                child_frame=[f"{pfx}{name}/base_link"] * n,
            ),
        )
        for j, joint in enumerate(tree.joints()):
            rec.send_columns(
                f"{pfx}tf/{name}/{joint.name}",
                indexes=idx,
                columns=joint.compute_transform_columns(trace.wheel_angles[:, i, j].tolist(), clamp=False),
            )
        color = PALETTE[i % len(PALETTE)]
        xyz = np.stack([p[:, 0], p[:, 1], np.full(n, 0.02)], 1).astype(np.float32)
        # time-true: at step k the strip holds the path up to k only (decimated to <= ~100 points)
        strips = [np.vstack([xyz[: k + 1 : max(1, (k + 1) // TRAIL_POINTS)], xyz[k : k + 1]]) for k in range(n)]
        rec.log(
            f"{pfx}world/trajectories/{name}",
            rr.LineStrips3D.from_fields(colors=[color], radii=0.02),
            rr.CoordinateFrame("world"),
            static=True,
        )
        rec.send_columns(
            f"{pfx}world/trajectories/{name}",
            indexes=idx,
            columns=rr.LineStrips3D.columns(strips=strips).partition([1] * n),
        )
        # the robot's name, above and beside its body, in its trace colour (labels never sit on a chassis)
        rec.log(
            f"{pfx}world/labels/{name}",
            rr.Points3D.from_fields(labels=[name], colors=[color], radii=0.03, show_labels=True),
            rr.CoordinateFrame("world"),
            static=True,
        )
        rec.send_columns(
            f"{pfx}world/labels/{name}",
            indexes=idx,
            columns=rr.Points3D.columns(
                positions=np.stack(
                    [p[:, 0] + LABEL_OFFSET[0], p[:, 1] + LABEL_OFFSET[1], np.full(n, LABEL_OFFSET[2])], 1
                )
            ).partition([1] * n),
        )
        # the whole path, faint, for orientation: hidden in the default blueprint, toggle it on in the viewer
        rec.log(
            f"{pfx}world/route_ghosts/{name}",
            rr.LineStrips3D([xyz], colors=[(*color, 60)], radii=0.01),
            rr.CoordinateFrame("world"),
            static=True,
        )

    # the pair's (the formation's) centre over time: what a comparison panel's eye tracks (hidden there)
    ctr = trace.poses[:, :, :2].mean(1)
    rec.send_columns(
        f"{pfx}tf/pair_centre",
        indexes=idx,
        columns=rr.Transform3D.columns(
            translation=np.stack([ctr[:, 0], ctr[:, 1], np.zeros(n)], 1),
            parent_frame=["world"] * n,
            child_frame=[f"{pfx}pair_centre"] * n,
        ),
    )
    rec.log(
        f"{pfx}world/pair_centre",
        rr.Points3D([[0.0, 0.0, 0.0]], radii=0.001),
        rr.CoordinateFrame(f"{pfx}pair_centre"),
        static=True,
    )

    for _k, f in enumerate(trace.followers):
        color = PALETTE[(trace.names.index(f)) % len(PALETTE)]
        slots = trace.slots(f)
        rec.log(
            f"{pfx}world/slots/{f}",
            rr.Boxes3D.from_fields(half_sizes=[[0.25, 0.2, 0.1]], colors=[(*color, 90)], fill_mode="solid"),
            rr.CoordinateFrame("world"),
            static=True,
        )
        # the slot's label: white text on the robot's colour, offset the other way from the robot's label
        rec.log(
            f"{pfx}world/slot_labels/{f}",
            rr.Points3D.from_fields(labels=[f"{f} slot"], colors=[(255, 255, 255)], radii=0.02, show_labels=True),
            rr.CoordinateFrame("world"),
            static=True,
        )
        rec.send_columns(
            f"{pfx}world/slot_labels/{f}",
            indexes=idx,
            columns=rr.Points3D.columns(
                positions=np.stack(
                    [slots[:, 0] - LABEL_OFFSET[0], slots[:, 1] - LABEL_OFFSET[1], np.full(n, SLOT_LABEL_Z)], 1
                )
            ).partition([1] * n),
        )
        rec.send_columns(
            f"{pfx}world/slots/{f}",
            indexes=idx,
            columns=rr.Boxes3D.columns(
                centers=np.stack([slots[:, 0], slots[:, 1], np.full(n, 0.1)], 1), quaternions=_yaw_quat(slots[:, 2])
            ).partition([1] * n),
        )
        for ent, values in (
            (f"{pfx}metrics/distance_error/{f}", trace.distance_error[f]),
            (f"{pfx}metrics/angle_error_deg/{f}", np.rad2deg(trace.angle_error[f])),
        ):
            rec.log(ent, rr.SeriesLines(colors=[line_color or color], names=[f"{pfx}{f}"]), static=True)
            rec.send_columns(ent, indexes=idx, columns=rr.Scalars.columns(scalars=values))
        # how much the command changes from one control step to the next (issue 17's command rate)
        cmd = np.asarray(trace.commands[f], float)
        if len(cmd) > 1:
            rate = np.abs(np.diff(cmd, axis=0)).sum(1)
            rec.log(
                f"{pfx}metrics/command_rate/{f}",
                rr.SeriesLines(colors=[line_color or color], names=[f"{pfx}{f}"]),
                static=True,
            )
            rec.send_columns(
                f"{pfx}metrics/command_rate/{f}",
                indexes=[
                    rr.TimeColumn("sim_time", duration=trace.times[1 : n - 1]),
                    rr.TimeColumn("step", sequence=np.arange(1, n - 1)),
                ],
                columns=rr.Scalars.columns(scalars=rate),
            )
        rec.log(
            f"{pfx}metrics/latency_us/{f}",
            rr.SeriesLines(colors=[line_color or color], names=[f"{pfx}{f}"]),
            static=True,
        )
        rec.send_columns(
            f"{pfx}metrics/latency_us/{f}",
            indexes=idx_act,
            columns=rr.Scalars.columns(scalars=trace.latency_ns[f] / 1e3),
        )
        names3 = ["vx [m/s]", "vy [m/s]", "wz [rad/s]"]
        rec.log(f"{pfx}velocity/{f}/commanded", rr.SeriesLines(names=[f"cmd {s}" for s in names3]), static=True)
        rec.send_columns(
            f"{pfx}velocity/{f}/commanded", indexes=idx_act, columns=rr.Scalars.columns(scalars=trace.commands[f])
        )
        rec.log(f"{pfx}velocity/{f}/achieved", rr.SeriesLines(names=[f"achieved {s}" for s in names3]), static=True)
        rec.send_columns(
            f"{pfx}velocity/{f}/achieved", indexes=idx, columns=rr.Scalars.columns(scalars=trace.achieved[f])
        )
        rec.log(
            f"{pfx}relative_pose/{f}", rr.SeriesLines(names=["x_lf [m]", "y_lf [m]", "theta_lf [rad]"]), static=True
        )
        rec.send_columns(f"{pfx}relative_pose/{f}", indexes=idx, columns=rr.Scalars.columns(scalars=trace.relative[f]))

        _log_telemetry(rec, trace, f, env_cfg, pfx, idx_act)
        _log_link(rec, trace, f, pfx, idx)

    if len(trace.followers) >= STRING_VIEW_FROM:
        _log_string(rec, trace, pfx)

    root = trace.names[0]
    lp = trace.poses[:, 0]
    speed = np.hypot(np.gradient(lp[:, 0], trace.times), np.gradient(lp[:, 1], trace.times)) if n > 1 else np.zeros(n)
    rec.send_columns(f"{pfx}leader/speed", indexes=idx, columns=rr.Scalars.columns(scalars=speed))
    modes = trace.leader_modes if len(trace.leader_modes) == n else [trace.meta.get("leader_mode", "")] * n
    rec.send_columns(f"{pfx}leader/mode", indexes=idx, columns=rr.TextLog.columns(text=[f"{root}: {m}" for m in modes]))


STRING_VIEW_FROM = 10  # followers: a formation this long also gets the string views, where that many lines are noise
STRING_VIEWED = 3  # with the string views, the per-follower panels (telemetry, link) show the first ones and the last


def follower_depths(trace: Trace) -> dict[str, int]:
    """Each follower's depth in the trace's tree (1: it follows the root)."""
    out: dict[str, int] = {}
    for f in trace.followers:
        d, n = 0, f
        while n in trace.leader_of:
            n, d = trace.leader_of[n], d + 1
        out[f] = d
    return out


def string_order(trace: Trace) -> list[str]:
    """The followers by depth, then by name order in the trace (a column's R2, R3, ... R100)."""
    dep = follower_depths(trace)
    return sorted(trace.followers, key=lambda f: (dep[f], trace.names.index(f)))


def _log_string(rec: rr.RecordingStream, trace: Trace, pfx: str) -> None:
    """The string at a glance (issue 40): a heat strip of every follower's distance error (row: follower by depth,
    column: control step; static), and the errors by follower as a bar chart at each step (scrub to see the wave)."""
    order = string_order(trace)
    err = np.stack([trace.distance_error[f] for f in order]).astype(np.float32)  # (F, T)
    top = max(0.3, float(np.quantile(err, 0.99)))
    rec.log(
        f"{pfx}metrics/string/heat_strip",
        rr.DepthImage(err, meter=1.0, colormap="turbo", depth_range=[0.0, top]),
        static=True,
    )
    rec.log(
        f"{pfx}metrics/string/legend",
        rr.TextDocument(
            f"Heat strip: rows = the {len(order)} followers by depth ({order[0]} at the top, {order[-1]} at the "
            f"bottom), columns = control steps (0.1 s), colour = distance error, 0 (blue) to {top:.2f} m (red) "
            "(turbo). The bar chart beside it shows the errors by follower at the scrubbed step."
        ),
        static=True,
    )
    for k, t in enumerate(trace.times):
        rec.set_time("sim_time", duration=float(t))
        rec.set_time("step", sequence=k)
        rec.log(f"{pfx}metrics/string/by_follower", rr.BarChart(err[:, k]))
    rec.reset_time()


def panel_followers(trace: Trace) -> list[str]:
    """The followers with their own telemetry and link panels: all of them, or in a long formation the first
    ``STRING_VIEWED`` and the last."""
    fs = trace.followers
    if len(fs) < STRING_VIEW_FROM:
        return list(fs)
    order = string_order(trace)
    return [*order[:STRING_VIEWED], order[-1]]


TELEMETRY_GROUPS = {  # controller telemetry (Trace.telemetry) -> the plot it goes in, under <pfx>controller/<follower>/
    "delay_s": ("delay_estimate_s", "stamp_age_s"),  # the bank's delay estimate; a stamped observer's read age
    "noise_m": ("noise_estimate_m", "sigma_estimate_m"),  # the bank's acted-on sigma; the blend's robust estimate
    # the blend (0.18.0), both shares in [0, 1]: the observer-PID's in the command (1: all of it), and the lost packets'
    "blend": ("observer_weight", "loss_estimate"),
    "command_vx": ("base_vx", "residual_vx", "total_vx"),
    "command_vy": ("base_vy", "residual_vy", "total_vy"),
    "command_wz": ("base_wz", "residual_wz", "total_wz"),
}


def _link_varies(trace: Trace) -> bool:
    """Whether the recording shows the link's plots: on a link of issue 39 (jitter, bursts, events) only."""
    return bool(trace.meta.get("link_events")) or any(
        np.ptp(v["packet_age_s"]) > 1e-9 or v["burst_bad"].any() for v in trace.link.values()
    )


def _log_link(rec: rr.RecordingStream, trace: Trace, f: str, pfx: str, idx) -> None:
    """The link (issue 39): the true age of the measurement in use, the loss channel's burst state (1: bad), and each
    scheduled event (a delay step, a burst window) as a marker on the timeline."""
    link = trace.link.get(f)
    if not link:
        return
    rec.log(f"{pfx}link/{f}/packet_age_s", rr.SeriesLines(names=["true packet age [s]"]), static=True)
    rec.send_columns(
        f"{pfx}link/{f}/packet_age_s", indexes=idx, columns=rr.Scalars.columns(scalars=link["packet_age_s"])
    )
    rec.log(
        f"{pfx}link/{f}/burst_bad",
        rr.SeriesLines(names=["burst state (1: losing)"], colors=[(214, 39, 40)]),
        static=True,
    )
    rec.send_columns(
        f"{pfx}link/{f}/burst_bad", indexes=idx, columns=rr.Scalars.columns(scalars=link["burst_bad"].astype(float))
    )
    events = trace.meta.get("link_events", [])
    if events and f == trace.followers[0]:  # one timeline of the scheduled events
        at = [int(np.argmin(np.abs(trace.times - e["t_s"]))) for e in events]
        rec.send_columns(
            f"{pfx}link/events",
            indexes=[rr.TimeColumn("sim_time", duration=trace.times[at]), rr.TimeColumn("step", sequence=at)],
            columns=rr.TextLog.columns(text=[f"t = {e['t_s']:g} s: {e['key']} -> {e['value']:g}" for e in events]),
        )


def _log_telemetry(rec: rr.RecordingStream, trace: Trace, f: str, env_cfg: EnvConfig, pfx: str, idx_act) -> None:
    """A controller's own per-step reports: the adaptive observer's delay (and noise) estimate against the
    run's truth, its blend's loss estimate and observer weight, a residual's base command, residual and total (Eq. 10
    units)."""
    tel = trace.telemetry.get(f, {})
    truth = {
        "delay_s": (env_cfg.sensing.delay_s, "true delay_s"),
        "noise_m": (env_cfg.sensing.position_noise_std, "true noise_m"),
        "blend": (env_cfg.sensing.packet_loss, "true packet loss"),
    }
    for group, keys in TELEMETRY_GROUPS.items():
        present = [k for k in keys if k in tel]
        if not present:
            continue
        for k in present:
            ent = f"{pfx}controller/{f}/{group}/{k}"
            rec.log(ent, rr.SeriesLines(names=[k]), static=True)
            rec.send_columns(ent, indexes=idx_act, columns=rr.Scalars.columns(scalars=tel[k]))
        if group == "delay_s" and f in trace.link:  # the true age of each measurement in use, step by step
            ent = f"{pfx}controller/{f}/{group}/true"
            rec.log(ent, rr.SeriesLines(names=["true packet age [s]"], colors=[(200, 200, 200)]), static=True)
            age = trace.link[f]["packet_age_s"][: len(tel[present[0]])]
            rec.send_columns(ent, indexes=idx_act, columns=rr.Scalars.columns(scalars=age))
        elif group in truth:
            value, label = truth[group]
            ent = f"{pfx}controller/{f}/{group}/true"
            rec.log(ent, rr.SeriesLines(names=[label], colors=[(200, 200, 200)]), static=True)
            rec.send_columns(
                ent, indexes=idx_act, columns=rr.Scalars.columns(scalars=np.full(len(tel[present[0]]), value))
            )


def read_training_log(log_path: str | Path) -> list[dict]:
    """The rows of a training ``log.jsonl``; anything else is a one-line RecordingError."""
    log_path = Path(log_path)
    if not log_path.is_file():
        raise RecordingError(f"{log_path}: training log not found")
    rows = []
    try:
        lines = log_path.read_bytes().decode("utf-8").splitlines()
    except UnicodeDecodeError:
        raise RecordingError(f"{log_path}: not a training log (not UTF-8 text)") from None
    for k, line in enumerate(lines, 1):
        if not line.strip():
            continue
        try:
            row = json.loads(line)
        except json.JSONDecodeError:
            if k == len(lines):
                break  # a last line cut by a kill
            raise RecordingError(f"{log_path}: line {k}: not JSON: not a training log.jsonl") from None
        if not isinstance(row, dict) or "episode" not in row or "env_steps" not in row:
            raise RecordingError(f"{log_path}: line {k}: not a training log row (needs 'episode' and 'env_steps')")
        rows.append(row)
    if not rows:
        raise RecordingError(f"{log_path}: no training log rows")
    return rows


def _log_eval_rollouts(rec: rr.RecordingStream, rollouts: list[dict]) -> None:
    """Evaluation episodes on the ``train_step`` timeline: scrubbing it shows the policy improving.

    At train_step S the entities hold the paths of the evaluation run at S (leader, follower, and
    the follower's slot), and ``training/rollout_error/<k>`` its distance error along the episode."""
    from repro.sim.kinematics import slot_pose

    for r in rollouts:
        k = r["episode"]
        rec.set_time("train_step", sequence=int(r["env_steps"]))
        p = np.asarray(r["poses"])
        origin = p[0, 0, :2]  # each episode drawn around its own start, so all fit one view
        for i, (name, color) in enumerate((("leader", PALETTE[0]), ("follower", PALETTE[1]))):
            xyz = np.c_[p[:, i, :2] - origin, np.full(len(p), 0.02 + 0.01 * i)]
            rec.log(f"rollouts/episode{k}/{name}", rr.LineStrips3D([xyz], colors=[color], radii=0.03, labels=[name]))
        slots = np.array([slot_pose(q, r["desired"]) for q in p[:, 0]])
        rec.log(
            f"rollouts/episode{k}/slot",
            rr.LineStrips3D(
                [np.c_[slots[:, :2] - origin, np.full(len(p), 0.01)]],
                colors=[(200, 200, 200)],
                radii=0.015,
                labels=["slot"],
            ),
        )
        rec.log(f"training/rollout_error/episode{k}", rr.Scalars(float(np.mean(r["distance_error"]))))
    rec.reset_time()


def write_training_recording(log_path: str | Path, path: str | Path, rollouts: list[dict] | None = None) -> dict:
    """Training curves from a ``log.jsonl`` (return, losses, alpha, steps/s, eval metrics) as an .rrd,
    plus the evaluation episodes (``eval_rollouts.npz`` beside the log) on the ``train_step`` timeline."""
    rows = read_training_log(log_path)
    path = Path(path)
    if rollouts is None:
        from repro.rollout import EVAL_ROLLOUTS, load_eval_rollouts

        rollouts = load_eval_rollouts(Path(log_path).parent / EVAL_ROLLOUTS)
    bp = rrb.Blueprint(
        rrb.Horizontal(
            rrb.Vertical(
                rrb.TimeSeriesView(name="episode return", origin="/training/return"),
                rrb.TimeSeriesView(name="losses", origin="/training/loss"),
                rrb.TimeSeriesView(name="alpha, entropy", origin="/training/entropy"),
                rrb.TimeSeriesView(name="evaluation", origin="/training/eval"),
            ),
            rrb.Spatial3DView(name="evaluation episodes (scrub train_step)", origin="/rollouts"),
            column_shares=[2, 3],
        )
    )
    with _atomic_rrd(path, f"training-{Path(log_path).parent.name}", bp) as rec:
        _log_eval_rollouts(rec, rollouts)
        fields = {
            "return": "training/return",
            "critic_loss": "training/loss/critic",
            "actor_loss": "training/loss/actor",
            "alpha": "training/entropy/alpha",
            "entropy": "training/entropy/entropy",
            "steps_per_s": "training/steps_per_s",
            "eval_return": "training/eval/return",
            "eval_distance_error_m": "training/eval/distance_error_m",
            "eval_angle_error_deg": "training/eval/angle_error_deg",
        }
        for key, ent in fields.items():
            sel = [r for r in rows if key in r]
            if not sel:
                continue
            rec.send_columns(
                ent,
                indexes=[
                    rr.TimeColumn("episode", sequence=[r["episode"] for r in sel]),
                    rr.TimeColumn("env_steps", sequence=[r["env_steps"] for r in sel]),
                    rr.TimeColumn("train_step", sequence=[r["env_steps"] for r in sel]),
                ],
                columns=rr.Scalars.columns(scalars=[float(r[key]) for r in sel]),
            )
    return {"path": str(path), "bytes": path.stat().st_size, "episodes": len(rows), "rollouts": len(rollouts)}
