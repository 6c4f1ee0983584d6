"""Long columns: the shipped string formations, the linear theory of string stability, and the one
documented tuning of the two string references (``repro tune string``; issue 18).

**Columns** (:func:`string_column`): ``n`` robots 1.5 m apart, each following the robot ahead, laid
along the hall's diagonal (the longest straight line the 80 m floor has: a 50-robot column is 73.5 m
long and drives 22 m). The leader's path (:func:`string_path`) speeds up, changes lane and slows down;
every follower starts 0.5 m from its slot (0.3 m behind, 0.4 m to alternating sides) and 20 deg
rotated, alternating. ``*_lp`` files are the same column under the ``leader_predecessor`` topology.

**Theory** (:func:`predicted_hop_gain`). One axis, linearised: a velocity command through the drive's
first-order lag ``tau`` and an integrator, the loop delayed by the sensing delay plus half a control
period (zero-order hold). Predecessor following with a PID ``C(s)`` gives the error of follower i
against its own leader e_i = T(s) e_{i-1}, T = C P e^{-sT} / (1 + C P e^{-sT}); the leader-predecessor
law of ``repro.control.string_pid`` gives E_i = kp P e^{-sT} / (1 + (kp + kl + ki/s) P e^{-sT}) E_{i-1}.
The peak of |T(jw)| over w is the per-hop amplification of the worst disturbance: above 1 the chain is
string-unstable and an n-robot column can amplify by up to peak^(n-2) from depth 1 to its tail
(Seiler, Pant & Hedrick 2004; Swaroop & Hedrick 1996). The observer PID has no closed form here (its
Kalman filter); it is measured only.

**Tuning** (:func:`tune`): a small grid per reference on the 20-robot column of its own topology,
on tuning seeds 1000-1001 that no evaluation uses. The column's start and path are fixed and a seed
changes only the sensor noise, so the tuning seeds do not make the 20-robot evaluation held out: the
10- and 50-robot columns are the held-out test. The score is the column's mean distance
error, with every lost follower costing 1 m and every unit of last/first mean ratio above 1 costing
0.1 m (the bar asks for both). The grid and its result go into the config's ``tuning`` field.
"""

from __future__ import annotations

import itertools
import time
from collections.abc import Callable
from typing import Any

import numpy as np

from repro import registry
from repro.config import EnvConfig, FormationConfig, LeaderPredecessorConfig, ObserverPIDConfig
from repro.experiments.formation import controller_summaries, run_formation
from repro.io import atomic_write_text, git_commit

SPACING_M = 1.5
START_OFFSET = (-0.3, 0.4, 20.0)  # along (m), across (m, alternating side), heading (deg, alternating)
HEADING_DEG = 45.0  # along the hall's diagonal
TAIL_S = -50.0  # where the last robot of a 50-robot column starts, along the diagonal from the centre (m)
LONGEST = 50
SIZES = (10, 20, 50, 100)
LP_SIZES = (10, 20, 50)  # the leader_predecessor copies (``*_lp``): the 100-robot column is the paper's topology only
ARC_FROM = 50  # columns of this many robots or more drive the gentle arc (issue 40)
# rad/s: 5 s of a right-hand arc of radius 35 m at 0.7 m/s, then 5 s back to the heading it had: the path bends by
# 5.7 deg and straightens. Each follower keeps its slot behind its own leader *in its leader's frame*, so a net turn of
# the leader swings the whole column about it, its tail by the turn x the column's length (a 29 deg arc, measured first,
# swept the 50-robot column's tail 40 m across the hall and into the pillars); a bend that straightens is the string's
# disturbance without the sweep
ARC_WZ = -0.02
# a 100-robot column is 148.5 m long: it starts in a larger hall (world.floor_half_size) with its tail here
BIG_HALL = {100: (75.0, -95.0)}  # robots: (floor half size [m], tail start along the diagonal [m])


def string_path(arc: bool = False) -> list[dict]:
    """40 s: 0.4 m/s, speed-up to 0.7, a lane change to the left (0.3 m/s sideways for 5 s, heading
    kept), 0.7, slow-down to 0.4. ``arc`` (the 50- and 100-robot columns, issue 40): after the lane change, 5 s
    straight then a gentle arc at 0.7 m/s (``ARC_WZ`` for 5 s, and back for 5 s), then the slow-down."""
    if arc:
        return [
            {"duration_s": 5.0, "vx": 0.4},
            {"duration_s": 5.0, "vx": 0.7},
            {"duration_s": 5.0, "vx": 0.7, "vy": 0.3},
            {"duration_s": 5.0, "vx": 0.7},
            {"duration_s": 5.0, "vx": 0.7, "wz": ARC_WZ},
            {"duration_s": 5.0, "vx": 0.7, "wz": -ARC_WZ},
            {"duration_s": 10.0, "vx": 0.4},
        ]
    return [
        {"duration_s": 5.0, "vx": 0.4},
        {"duration_s": 5.0, "vx": 0.7},
        {"duration_s": 5.0, "vx": 0.7, "vy": 0.3},
        {"duration_s": 10.0, "vx": 0.7},
        {"duration_s": 5.0, "vx": 0.4},
        {"duration_s": 10.0, "vx": 0.4},
    ]


def string_column(n: int, topology: str = "predecessor", spacing: float = SPACING_M) -> FormationConfig:
    """R1 leads; R_{i+1} follows R_i ``spacing`` m behind. Up to 50 robots the leader starts where the 50-robot
    column's would; a longer column (``BIG_HALL``) starts with its tail further back, in a hall sized for it."""
    names = [f"R{i + 1}" for i in range(n)]
    th = np.deg2rad(HEADING_DEG)
    u, v = np.array([np.cos(th), np.sin(th)]), np.array([-np.sin(th), np.cos(th)])
    hall, tail = BIG_HALL.get(n, (None, TAIL_S))
    lead_s = tail + spacing * ((n if n in BIG_HALL else LONGEST) - 1)
    along, across, rot = START_OFFSET
    poses = {}
    for i, nm in enumerate(names):
        s, side = lead_s - spacing * i, (1.0 if i % 2 else -1.0)
        p = s * u + (0.0 if i == 0 else along) * u + (0.0 if i == 0 else side * across) * v
        poses[nm] = {
            "x": round(float(p[0]), 4),
            "y": round(float(p[1]), 4),
            "theta_deg": HEADING_DEG + (0.0 if i == 0 else side * rot),
        }
    doc = {
        "name": f"column-{n}" + ("-lp" if topology == "leader_predecessor" else ""),
        "robots": names,
        "edges": [
            {
                "leader": names[i],
                "follower": names[i + 1],
                "distance": spacing,
                "bearing_deg": 0.0,
                "heading_deg": 0.0,
            }
            for i in range(n - 1)
        ],
        "initial_poses": poses,
        "leader_path": string_path(arc=n >= ARC_FROM),
        "duration_s": 40.0,
        "topology": topology,
    }
    if hall is not None:
        doc["hall_half_size_m"] = hall
    return FormationConfig.model_validate(doc)


def shipped_files() -> dict[str, FormationConfig]:
    """``configs/formations/column_{10,20,50,100}.yaml`` and ``column_{10,20,50}_lp.yaml``."""
    out = {}
    for n in SIZES:
        for topology in ("predecessor", "leader_predecessor") if n in LP_SIZES else ("predecessor",):
            out[column_name(n, topology)] = string_column(n, topology)
    return out


def write_shipped(folder) -> list:
    """(Re)write the shipped column files: ``python -c "from repro.experiments.strings import write_shipped;
    write_shipped('configs/formations')"``."""
    from pathlib import Path

    from repro.experiments.formation import to_yaml

    written = []
    for name, f in shipped_files().items():
        lp = f.topology == "leader_predecessor"
        head = (
            "# Generated by "
            f"repro.experiments.strings.string_column({len(f.robots)}{', leader_predecessor' if lp else ''}) "
            "(issue 18):"
            f" {len(f.robots)} robots {SPACING_M} m apart\n# along the hall's diagonal, each following the "
            "robot ahead; the leader"
            f" speeds up, changes lane,{' drives a gentle arc,' if len(f.robots) >= ARC_FROM else ''} slows down; "
            "followers start 0.5 m / 20 deg off their slots.\n"
        )
        if f.hall_half_size_m is not None:
            length = SPACING_M * (len(f.robots) - 1)
            hall = 2 * f.hall_half_size_m
            head += f"# In a {hall:.0f} m hall (hall_half_size_m): the column is {length:.1f} m long.\n"
        if lp:
            head += "# Topology leader_predecessor: every follower also hears the root's broadcast pose and twist.\n"
        path = Path(folder) / f"{name}.yaml"
        atomic_write_text(path, to_yaml(f, head))
        written.append(path)
    return written


# ----------------------------------------------------------------------------- theory
def loop_delay_s(env_cfg: EnvConfig) -> float:
    return env_cfg.sensing.delay_s + 0.5 * env_cfg.world.control_dt


def predicted_hop_gain(
    env_cfg: EnvConfig,
    kp: float,
    ki: float = 0.0,
    kd: float = 0.0,
    kl: float = 0.0,
    leader_ki: float = 0.0,
    w=np.logspace(-2, 1.5, 2000),
) -> tuple[float, float]:
    """(peak |G(jw)|, the w where it peaks) of one hop on the linearised axis (module docstring).
    ``kl == leader_ki == 0``: predecessor following with the PID (kp, ki, kd); otherwise the
    leader-predecessor law with predecessor gain ``kp``."""
    s = 1j * w
    plant = 1.0 / (s * (env_cfg.robot.drive_time_constant * s + 1.0)) * np.exp(-s * loop_delay_s(env_cfg))
    if kl == 0.0 and leader_ki == 0.0:
        c = kp + ki / s + kd * s
        g = c * plant / (1.0 + c * plant)
    else:
        g = kp * plant / (1.0 + (kp + kl + leader_ki / s) * plant)
    k = int(np.argmax(np.abs(g)))
    return float(np.abs(g[k])), float(w[k])


# ----------------------------------------------------------------------------- tuning
TUNING_SEEDS = tuple(range(1000, 1002))  # consecutive: run_formation's episodes are seeds first, first + 1, ...
LOST_COST_M, RATIO_COST_M = 1.0, 0.1
LP_GRID = {"predecessor_kp": (0.5, 1.0, 2.0), "leader_kp": (0.0, 0.1, 0.3, 1.0), "leader_ki": (0.0, 0.05)}
OBS_GRID = {"kp": (0.5, 1.0, 2.0), "feedforward": (0.5, 0.8, 1.0)}


def score(summary: dict) -> float:
    ratio = summary["string_stability"]["last_over_first_mean"]
    return summary["distance_error_mean_m"] + LOST_COST_M * lost_total(summary) + RATIO_COST_M * max(0.0, ratio - 1.0)


def lp_candidate(kp: float, kl: float, ki: float) -> LeaderPredecessorConfig:
    ax = lambda v: {"x": v, "y": v, "z": v}
    return LeaderPredecessorConfig.model_validate(
        {"predecessor_kp": ax(kp), "leader_kp": ax(kl), "leader_ki": ax(ki), "feedforward": 1.0}
    )


def observer_candidate(base: ObserverPIDConfig, kp: float, ff: float) -> ObserverPIDConfig:
    axis = {"kp": kp, "ki": 0.0, "kd": 0.0}
    obs = {**base.observer.model_dump(), "feedforward": ff}
    return ObserverPIDConfig.model_validate({"x": axis, "y": axis, "z": axis, "observer": obs})


def tune(env_cfg: EnvConfig, which: str, observer_base: ObserverPIDConfig | None = None, progress=None):
    """Grid search for ``which`` (one of ``registry.STRING_REFERENCES``): (best config, grid rows)."""
    from repro.control.base import SafeController
    from repro.control.factory import make_observer
    from repro.control.string_pid import LeaderPredecessorPID
    from repro.envs import task as T

    grid, stop = [], T.normalize_action([0.0, 0.0, 0.0], env_cfg.robot)
    make: Callable[[dict], Any]
    build: Callable[[Any], Any]
    if which == registry.STRING_REFERENCES[0]:
        formation = string_column(20, "leader_predecessor")
        points = [dict(zip(LP_GRID, p, strict=True)) for p in itertools.product(*LP_GRID.values())]
        make = lambda p: lp_candidate(p["predecessor_kp"], p["leader_kp"], p["leader_ki"])
        build = lambda c: LeaderPredecessorPID(env_cfg, c)
    else:
        if observer_base is None:
            raise ValueError("tune: the observer's grid needs observer_base")
        formation = string_column(20)
        points = [dict(zip(OBS_GRID, p, strict=True)) for p in itertools.product(*OBS_GRID.values())]
        make = lambda p: observer_candidate(observer_base, p["kp"], p["feedforward"])
        build = lambda c: make_observer(env_cfg, c)
    for p in points:
        cand = make(p)
        s = run_formation(
            which,
            env_cfg,
            formation,
            TUNING_SEEDS[0],
            source="tuning",
            episodes=len(TUNING_SEEDS),
            make=lambda _topology, cand=cand: SafeController(build(cand), stop),
        )[1]
        grid.append(
            {
                **p,
                "score": round(score(s), 5),
                "distance_m": round(s["distance_error_mean_m"], 5),
                "last_over_first_mean": round(s["string_stability"]["last_over_first_mean"], 4),
                "lost": lost_total(s),
            }
        )
        if progress:
            progress()
    best = min(grid, key=lambda g: g["score"])
    return make(best), grid, formation.name


def write_config(path, which: str, cfg, grid: list[dict], formation: str, wall_s: float) -> None:
    import yaml

    best = min(grid, key=lambda g: g["score"])
    doc = cfg.model_dump()
    doc["tuning"] = {
        "procedure": "repro tune string (repro/experiments/strings.py): grid "
        f"{LP_GRID if which == registry.STRING_REFERENCES[0] else OBS_GRID} "
        f"on {formation}, tuning seeds {list(TUNING_SEEDS)} (no evaluation uses them), score = column mean distance "
        f"error + {LOST_COST_M} m per lost follower + {RATIO_COST_M} m per unit of last/first mean ratio above 1",
        "best": dict(best),
        "grid": grid,
        "git_commit": git_commit(),
        "wall_time_s": round(wall_s, 1),
        "command": "repro tune string",
    }
    lp_name, obs_name = registry.STRING_REFERENCES
    head = {
        lp_name: "# A reference, not a paper controller: pid_leader_predecessor (repro/control/string_pid.py), "
        "for the\n"
        "# leader_predecessor topology: own-leader and root-slot feedback, the root's broadcast twist fed forward.\n",
        obs_name: "# A reference, not a paper controller: pid_observer_string, the observer PID "
        "(repro/control/observer.py)\n"
        "# re-tuned for long columns under the paper's predecessor topology: no integral, partial feedforward.\n",
    }[which]
    atomic_write_text(
        path,
        head
        + "# Written by `repro tune string`; the procedure and the whole grid are under `tuning`.\n"
        + yaml.safe_dump(doc, sort_keys=False, width=120),
    )


def run(env_cfg: EnvConfig, which: str, path, observer_base: ObserverPIDConfig | None = None, progress=None) -> dict:
    t0 = time.perf_counter()
    cfg, grid, formation = tune(env_cfg, which, observer_base, progress)
    write_config(path, which, cfg, grid, formation, time.perf_counter() - t0)
    return min(grid, key=lambda g: g["score"])


# ----------------------------------------------------------------------------- results
def theory(env_cfg: EnvConfig) -> dict[str, dict]:
    """Per controller with a linear form: the predicted per-hop peak gain (lateral axis) and where it peaks."""
    from repro.config import load_leader_predecessor_config, load_pid_config

    out = {}
    for name in (registry.PAPER_PID, registry.TUNED_PID):
        g = load_pid_config(registry.get(name).pid_path).y
        peak, w = predicted_hop_gain(env_cfg, g.kp, g.ki, g.kd)
        out[name] = {
            "peak": peak,
            "w_rad_s": w,
            "form": f"PID kp {g.kp:g}, ki {g.ki:g}, kd {g.kd:g} on the predecessor",
        }
    lp = load_leader_predecessor_config(registry.get(registry.STRING_REFERENCES[0]).pid_path)
    peak, w = predicted_hop_gain(env_cfg, lp.predecessor_kp.y, kl=lp.leader_kp.y, leader_ki=lp.leader_ki.y)
    out[registry.STRING_REFERENCES[0]] = {
        "peak": peak,
        "w_rad_s": w,
        "form": f"kp {lp.predecessor_kp.y:g} on the predecessor, "
        f"kl {lp.leader_kp.y:g}, ki {lp.leader_ki.y:g} on the root slot, root twist fed forward",
    }
    return out


def column_name(n: int, topology: str = "predecessor") -> str:
    """The stem of a shipped column file: ``column_{n}``, ``column_{n}_lp`` under ``leader_predecessor``."""
    return f"column_{n}" + ("_lp" if topology == "leader_predecessor" else "")


def column_summaries(results, formation: str) -> dict[str, dict]:
    """controller -> summary of ``results/formations/<formation>/<controller>/summary.json`` (registry order)."""
    from pathlib import Path

    return controller_summaries(Path(results) / "formations" / formation)


def lost_total(summary: dict) -> int:
    """Followers lost, summed over a summary's episodes."""
    return sum(len(x) for x in summary.get("lost_followers", []))


def meets_bar(summary: dict) -> bool:
    """Issue 18's bar for one controller on one column: no follower lost in any episode, last/first mean <= 2,
    column mean <= 0.3 m."""
    return (
        lost_total(summary) == 0
        and summary["string_stability"]["last_over_first_mean"] <= 2.0
        and summary["distance_error_mean_m"] <= 0.3
    )


def figure(results, env_cfg: EnvConfig, n: int = LONGEST):
    """``results/formations/strings.png``: the n-robot columns under both topologies, the longest column (issue 40),
    and the theory."""
    from pathlib import Path

    from repro.viz.figures import string_figure

    panels = {f: column_summaries(results, f) for f in (f"column_{n}", f"column_{n}_lp", f"column_{SIZES[-1]}")}
    panels = {f: s for f, s in panels.items() if s}
    if not panels:
        return None
    th = {c: r["peak"] for c, r in theory(env_cfg).items()}
    return string_figure(
        panels,
        th,
        Path(results) / "formations" / "strings.png",
        f"String stability: {n}- and {SIZES[-1]}-robot columns, {SPACING_M} m apart (3 episodes each; means)",
    )
