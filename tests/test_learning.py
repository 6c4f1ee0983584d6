"""Learning works: a short SAC-MLP run on an easy setting beats a random policy; resume continues."""
import json

import numpy as np
import pytest

from repro.config import EnvConfig, LeaderConfig, TaskConfig, load_train_config
from repro.envs.leader_follower import LeaderFollowerEnv
from repro.learn.train import eval_env_config, evaluate, train

EASY = EnvConfig(leader=LeaderConfig(modes=["straight"], speed_min=0.1, speed_max=0.3),
                 task=TaskConfig(episode_s=10.0))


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
    cfg = load_train_config("configs/train/sac.yaml").model_copy(update={
        "total_steps": 3000, "warmup_steps": 500, "eval_every_steps": 3000, "eval_episodes": 3, "eval_max_speed": 0.3})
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
    cfg = load_train_config("configs/train/rsac.yaml").model_copy(update={
        "total_steps": 300, "warmup_steps": 100, "eval_every_steps": 150, "eval_episodes": 1, "batch_size": 4})
    train(cfg, EASY, 1, tmp_path, progress=False)
    rows = [json.loads(l) for l in (tmp_path / "log.jsonl").read_text().splitlines()]
    longer = cfg.model_copy(update={"total_steps": 450})
    res = train(longer, EASY, 1, tmp_path, resume=True, progress=False)
    rows2 = [json.loads(l) for l in (tmp_path / "log.jsonl").read_text().splitlines()]
    assert rows2[: len(rows)] == rows  # history kept
    assert res.env_steps >= 450 and rows2[-1]["episode"] == len(rows2) - 1
