"""String training (issue 18, item 4): the chain collection scene, and a training that runs in it."""

import json

import numpy as np
import pydantic
import pytest

from repro.config import ChainsConfig, load_env_config, load_train_config
from repro.control.base import SafeController
from repro.envs.chains import VecChainEnv, chain_names
from repro.envs.leader_follower import LeaderFollowerEnv
from repro.io import ConfigError
from repro.learn.train import train
from repro.sim import condition as C


@pytest.fixture(scope="module")
def rcfg():
    return load_env_config("configs/env_randomized.yaml")


def test_chain_names_form_lines_behind_each_root():
    names, leader_of = chain_names([1, 3])
    assert names == ["chain0_0", "chain0_1", "chain1_0", "chain1_1", "chain1_2", "chain1_3"]
    assert leader_of == {"chain0_1": "chain0_0", "chain1_1": "chain1_0", "chain1_2": "chain1_1", "chain1_3": "chain1_2"}


def test_a_chains_first_edge_is_the_pair_episode_of_the_same_seed(rcfg):
    """The root and first follower start where a LeaderFollowerEnv puts them for that seed, in the same condition."""
    v = VecChainEnv(rcfg, [2, 3])
    v.reset_pairs(list(range(5)), [11, 12, 13, 14, 15])  # chain 0 draws from seed 11, chain 1 from seed 13
    rel0 = v.core.reset_relative
    for stream, seed, tree in ((0, 11, 0), (2, 13, 1)):
        _, info = LeaderFollowerEnv(rcfg).reset(seed=seed)
        np.testing.assert_allclose(rel0[stream], info["relative_pose"], atol=1e-9)
        assert v.core.conditions[tree] == C.drawn(info["condition"])


def test_each_follower_starts_near_its_own_slot_behind_the_one_ahead(rcfg):
    v = VecChainEnv(rcfg, [5])
    v.reset_pairs(list(range(5)), list(range(5)))
    tk = rcfg.task
    err = v.core.reset_relative - v.core.desired
    assert np.all(
        np.abs(err[:, :2])
        <= tk.init_offset_xy * np.sqrt(2) + np.hypot(*v.core.desired[:, :2].T)[:, None] * tk.init_offset_theta + 1e-9
    )
    assert len({tuple(np.round(d, 6)) for d in v.core.desired}) == 5  # every edge draws its own slot


def test_the_topology_adds_the_broadcast_and_keeps_every_eq9_channel(rcfg):
    pre, lp = VecChainEnv(rcfg, [1, 3]), VecChainEnv(rcfg, [1, 3], "leader_predecessor")
    o_pre, o_lp = pre.reset_pairs([0, 1, 2, 3], [5, 6, 7, 8]), lp.reset_pairs([0, 1, 2, 3], [5, 6, 7, 8])
    assert o_pre.shape == (4, 3) and o_lp.shape == (4, 9) and lp.single_observation_space.shape == (9,)
    act = np.random.default_rng(0).uniform(-1, 1, (30, 4, 3))
    for a in act:
        o_pre, r_pre, *_ = pre.step(a)
        o_lp, r_lp, *_ = lp.step(a)
        np.testing.assert_array_equal(o_lp[:, :3], o_pre)
        np.testing.assert_array_equal(r_lp, r_pre)


def test_chains_reset_whole_and_end_per_follower(rcfg):
    v = VecChainEnv(rcfg, [2, 2])
    with pytest.raises(ConfigError, match="chains reset whole"):
        v.reset_pairs([0], [1])
    v.reset_pairs([0, 1, 2, 3], [1, 2, 3, 4])
    term = np.zeros(4, bool)
    for _ in range(v.max_steps):
        _, _, te, tr, _ = v.step(np.ones((4, 3)))  # full speed: followers leave their bounds
        term |= te
    assert term.all() and tr.all()


def test_chains_config_is_validated_and_omitted_when_unset():
    with pytest.raises(pydantic.ValidationError):
        ChainsConfig(depths=[0])
    base = load_train_config("configs/train/rsac_prev_action_adaptive.yaml")
    assert "chains" not in base.model_dump()  # the pair configs key their results as before
    lp = load_train_config("configs/train/rsac_chain_lp.yaml")
    assert lp.chains.depths == [1, 2, 3, 4, 5] and lp.chains.topology == "leader_predecessor"


def test_the_safety_clip_bounds_eq9_only():
    class Echo:
        name = "echo"

        def reset(self):
            pass

        def act(self, obs):
            self.seen = obs
            return np.zeros(3)

    inner = Echo()
    c = SafeController(inner, np.zeros(3), obs_bound=0.5)
    c.act(np.array([0.9, 0.1, -0.7, 0.8, -0.9, 0.6, 1.0, -1.0, 0.2], np.float32))
    np.testing.assert_allclose(inner.seen, [0.5, 0.1, -0.5, 0.8, -0.9, 0.6, 1.0, -1.0, 0.2])
    assert c.flags["obs_clipped"]


def test_a_chain_training_runs_and_ships_a_9_input_policy(tmp_path, rcfg):
    cfg = load_train_config("configs/train/rsac_chain_lp.yaml").model_copy(
        update={
            "total_steps": 200,
            "warmup_steps": 100,
            "eval_every_steps": 200,
            "eval_episodes": 1,
            "batch_size": 4,
            "chains": ChainsConfig(depths=[1, 2], topology="leader_predecessor"),
        }
    )
    res = train(
        cfg,
        rcfg.model_copy(update={"task": rcfg.task.model_copy(update={"episode_s": 3.0})}),
        0,
        tmp_path,
        progress=False,
    )
    assert res.env_steps >= 200
    meta = json.loads((tmp_path / "policy.json").read_text())
    assert meta["architecture"]["obs_dim"] == 9 and meta["train_config"]["chains"]["depths"] == [1, 2]
    rows = [json.loads(l) for l in (tmp_path / "log.jsonl").read_text().splitlines()]
    assert len(rows) % 3 == 0 and all("condition" in r for r in rows)  # one episode per follower stream per round


def test_the_chain_trained_entries_load_their_last_weights():
    import torch

    from repro import registry
    from repro.config import EnvConfig
    from repro.control.factory import checkpoint_sha1, make_controller
    from repro.learn.run_folder import load_tensors

    for name in registry.STRING_TRAINED:
        spec = registry.get(name)
        assert spec.weights == "final"
        ctrl = make_controller(name, EnvConfig(), topology=spec.topology)
        final = load_tensors(spec.checkpoint() / "policy_final.pt", required=("actor",))["actor"]
        got = ctrl.inner.actor.state_dict()
        assert all(torch.equal(got[k], final[k]) for k in final)
        assert checkpoint_sha1(name) == checkpoint_sha1(name, spec.checkpoint() / "policy_final.pt")


def test_the_string_penalty_charges_each_follower_its_excess_over_its_leaders_error(rcfg):
    plain, pen = VecChainEnv(rcfg, [1, 3]), VecChainEnv(rcfg, [1, 3], string_penalty=2.0)
    plain.reset_pairs([0, 1, 2, 3], [5, 6, 7, 8])
    pen.reset_pairs([0, 1, 2, 3], [5, 6, 7, 8])
    np.testing.assert_array_equal(pen.leader_stream, [-1, -1, 1, 2])  # streams 0 and 1 follow their chains' roots
    for a in np.random.default_rng(1).uniform(-0.3, 0.3, (20, 4, 3)):
        _, r0, *_, info = plain.step(a)
        _, r1, *_ = pen.step(a)
        d = info["distance_error"]
        want = np.array([0.0, 0.0, max(0.0, d[2] - d[1]), max(0.0, d[3] - d[2])])
        np.testing.assert_allclose(r0 - r1, 2.0 * want, atol=1e-12)
    assert "string_penalty" not in ChainsConfig(depths=[1]).model_dump()
    assert ChainsConfig(depths=[1], string_penalty=1.0).model_dump()["string_penalty"] == 1.0


def test_a_run_that_chose_its_weights_after_training_loads_them_whatever_its_entry_s_default(tmp_path):
    """An entry that loads its runs' last weights (weights: final) loads policy_best.pt from a run whose policy.json
    records a selection after training (select_on: tuning_seeds or v_shape_starts): that selection chose them."""
    import json
    import shutil

    import torch

    from repro import registry
    from repro.config import EnvConfig
    from repro.control.factory import checkpoint_sha1, make_controller
    from repro.learn.policy import deployed_weights
    from repro.learn.run_folder import load_tensors

    name = "rsac_chain"
    spec = registry.get(name)
    run = tmp_path / "run"
    shutil.copytree(spec.checkpoint(), run)
    assert deployed_weights(run, spec.weights) == "final"
    meta = json.loads((run / "policy.json").read_text())
    meta["best"] = {**(meta.get("best") or {}), "selected_on": "v_shape_starts"}
    (run / "policy.json").write_text(json.dumps(meta))
    assert (
        deployed_weights(run, spec.weights) == "best" and deployed_weights(run / "policy_final.pt", "final") == "final"
    )
    ctrl = make_controller(name, EnvConfig(), topology=spec.topology, checkpoint=run)
    best = load_tensors(run / "policy_best.pt", required=("actor",))["actor"]
    final = load_tensors(run / "policy_final.pt", required=("actor",))["actor"]
    assert not all(torch.equal(best[k], final[k]) for k in best)
    got = ctrl.inner.actor.state_dict()
    assert all(torch.equal(got[k], best[k]) for k in best)
    assert checkpoint_sha1(name, run) == checkpoint_sha1(name, run / "policy_best.pt")


def test_the_follower_share_pays_each_follower_a_share_of_the_reward_of_the_one_behind_it(rcfg):
    plain, mixed = VecChainEnv(rcfg, [1, 3]), VecChainEnv(rcfg, [1, 3], follower_share=0.4)
    plain.reset_pairs([0, 1, 2, 3], [5, 6, 7, 8])
    mixed.reset_pairs([0, 1, 2, 3], [5, 6, 7, 8])
    np.testing.assert_array_equal(mixed.follower_stream, [-1, 2, 3, -1])  # the last of each chain has no follower
    for a in np.random.default_rng(1).uniform(-0.3, 0.3, (20, 4, 3)):
        _, r0, *_ = plain.step(a)
        _, r1, *_ = mixed.step(a)
        want = np.array([r0[0], 0.6 * r0[1] + 0.4 * r0[2], 0.6 * r0[2] + 0.4 * r0[3], r0[3]])
        np.testing.assert_allclose(r1, want, atol=1e-12)
        assert np.all((r1 >= 0.0) & (r1 <= rcfg.task.reward_offset))
    assert "follower_share" not in ChainsConfig(depths=[1]).model_dump()
    with pytest.raises(ValueError):
        ChainsConfig(depths=[1], follower_share=1.0)
