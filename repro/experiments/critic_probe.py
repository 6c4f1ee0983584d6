"""Diagnostic: where does a trained asymmetric-critic RSAC's actor sit relative to its critic's optimum?

``python -m repro.experiments.critic_probe [CHECKPOINT_DIR]`` (default ``checkpoints/rsac/seed0``),
which must hold ``resume.pt``: the critic is saved only there, and ``resume.pt`` is not in git (it
holds the replay buffer); retrain with the command in the folder's ``policy.json`` to get it. Drives the leader
straight at
1.0 m/s (seed 1), runs the deterministic actor, and at steps 150 and 199 scans the critic's Q over
+-0.3 (normalised, within [-1, 1]) of each action component around the actor's mean. Prints and writes
``results/diagnostics/critic_probe_<run>_<seed>.json``: the actor's action and pre-squash std, the critic's
argmax per component, and Q's range over the scan (RESULTS.md, "What the critic reads").
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from repro import registry


def probe(checkpoint: Path, speed: float = 1.0, steps=(150, 199)) -> dict:
    import torch

    torch.set_num_threads(1)
    from repro.config import TrainConfig, load_env_config
    from repro.envs.core import FormationCore
    from repro.envs.leader_follower import LeaderFollowerEnv
    from repro.io import REPO_ROOT, read_json
    from repro.learn.run_folder import load_tensors
    from repro.learn.state import make_agent
    from repro.sim.leader import CallableMotion

    meta = read_json(checkpoint / "policy.json")
    cfg = TrainConfig.model_validate(meta["train_config"])
    agent = make_agent(cfg, 0, 3, 3, FormationCore.PRIVILEGED_DIM)
    agent.load_state_dict(load_tensors(checkpoint / "resume.pt", required=("agent",))["agent"])
    env = LeaderFollowerEnv(
        load_env_config(REPO_ROOT / "configs" / "env.yaml"), leader_motion=CallableMotion(lambda t: (speed, 0.0, 0.0))
    )
    obs, _ = env.reset(seed=1)
    hc, rows = None, {}
    for k in range(max(steps) + 1):
        stored = np.concatenate([obs, env.privileged_state()]).astype(np.float32)
        with torch.no_grad():
            x = torch.from_numpy(np.asarray(obs, np.float32)).view(1, 1, -1)
            z, hc_next = agent.actor.trunk(x, hc)
            h = agent.actor.post(z)
            mean = agent.actor.head.mean(h)
            std = agent.actor.head.log_std(h).clamp(-20, 2).exp()
            a = torch.tanh(mean).view(-1).numpy()
        hc = hc_next
        if k in steps:
            per = {}
            for dim, name in enumerate(("vx", "vy", "wz")):
                grid = np.linspace(max(-1.0, a[dim] - 0.3), min(1.0, a[dim] + 0.3), 61)  # valid actions only
                acts = np.repeat(a[None], 61, 0)
                acts[:, dim] = grid
                feat = torch.from_numpy(stored).view(1, -1).repeat(61, 1)
                with torch.no_grad():
                    q1, q2 = agent.critic.q(agent.critic.features(feat), torch.from_numpy(acts.astype(np.float32)))
                q = torch.min(q1, q2).numpy()
                per[name] = {
                    "actor": float(a[dim]),
                    "critic_argmax": float(grid[q.argmax()]),
                    "q_at_actor": float(q[int(np.argmin(np.abs(grid - a[dim])))]),
                    "q_min": float(q.min()),
                    "q_max": float(q.max()),
                }
            rows[str(k)] = {
                "action": per,
                "pre_squash_std": std.view(-1).numpy().round(4).tolist(),
                "error_xy_m_theta_deg": [float(obs[1] * 3.0), float(obs[2] * 3.0), float(np.rad2deg(obs[0] * np.pi))],
            }
        obs, _, _, _, _ = env.step(a)
    return {"checkpoint": str(checkpoint), "speed": speed, "steps": rows}


def main(argv: list[str]) -> None:
    from repro.io import REPO_ROOT, write_json

    ck = Path(argv[0]) if argv else registry.get(registry.DEFAULT_CONTROLLER).checkpoint()
    assert ck is not None  # the default controller is a policy
    res = probe(ck)
    write_json(res, REPO_ROOT / "results" / "diagnostics" / f"critic_probe_{ck.parent.name}_{ck.name}.json")
    for k, r in res["steps"].items():
        print(f"step {k}: std {r['pre_squash_std']}, error {np.round(r['error_xy_m_theta_deg'], 3).tolist()}")
        for n, v in r["action"].items():
            print(
                f"  {n}: actor {v['actor']:+.3f}  critic argmax {v['critic_argmax']:+.3f}  "
                f"Q {v['q_min']:.1f}..{v['q_max']:.1f} (at actor {v['q_at_actor']:.1f})"
            )


if __name__ == "__main__":
    main(sys.argv[1:])
