"""One rollout function for every experiment, and the :class:`Trace` it returns.

``rollout(env, controllers, seed)`` runs one episode of any environment built on the
simulation core (``LeaderFollowerEnv``: one follower; ``FormationEnv``: F followers) and
records everything from what ``reset`` and ``step`` return -- nothing reaches into the world.
Recording, figures and summaries are functions of the trace; the rollout itself never records
anything, so recording cannot change what is measured. Latency is each controller's own time
(observation in -> action out), measured with ``perf_counter_ns`` around ``act``.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from repro.io import atomic_write_bytes
from repro.sim.kinematics import slot_pose


@dataclass
class Trace:
    """A formation trace: everything a recording, a figure or a summary needs, as plain arrays.

    Robot 0 is the root leader. Per-follower quantities are dicts keyed by follower name."""

    experiment: str
    controller: str
    seed: int
    names: list[str]
    leader_of: dict[str, str]  # follower -> its leader
    desired: dict[str, np.ndarray]  # follower -> desired relative pose (3,)
    times: np.ndarray  # (T+1,)
    poses: np.ndarray  # (T+1, N, 3)
    wheel_angles: np.ndarray  # (T+1, N, 4)
    relative: dict[str, np.ndarray]  # (T+1, 3)
    distance_error: dict[str, np.ndarray]  # (T+1,)
    angle_error: dict[str, np.ndarray]  # (T+1,) rad
    commands: dict[str, np.ndarray]  # (T, 3) follower twist sent to the drives
    achieved: dict[str, np.ndarray]  # (T+1, 3) follower body twist measured
    latency_ns: dict[str, np.ndarray]  # (T,) controller time per step
    leader_modes: list[str] = field(default_factory=list)  # (T+1,)
    meta: dict = field(default_factory=dict)
    # follower -> {name: (T,)} what a controller reports of itself per step (``telemetry()``): e.g. the adaptive
    # observer's delay estimate, a residual's base command and residual; empty for controllers that report nothing
    telemetry: dict[str, dict[str, np.ndarray]] = field(default_factory=dict)
    # follower -> {"packet_age_s": (T+1,) the true age of the measurement in use, "burst_bad": (T+1,) the loss
    # channel's state} (the link, issue 39); the link's scheduled events are in meta["link_events"]
    link: dict[str, dict[str, np.ndarray]] = field(default_factory=dict)

    @property
    def followers(self) -> list[str]:
        return list(self.leader_of)

    def slots(self, follower: str) -> np.ndarray:
        """(T+1, 3) world pose where ``follower`` should be, given its leader's pose at each step."""
        li = self.names.index(self.leader_of[follower])
        return np.array([slot_pose(p, self.desired[follower]) for p in self.poses[:, li]])


class _Recorder:
    """Collects the per-step info dicts of one episode into arrays."""

    def __init__(self, names: list[str], followers: list[str]):
        self.names, self.followers = names, followers
        self.fidx = [names.index(f) for f in followers]
        self.rows: dict[str, list] = {
            k: [] for k in ("time", "poses", "wheels", "rel", "dist", "ang", "ach", "mode", "cmd", "age", "bad")
        }

    def add(self, info: dict, with_command: bool) -> None:
        r = self.rows
        r["time"].append(float(info["time"]))
        r["poses"].append(np.asarray(info["poses"], float))
        r["wheels"].append(np.asarray(info["wheel_angles"], float))
        r["rel"].append(np.asarray(info["relative_pose"], float).reshape(-1, 3))
        r["dist"].append(np.atleast_1d(info["distance_error"]).astype(float))
        r["ang"].append(np.atleast_1d(info["angle_error"]).astype(float))
        r["ach"].append(np.asarray(info["twists"], float)[self.fidx])
        r["mode"].append(info["leader_mode"])
        if "packet_age_s" in info:
            r["age"].append(np.atleast_1d(info["packet_age_s"]).astype(float))
            r["bad"].append(np.atleast_1d(info["link_bad"]).astype(bool))
        if with_command:
            r["cmd"].append(np.asarray(info["follower_command"], float).reshape(-1, 3))

    def per_follower(self, key: str) -> dict[str, np.ndarray]:
        a = np.array(self.rows[key])
        return {f: a[:, e] for e, f in enumerate(self.followers)}


def rollout(
    env: Any,
    controllers: Any,
    seed: int,
    experiment: str = "random-motion",
    options: dict | None = None,
    name: str | None = None,
) -> Trace:
    """One episode: ``controllers`` is one controller (used for every follower, each with its own
    copy of the state: pass a list for several followers) or a list, one per follower."""
    followers = list(env.follower_names)
    ctrls = controllers if isinstance(controllers, (list, tuple)) else [controllers]
    if len(ctrls) != len(followers):
        raise ValueError(f"need one controller per follower ({len(followers)}), got {len(ctrls)}")
    obs, info = env.reset(seed=seed, options=options)
    single = np.ndim(obs) == 1
    obs = np.atleast_2d(obs)
    desired = env.desired if isinstance(env.desired, dict) else {followers[0]: np.asarray(env.desired)}
    for f, c in zip(followers, ctrls, strict=True):
        c.reset()
        if (set_slot := _method_of(c, "set_slot")) is not None:  # a controller that reads its slot (formation file)
            set_slot(desired[f])
    rec = _Recorder(list(env.robot_names), followers)
    rec.add(info, with_command=False)
    rewards, lat, clipped = [], [], 0
    reporters = [_method_of(c, "telemetry") for c in ctrls]
    # a packet's age from its stamp goes to the controllers that read it (registry: reads_stamp), and to no other
    stamp_readers = [_method_of(c, "read_stamp") for c in ctrls]
    tel: list[list[dict]] = [[] for _ in ctrls]
    while True:
        actions, row = [], []
        for j, (c, o) in enumerate(zip(ctrls, obs, strict=True)):
            if stamp_readers[j] is not None:
                stamp_readers[j](float(np.atleast_1d(info["stamp_age_s"])[j]))
            t0 = time.perf_counter_ns()
            actions.append(c.act(o))
            row.append(time.perf_counter_ns() - t0)
            clipped += int(getattr(c, "flags", {}).get("obs_clipped", False))
            if reporters[j] is not None:
                tel[j].append(reporters[j]())
        lat.append(row)
        obs, r, terminated, truncated, info = env.step(actions[0] if single else np.stack(actions))
        obs = np.atleast_2d(obs)
        rewards.append(r)
        rec.add(info, with_command=True)
        if terminated or truncated:
            break
    lat_arr = np.array(lat, dtype=np.int64)
    motion = getattr(env, "motion", None) or getattr(env, "fixed_motion", None)
    sensing = getattr(getattr(env, "cfg", None), "sensing", None)
    events = [e.model_dump() for e in sensing.events] if sensing is not None else []
    link = (
        {f: {"packet_age_s": rec.per_follower("age")[f], "burst_bad": rec.per_follower("bad")[f]} for f in followers}
        if rec.rows["age"]
        else {}
    )
    return Trace(
        experiment,
        name or ctrls[0].name,
        seed,
        list(env.robot_names),
        dict(env.leader_of),
        desired,
        np.array(rec.rows["time"]),
        np.array(rec.rows["poses"]),
        np.array(rec.rows["wheels"]),
        rec.per_follower("rel"),
        rec.per_follower("dist"),
        rec.per_follower("ang"),
        rec.per_follower("cmd"),
        rec.per_follower("ach"),
        {f: lat_arr[:, e] for e, f in enumerate(followers)},
        list(rec.rows["mode"]),
        {
            "episode_return": float(np.sum(rewards)),
            "terminated": bool(terminated),
            "obs_clipped_steps": clipped,
            "leader_mode": getattr(motion, "mode", ""),
            "leader_speed_limit": getattr(motion, "speed_limit", float("nan")),
            **({"link_events": events} if events else {}),
        },
        {f: {k: np.array([r[k] for r in tel[e]]) for k in tel[e][0]} for e, f in enumerate(followers) if tel[e]},
        link,
    )


def _method_of(controller: Any, name: str) -> Any:
    """The method ``name`` of a controller or of the one it wraps (``SafeController.inner``), or None."""
    c = controller
    while c is not None:
        if hasattr(c, name):
            return getattr(c, name)
        c = getattr(c, "inner", None)
    return None


# ----------------------------------------------------------------------------- evaluation-episode file
# Training writes its evaluation episodes beside its log (``repro train``); the training recording reads them.
EVAL_ROLLOUTS = "eval_rollouts.npz"  # the evaluation episodes' poses and errors, for `repro train --record`
ROLLOUTS_KEPT = 2  # evaluation episodes kept per evaluation


def save_eval_rollouts(path: Path, env_steps: int, traces: list) -> None:
    """Append this evaluation's first episodes (poses, times, distance errors) to ``path`` (atomic rewrite)."""
    old = load_eval_rollouts(path, below=env_steps)
    new = old + [
        {
            "env_steps": env_steps,
            "episode": k,
            "times": t.times,
            "poses": t.poses,
            "distance_error": t.distance_error["follower"],
            "desired": t.desired["follower"],
        }
        for k, t in enumerate(traces[:ROLLOUTS_KEPT])
    ]
    arrays = {}
    for i, r in enumerate(new):
        for key in ("times", "poses", "distance_error", "desired"):
            arrays[f"{i}_{key}"] = np.asarray(r[key])
        arrays[f"{i}_meta"] = np.array([r["env_steps"], r["episode"]])

    def write(tmp: str) -> None:
        with open(tmp, "wb") as fh:  # a handle: savez would append .npz to the temporary file's name
            np.savez_compressed(fh, allow_pickle=False, **arrays)

    atomic_write_bytes(path, write)


def load_eval_rollouts(path: Path, below: int | None = None) -> list[dict]:
    """The saved evaluation episodes (only those from before env step ``below``, e.g. after a resume)."""
    path = Path(path)
    if not path.is_file():
        return []
    z = np.load(path)
    out = []
    for i in range(len([k for k in z.files if k.endswith("_meta")])):
        steps, ep = (int(v) for v in z[f"{i}_meta"])
        if below is None or steps < below:
            out.append(
                {
                    "env_steps": steps,
                    "episode": ep,
                    "times": z[f"{i}_times"],
                    "poses": z[f"{i}_poses"],
                    "distance_error": z[f"{i}_distance_error"],
                    "desired": z[f"{i}_desired"],
                }
            )
    return out
