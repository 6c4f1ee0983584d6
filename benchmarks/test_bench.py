"""Speed targets, measured with pytest-benchmark (``./reproduce.sh bench``; JSON in results/benchmarks/).

Targets (README): >= 2,000 env control steps/s on one core (2 robots, 5 substeps); controller
steps well under the 100 ms control period; gradient-step costs set the training budget.
"""

import numpy as np
import pytest

from repro.config import EnvConfig
from repro.control.factory import make_controller
from repro.envs.leader_follower import LeaderFollowerEnv
from repro.learn.buffer import EpisodeReplayBuffer
from repro.learn.sac import SACAgent


def test_env_step(benchmark):
    env = LeaderFollowerEnv()
    env.reset(seed=0)
    a = np.zeros(3, np.float32)

    def step():
        _, _, term, trunc, _ = env.step(a)
        if term or trunc:
            env.reset()

    benchmark.pedantic(step, rounds=3000, iterations=1, warmup_rounds=50)


@pytest.fixture(scope="module")
def onnx_rsac(tmp_path_factory):
    from repro import registry
    from repro.learn.export import export_policy

    path = tmp_path_factory.mktemp("onnx") / "rsac.onnx"
    export_policy(registry.get("rsac").checkpoint(), path)
    return f"onnx:{path}"


@pytest.mark.parametrize("name", ["rsac", "onnx_rsac", "sac", "pid", "pid_observer"])
def test_controller_step(benchmark, name, request):
    """Per-frame controller cost on one thread; onnx_rsac is the shipped RSAC exported to ONNX (bar: <= 0.25x rsac)."""
    if name == "onnx_rsac":
        name = request.getfixturevalue("onnx_rsac")
    c = make_controller(name, EnvConfig())
    c.reset()
    obs = np.array([0.01, 0.05, -0.02], np.float32)
    benchmark.pedantic(c.act, args=(obs,), rounds=2000, iterations=1, warmup_rounds=20)


def _buffer(obs_dim: int = 3):
    rng = np.random.default_rng(0)
    b = EpisodeReplayBuffer(100_000, obs_dim, 3)
    for _ in range(50):
        b.add(rng.normal(size=(201, obs_dim)), rng.uniform(-1, 1, (200, 3)), rng.normal(size=200), False)
    return b, rng


def _agent(config: str):
    """The agent a training with ``config`` builds (the formation's 3 + 9 privileged observation columns)."""
    from repro.config import load_train_config
    from repro.envs.core import FormationCore
    from repro.learn.state import make_agent

    cfg = load_train_config(config)
    return cfg, make_agent(cfg, 0, 3, 3, FormationCore.PRIVILEGED_DIM)


@pytest.mark.parametrize(
    "config",
    [
        pytest.param("configs/train/rsac.yaml", id="rsac"),
        pytest.param("configs/train/rsac_two_lstm.yaml", id="rsac_two_lstm"),
        pytest.param("configs/train/sac.yaml", id="sac"),
        pytest.param("configs/ablations/rsac_whole_episodes.yaml", id="rsac_whole_episodes"),
    ],
)
def test_gradient_step(benchmark, config):
    """One gradient step of each shipped config at its own batch (one thread)."""
    cfg, agent = _agent(config)
    rec = cfg.algo == "rsac"
    b, rng = _buffer(agent.stored_obs_dim)
    seq, burn = (cfg.seq_len, cfg.burn_in) if rec else (1, 0)
    benchmark.pedantic(
        lambda: agent.update(b.sample(cfg.batch_size, seq, burn, rng, from_start=cfg.whole_episodes and rec)),
        rounds=30,
        iterations=1,
        warmup_rounds=3,
    )


@pytest.mark.parametrize("batch", [32, 64])
def test_gradient_samples(benchmark, batch):
    """The shipped RSAC's gradient step at the default windows (16 + 32 steps): ops/s x batch x 32 = loss samples per
    second."""
    _, agent = _agent("configs/train/rsac.yaml")
    b, rng = _buffer(agent.stored_obs_dim)
    benchmark.extra_info["loss_samples_per_call"] = batch * 32
    benchmark.pedantic(lambda: agent.update(b.sample(batch, 32, 16, rng)), rounds=20, iterations=1, warmup_rounds=2)


@pytest.mark.parametrize("num_pairs", [1, 8])
def test_collector_transitions(benchmark, num_pairs):
    """Training collection: transitions/s with one batched RSAC actor call for all K pairs (no updates).

    ops/s x K = transitions per second."""
    from repro.envs.formation import VecLeaderFollowerEnv

    vec = VecLeaderFollowerEnv(EnvConfig(), num_pairs)
    agent = SACAgent(3, 3, recurrent=True, hidden=64)
    obs = vec.reset_pairs(list(range(num_pairs)), list(range(num_pairs)))
    agent.reset_state(num_pairs)
    state = {"obs": obs, "seed": num_pairs}

    def step():
        a = agent.act(state["obs"], deterministic=False)
        o, _, term, trunc, _ = vec.step(a)
        done = np.flatnonzero(term | trunc)
        if len(done):
            o = vec.reset_pairs(done.tolist(), [state["seed"] + i for i in range(len(done))])
            state["seed"] += len(done)
        state["obs"] = o

    benchmark.extra_info["transitions_per_call"] = num_pairs
    benchmark.pedantic(step, rounds=600, iterations=1, warmup_rounds=20)


@pytest.mark.parametrize("mode", ["vector_entry_point", "separate"])
def test_vector_env_transitions(benchmark, mode):
    """Issue 18: 8 pairs through ``gym.make_vec(..., vectorization_mode="vector_entry_point")`` (one SAPIEN
    scene) against 8 separate ``gym.make`` envs stepped in turn; random actions, autoreset in both.
    ops/s x 8 = transitions per second."""
    import gymnasium as gym

    import repro  # noqa: F401

    rng = np.random.default_rng(0)
    if mode == "separate":
        envs = [gym.make("repro/LeaderFollower-v0") for _ in range(8)]
        for i, e in enumerate(envs):
            e.reset(seed=i)

        def step():
            for e in envs:
                _, _, te, tr, _ = e.step(rng.uniform(-1, 1, 3).astype(np.float32))
                if te or tr:
                    e.reset()
    else:
        venv = gym.make_vec("repro/LeaderFollower-v0", num_envs=8, vectorization_mode="vector_entry_point")
        venv.reset(seed=0)

        def step():
            venv.step(rng.uniform(-1, 1, (8, 3)).astype(np.float32))

    benchmark.extra_info["transitions_per_call"] = 8
    benchmark.pedantic(step, rounds=400, iterations=1, warmup_rounds=20)


@pytest.mark.parametrize("num_pairs", [1, 8])
def test_world_step(benchmark, num_pairs):
    """The physics alone (``World.step``: drive targets + 5 PhysX substeps) for K moving pairs in one scene:
    the floor under any vectorisation of the K-pair scene (ops/s x K = pair-steps per second)."""
    from repro.envs.formation import VecLeaderFollowerEnv

    vec = VecLeaderFollowerEnv(EnvConfig(), num_pairs)
    vec.reset_pairs(list(range(num_pairs)), list(range(num_pairs)))
    world, rng = vec.core.world, np.random.default_rng(0)
    for i in range(2 * num_pairs):  # every robot moving, as in training (0.5 m/s, a slow turn)
        world.set_command(i, np.array([0.5, rng.uniform(-0.2, 0.2), 0.1]))
    benchmark.extra_info["transitions_per_call"] = num_pairs
    benchmark.pedantic(world.step, rounds=400, iterations=1, warmup_rounds=20)


@pytest.mark.parametrize("controller", ["pid_observer_string", "rsac_residual_string"])
def test_column_100_control_step(benchmark, controller):
    """One control step of configs/formations/column_100.yaml (100 robots, predecessor topology; issue 40): 99
    controllers act, then the physics steps. Real time is 100 ms a step; the bar is faster than that."""
    from repro.config import load_formation_config
    from repro.envs.formation import FormationEnv

    form = load_formation_config("configs/formations/column_100.yaml")
    cfg = form.world_of(EnvConfig())
    cfg = cfg.model_copy(update={"task": cfg.task.model_copy(update={"terminate_on_bounds": False})})
    env = FormationEnv(cfg, form)
    ctrls = [make_controller(controller, cfg, topology=env.topology[f]) for f in env.follower_names]
    obs, _ = env.reset(seed=0)
    for c in ctrls:
        c.reset()
    state = {"obs": obs}

    def step():
        act = np.stack([c.act(o) for c, o in zip(ctrls, state["obs"], strict=True)])
        state["obs"], *_ = env.step(act)

    benchmark.pedantic(step, rounds=100, iterations=1, warmup_rounds=5)
