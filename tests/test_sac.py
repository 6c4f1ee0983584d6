import numpy as np
import pytest
import torch

from repro.io import CheckpointError, write_json
from repro.learn.buffer import EpisodeReplayBuffer
from repro.learn.run_folder import load_tensors, save_tensors
from repro.learn.sac import SACAgent


def agent(**kw):
    return SACAgent(3, 3, recurrent=kw.pop("recurrent", True), hidden=16, seed=0, **kw)


def test_sequence_forward_equals_step_by_step():
    a = agent()
    x = torch.randn(1, 25, 3)
    with torch.no_grad():
        seq, _, _ = a.actor(x, None, deterministic=True, with_logp=False)
    a.reset_state()
    steps = [a.act(x[0, t].numpy(), deterministic=True) for t in range(25)]
    assert np.allclose(seq[0].numpy(), np.stack(steps), atol=1e-6)


def test_hidden_state_resets_on_episode_start():
    a = agent()
    obs = np.array([0.1, -0.2, 0.3], np.float32)
    first = a.act(obs)
    for _ in range(10):
        a.act(np.random.default_rng(0).uniform(-0.5, 0.5, 3).astype(np.float32))
    assert not np.allclose(a.act(obs), first)  # memory carried
    a.reset_state()
    assert np.allclose(a.act(obs), first)


def test_input_scale_multiplies_observation_only():
    a = agent(prev_action=True, obs_scale=10.0)
    x = torch.ones(1, 1, 6)
    assert torch.allclose(a.actor.scale(x), torch.tensor([[[10.0, 10.0, 10.0, 1.0, 1.0, 1.0]]]))


def test_prev_action_option_feeds_last_action():
    a = agent(prev_action=True)
    assert a.actor.enc[0].in_features == 6 and a.critic.enc[0].in_features == 6  # the critic reads what the actor reads
    a.reset_state()
    a.act(np.zeros(3, np.float32))
    assert np.any(a._last_action != 0)


def test_critic_only_prev_action_leaves_the_controller_on_the_observation():
    a = agent(critic_prev_action=True)
    assert a.actor.enc[0].in_features == 3 and a.critic.enc[0].in_features == 6
    batch, other = _batch(), _batch()
    other.prev_act[:] = -other.prev_act  # only what the critic reads differs
    torch.manual_seed(1)
    out1 = agent(critic_prev_action=True).update(batch)
    torch.manual_seed(1)
    out2 = agent(critic_prev_action=True).update(other)
    assert out1["q_mean"] != pytest.approx(out2["q_mean"], rel=1e-6)  # the critic reads the previous action
    assert out1["actor_loss"] != pytest.approx(out2["actor_loss"], rel=1e-6)  # and the actor learns from that critic


def _batch(seed=0, T=30):
    rng = np.random.default_rng(seed)
    b = EpisodeReplayBuffer(10_000, 3, 3)
    for _ in range(4):
        b.add(rng.normal(size=(T + 1, 3)), rng.uniform(-1, 1, (T, 3)), rng.normal(size=T), False)
    return b.sample(8, 10, 0, rng)


def test_losses_ignore_masked_steps():
    batch = _batch()
    batch.mask[:, 5:] = 0.0
    changed = _batch()
    changed.mask[:, 5:] = 0.0
    changed.rew[:, 5:] = 1e6  # garbage past the mask
    changed.act[:, 5:] = 0.9
    out1, out2 = agent().update(batch), agent().update(changed)
    assert out1["critic_loss"] == pytest.approx(out2["critic_loss"], rel=1e-5)
    assert out1["actor_loss"] == pytest.approx(out2["actor_loss"], rel=1e-5)


def test_feed_forward_critic_on_loss_steps_only_equals_the_whole_window():
    """The feed-forward critic skips the masked (burn-in, padding) rows: the same update as evaluating every row."""
    batch = _batch(T=40)
    batch.mask[:, :4] = 0.0  # a burn-in
    batch.mask[1, 7:] = 0.0  # and padding
    fast, full = (agent(critic_memory=False) for _ in range(2))
    full.critic.recurrent = True  # this instance takes the every-step path
    torch.manual_seed(5)
    out_fast = fast.update(batch)
    torch.manual_seed(5)
    out_full = full.update(batch)
    for k in ("critic_loss", "actor_loss", "q_mean", "entropy", "alpha"):
        assert out_fast[k] == pytest.approx(out_full[k], rel=1e-5, abs=1e-7), k
    for net in ("actor", "critic"):
        for (n, a), b in zip(getattr(fast, net).named_parameters(), getattr(full, net).parameters(), strict=True):
            assert torch.allclose(a, b, atol=1e-6), (net, n)


def test_mlp_and_rsac_share_the_update():
    for rec in (False, True):
        out = agent(recurrent=rec).update(_batch())
        assert np.isfinite(out["critic_loss"]) and (out["critic_lstm_grad_norm"] > 0) == rec


def test_save_load_round_trip_identical_actions(tmp_path):
    from repro.learn.policy import load_policy

    a = agent(obs_scale=10.0)
    a.update(_batch())
    save_tensors({"actor": a.actor.state_dict()}, tmp_path / "policy_best.pt")
    write_json(
        {
            "algo": "rsac",
            "architecture": {
                "recurrent": True,
                "hidden": 16,
                "obs_dim": 3,
                "act_dim": 3,
                "prev_action": False,
                "obs_scale": 10.0,
            },
        },
        tmp_path / "policy.json",
    )
    pol, deployed = (
        load_policy(tmp_path, dtype=torch.float32),
        load_policy(tmp_path),
    )  # as trained; as deployed (float64)
    a.reset_state()
    obs = np.random.default_rng(0).uniform(-0.5, 0.5, (20, 3)).astype(np.float32)
    trained = np.stack([a.act(o) for o in obs])
    assert np.array_equal(trained, np.stack([pol.act(o) for o in obs]))
    assert np.allclose(trained, np.stack([deployed.act(o) for o in obs]), atol=1e-5)


def test_truncated_or_foreign_checkpoint_is_one_clear_error(tmp_path):
    save_tensors({"actor": {"w": torch.zeros(3)}}, tmp_path / "good.pt")
    data = (tmp_path / "good.pt").read_bytes()
    (tmp_path / "trunc.pt").write_bytes(data[: len(data) // 2])
    with pytest.raises(CheckpointError, match="not a readable repro checkpoint"):
        load_tensors(tmp_path / "trunc.pt")
    import pickle

    (tmp_path / "evil.pt").write_bytes(pickle.dumps(print))
    with pytest.raises(CheckpointError):
        load_tensors(tmp_path / "evil.pt")
    with pytest.raises(CheckpointError, match="expected keys"):
        load_tensors(tmp_path / "good.pt", required=("critic",))
