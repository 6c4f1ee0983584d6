"""Multi-agent faces of the simulation core (issue 18).

- :class:`FormationParallelEnv` -- a formation as a PettingZoo ``ParallelEnv``: one agent per
  follower robot (named as in the formation config), each with its own observation (Eq. 9, or the
  9 columns of the ``leader_predecessor`` topology), action (Eq. 10) and reward (Eq. 11) against
  its own leader. An agent whose relative pose leaves the bounds is terminated (with
  ``task.terminate_on_bounds``) and its robot stops; the rest drive on. All are truncated at the
  formation's duration. ``state()`` is the privileged simulator state (training-only critics).
- :class:`LeaderFollowerVectorEnv` -- the K-pair scene as a Gymnasium ``VectorEnv``:
  ``gym.make_vec("repro/LeaderFollower-v0", num_envs=K, vectorization_mode="vector_entry_point")``
  steps K pairs in one SAPIEN scene (one physics step for all), with next-step autoreset (Gymnasium's
  default): the step after a pair's episode ends returns that pair's first observation of a new
  episode, reward 0 and no termination, and ignores its action.
"""

from __future__ import annotations

import functools
from pathlib import Path
from typing import Any, ClassVar

import gymnasium as gym
import numpy as np

from repro.config import CONFIG_DIR, EnvConfig, FormationConfig, load_env_config, load_formation_config
from repro.envs import task as T
from repro.envs.formation import FormationEnv, VecLeaderFollowerEnv
from repro.extras import require

require("pettingzoo", "the PettingZoo environment (repro.envs.FormationParallelEnv)")
from pettingzoo import ParallelEnv  # noqa: E402 -- after the one-line check that it is installed


class FormationParallelEnv(ParallelEnv):
    """A formation config (or its YAML path) as a PettingZoo parallel environment."""

    metadata: ClassVar[dict] = {"name": "repro_formation_v0", "render_modes": [], "is_parallelizable": True}

    def __init__(self, formation: FormationConfig | str | Path, env_config: EnvConfig | str | Path | None = None):
        source = str(formation) if not isinstance(formation, FormationConfig) else "formation"
        form = formation if isinstance(formation, FormationConfig) else load_formation_config(formation)
        env_cfg = (
            env_config if isinstance(env_config, EnvConfig) else load_env_config(env_config or CONFIG_DIR / "env.yaml")
        )
        self.terminate_on_bounds = env_cfg.task.terminate_on_bounds
        # the whole-formation env never ends the episode for one follower: agents end one by one here
        cfg = env_cfg.model_copy(update={"task": env_cfg.task.model_copy(update={"terminate_on_bounds": False})})
        self.formation_env = FormationEnv(cfg, form, source)
        self.possible_agents = list(self.formation_env.follower_names)
        self.agents: list[str] = []
        self._row = {a: k for k, a in enumerate(self.possible_agents)}
        self._obs_space = gym.spaces.Box(-1.0, 1.0, (self.formation_env.core.obs_dim,), np.float32)
        self._act_space = {a: gym.spaces.Box(-1.0, 1.0, (3,), np.float32) for a in self.possible_agents}
        self._stop = T.normalize_action([0.0, 0.0, 0.0], cfg.robot).astype(np.float32)
        self._stopped: set[str] = set()
        core = self.formation_env.core
        self.state_space = gym.spaces.Box(
            -np.inf, np.inf, (len(self.possible_agents) * core.privileged_dim,), np.float32
        )

    @functools.cache  # noqa: B019 -- PettingZoo's documented idiom; one env lives as long as its spaces
    def observation_space(self, agent: str) -> gym.spaces.Box:
        return self._obs_space

    def action_space(self, agent: str) -> gym.spaces.Box:
        return self._act_space[agent]

    def reset(self, seed: int | None = None, options: dict | None = None) -> tuple[dict, dict]:
        obs, info = self.formation_env.reset(
            seed=seed, options={k: v for k, v in (options or {}).items() if k == "leader_motion"}
        )
        if seed is not None:
            for k, a in enumerate(self.possible_agents):
                self._act_space[a].seed(seed + k)
        self.agents = list(self.possible_agents)
        self._stopped = set()
        return {a: obs[self._row[a]] for a in self.agents}, {a: self._agent_info(info, a) for a in self.agents}

    def step(self, actions: dict[str, np.ndarray]) -> tuple[dict, dict, dict, dict, dict]:
        act = np.tile(self._stop, (len(self.possible_agents), 1))
        for a, u in actions.items():
            if a in self.agents:
                act[self._row[a]] = np.asarray(u, np.float32).reshape(3)
        obs, _, _, truncated, info = self.formation_env.step(act)
        live = list(self.agents)
        rewards = {a: float(info["follower_reward"][self._row[a]]) for a in live}
        terms = {a: bool(self.terminate_on_bounds and info["follower_out_of_bounds"][self._row[a]]) for a in live}
        truncs = {a: bool(truncated) for a in live}
        out_obs = {a: obs[self._row[a]] for a in live}
        infos = {a: self._agent_info(info, a) for a in live}
        self.agents = [a for a in live if not (terms[a] or truncs[a])]
        return out_obs, rewards, terms, truncs, infos

    def _agent_info(self, info: dict, agent: str) -> dict:
        k = self._row[agent]
        return {
            "leader": self.formation_env.leader_of[agent],
            "distance_error": float(info["distance_error"][k]),
            "angle_error": float(info["angle_error"][k]),
            "time": info["time"],
        }

    def state(self) -> np.ndarray:
        return self.formation_env.core.privileged_state().reshape(-1)

    def render(self) -> None:
        return None

    def close(self) -> None:
        pass


class LeaderFollowerVectorEnv(gym.vector.VectorEnv):
    """K leader-follower pairs in one SAPIEN scene behind Gymnasium's vector API (next-step autoreset).

    Episode ``j`` of pair ``k`` after ``reset(seed=s)`` is drawn from seed ``s + k + num_envs * j``;
    without a seed the pairs draw from a seed sequence of their own."""

    metadata = {"render_modes": [], "autoreset_mode": gym.vector.AutoresetMode.NEXT_STEP}  # noqa: RUF012 -- an instance attribute in gymnasium

    def __init__(
        self,
        num_envs: int = 8,
        env_config: EnvConfig | str | Path | None = None,
        max_speed: float | None = None,
        **kwargs: Any,
    ) -> None:
        env_cfg = (
            env_config if isinstance(env_config, EnvConfig) else load_env_config(env_config or CONFIG_DIR / "env.yaml")
        )
        self.pairs = VecLeaderFollowerEnv(env_cfg, int(num_envs), max_speed)
        self.num_envs = int(num_envs)
        self.render_mode = None
        self.single_observation_space = self.pairs.single_observation_space
        self.single_action_space = self.pairs.single_action_space
        self.observation_space = gym.vector.utils.batch_space(self.single_observation_space, self.num_envs)
        self.action_space = gym.vector.utils.batch_space(self.single_action_space, self.num_envs)
        self._base = 0
        self._episodes = np.zeros(self.num_envs, dtype=np.int64)
        self._autoreset = np.zeros(self.num_envs, dtype=bool)
        self._obs = np.zeros((self.num_envs, 3), np.float32)
        self._stop = T.normalize_action([0.0, 0.0, 0.0], self.pairs.cfg.robot)

    def _restart(self, ks: np.ndarray) -> np.ndarray:
        """Start each listed pair's next episode (seed scheme above); (num_envs, 3) observations, fresh at ``ks``."""
        self._episodes[ks] += 1
        return self.pairs.reset_pairs([int(k) for k in ks], [self._seed(int(k)) for k in ks]).astype(np.float32)

    def _seed(self, k: int) -> int:
        return int(self._base + k + self.num_envs * self._episodes[k])

    def reset(self, *, seed: int | None = None, options: dict | None = None) -> tuple[np.ndarray, dict]:
        super().reset(seed=seed)
        self._base = int(seed) if seed is not None else int(self.np_random.integers(2**31 - 1))
        if seed is not None:
            self.action_space.seed(seed)
        self._episodes[:] = 0
        self._autoreset[:] = False
        ks = list(range(self.num_envs))
        self._obs = self.pairs.reset_pairs(ks, [self._seed(k) for k in ks]).astype(np.float32)
        return self._obs.copy(), {}

    def step(self, actions: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, dict]:
        actions = np.asarray(actions, np.float32).reshape(self.num_envs, 3).copy()
        again = np.flatnonzero(self._autoreset)
        actions[again] = self._stop  # a pair that ended last step stands still until its reset below
        obs, reward, terminated, truncated, _ = self.pairs.step(actions)
        obs = obs.astype(np.float32)
        if again.size:
            obs[again] = self._restart(again)[again]
            reward[again], terminated[again], truncated[again] = 0.0, False, False
        self._autoreset = terminated | truncated
        self._obs = obs
        return obs.copy(), reward.astype(np.float64), terminated.copy(), truncated.copy(), {}

    def reset_ended(self) -> np.ndarray:
        """Start the next episode now for every pair whose episode ended on the last step (same seeds as the
        autoreset would use) and return all observations: same-step autoreset, for learners that expect it (SB3)."""
        again = np.flatnonzero(self._autoreset)
        if again.size:
            self._obs[again] = self._restart(again)[again]
            self._autoreset[again] = False
        return self._obs.copy()

    def close_extras(self, **kwargs: Any) -> None:
        pass
