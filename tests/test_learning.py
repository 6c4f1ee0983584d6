"""Learning works: a short SAC-MLP run on an easy setting beats a random policy; resume continues."""

import json
from pathlib import Path

import numpy as np
import pytest

from repro.config import EnvConfig, LeaderConfig, TaskConfig, eval_env_config, load_train_config
from repro.envs.leader_follower import LeaderFollowerEnv
from repro.learn.collect import evaluate
from repro.learn.train import train

EASY = EnvConfig(leader=LeaderConfig(modes=["straight"], speed_min=0.1, speed_max=0.3), task=TaskConfig(episode_s=10.0))


class RandomController:
    name = "random"

    def __init__(self):
        self.rng = np.random.default_rng(0)

    def reset(self):
        pass

    def act(self, obs):
        return self.rng.uniform(-1, 1, 3)


@pytest.mark.slow
def test_sac_smoke_training_beats_random(tmp_path):
    cfg = load_train_config("configs/train/sac.yaml").model_copy(
        update={
            "total_steps": 3000,
            "warmup_steps": 500,
            "eval_every_steps": 3000,
            "eval_episodes": 3,
            "eval_max_speed": 0.3,
            "updates_per_step": 1.0,
            "batch_size": 128,  # a smoke budget learns per update: 2,500 updates of 128
            "torch_threads": 1,
        }
    )  # one thread: the result must not depend on how busy the machine is
    res = train(cfg, EASY, 0, tmp_path, progress=False)
    env = LeaderFollowerEnv(eval_env_config(EASY), max_speed=0.3)
    rand = evaluate(RandomController(), env, [900_000 + i for i in range(3)])  # same eval seeds as training's
    # 3000 steps is a smoke budget: it must beat random clearly, not solve the task
    assert res.final_eval["eval_return"] > rand["eval_return"] + 10.0
    assert res.final_eval["eval_distance_error_m"] < 0.7 * rand["eval_distance_error_m"]
    meta = json.loads((tmp_path / "policy.json").read_text())
    for key in ("git_commit", "seed", "wall_time_s", "final", "train_config", "env_config", "command"):
        assert key in meta


def test_rsac_resume_continues_from_checkpoint(tmp_path):
    cfg = load_train_config("configs/train/rsac.yaml").model_copy(
        update={
            "total_steps": 300,
            "warmup_steps": 100,
            "eval_every_steps": 150,
            "eval_episodes": 1,
            "batch_size": 4,
            "num_envs": 1,
            "torch_threads": 1,
        }
    )  # one pair: 8 pairs' first round of 100-step episodes would already pass the longer budget
    train(cfg, EASY, 1, tmp_path, progress=False)
    rows = [json.loads(l) for l in (tmp_path / "log.jsonl").read_text().splitlines()]
    longer = cfg.model_copy(update={"total_steps": 450})
    res = train(longer, EASY, 1, tmp_path, resume=True, progress=False)
    rows2 = [json.loads(l) for l in (tmp_path / "log.jsonl").read_text().splitlines()]
    assert rows2[: len(rows)] == rows  # history kept
    assert res.env_steps >= 450 and rows2[-1]["episode"] == len(rows2) - 1


@pytest.mark.slow
@pytest.mark.long
def test_our_sac_solves_pendulum():
    """Outside sanity check of the SAC update on a standard task (gymnasium Pendulum-v1)."""
    import gymnasium as gym
    import torch

    from repro.learn.buffer import EpisodeReplayBuffer
    from repro.learn.sac import SACAgent

    torch.set_num_threads(1)
    env = gym.make("Pendulum-v1")
    agent = SACAgent(3, 1, recurrent=False, hidden=64, seed=0)
    buf, rng, steps = EpisodeReplayBuffer(100_000, 3, 1), np.random.default_rng(0), 0
    for ep in range(25):  # 5,000 steps (measured: -90 on the 3 evaluation episodes; 6,000 gave the same verdict)
        o, _ = env.reset(seed=ep)
        agent.reset_state()
        obs, acts, rews = [o], [], []
        while True:
            a = (
                rng.uniform(-1, 1, 1).astype(np.float32)
                if steps < 1000
                else agent.act(o.astype(np.float32), deterministic=False)
            )
            o, r, term, trunc, _ = env.step(2 * a)
            obs.append(o), acts.append(a), rews.append(r)
            steps += 1
            if steps >= 1000:
                agent.update(buf.sample(64, 1, 0, rng))
            if term or trunc:
                break
        buf.add(np.array(obs), np.array(acts), np.array(rews), term)
    returns = []
    for ep in range(3):
        o, _ = env.reset(seed=1000 + ep)
        agent.reset_state()
        total, done = 0.0, False
        while not done:
            o, r, term, trunc, _ = env.step(2 * agent.act(o.astype(np.float32), deterministic=True))
            total += r
            done = term or trunc
        returns.append(total)
    assert np.mean(returns) > -400, returns  # a random policy scores about -1,200


@pytest.mark.slow
@pytest.mark.parametrize("algo", ["rsac", "sac", "rsac_prev_action"])
def test_shipped_weights_reproduce_their_recorded_evaluation(algo):
    """policy_best.pt re-run on the training-time evaluation gives the numbers its policy.json records."""
    from repro.io import REPO_ROOT
    from repro.learn.policy import load_policy

    folder = REPO_ROOT / "checkpoints" / algo / "seed0"
    meta = json.loads((folder / "policy.json").read_text())
    env_cfg = EnvConfig.model_validate(meta["env_config"])
    tc = meta["train_config"]
    env = LeaderFollowerEnv(eval_env_config(env_cfg), max_speed=tc["eval_max_speed"])
    got = evaluate(load_policy(folder), env, meta["eval_seeds"])
    want = meta["best"]
    assert got["eval_distance_error_m"] == pytest.approx(want["eval_distance_error_m"], abs=0.01)
    assert got["eval_angle_error_deg"] == pytest.approx(want["eval_angle_error_deg"], abs=0.5)
    assert got["eval_return"] == pytest.approx(want["eval_return"], abs=1.0)


def test_a_checkpoint_may_name_the_last_weights_of_a_run(tmp_path):
    """``--checkpoint RUN/policy_final.pt`` loads the run's last weights (RUN means its best)."""
    import hashlib
    import shutil

    import torch

    from repro.control.factory import checkpoint_sha1
    from repro.learn.policy import load_policy
    from repro.learn.run_folder import load_tensors, save_tensors

    src = Path("checkpoints/rsac/seed0")
    for f in ("policy.json", "policy_best.pt"):
        shutil.copy(src / f, tmp_path / f)
    sd = load_tensors(src / "policy_best.pt", required=("actor",))
    save_tensors({"actor": {k: v + 0.01 for k, v in sd["actor"].items()}}, tmp_path / "policy_final.pt")
    best, final = load_policy(tmp_path), load_policy(tmp_path / "policy_final.pt")
    w = "head.mean.weight"
    assert torch.equal(best.actor.state_dict()[w].float(), sd["actor"][w])  # deployed actors run in float64
    assert torch.allclose(final.actor.state_dict()[w].float(), sd["actor"][w] + 0.01)
    assert (
        checkpoint_sha1("rsac", tmp_path / "policy_final.pt")
        == hashlib.sha1((tmp_path / "policy_final.pt").read_bytes()).hexdigest()
    )
