import numpy as np
import pytest

from repro.learn.buffer import EpisodeReplayBuffer


def ep(T, terminal=False, base=0.0):
    t = np.arange(T + 1, dtype=np.float32)[:, None]
    return np.repeat(t + base, 3, 1), np.repeat(t[:T] + base, 3, 1), np.arange(T, dtype=np.float32) + base, terminal


def test_stores_whole_episodes_and_evicts_oldest():
    b = EpisodeReplayBuffer(100, 3, 3)
    for k in range(5):
        b.add(*ep(30, base=1000 * k))
    assert len(b) == 3 and b.transitions == 90  # 5 x 30 > 100: the two oldest went
    assert b.episodes[0].obs[0, 0] == 2000
    assert b.nbytes() == 3 * (31 * 3 * 4 + 30 * 3 * 4 + 30 * 4)


def test_slices_are_contiguous_and_aligned():
    b = EpisodeReplayBuffer(10_000, 3, 3)
    b.add(*ep(50))
    s = b.sample(64, 16, 0, np.random.default_rng(0))
    assert s.obs.shape == (64, 17, 3) and s.act.shape == (64, 16, 3) and s.mask.shape == (64, 16)
    for i in range(64):
        n = int(s.mask[i].sum())
        st = s.starts[i]
        assert np.array_equal(s.obs[i, : n + 1, 0], np.arange(st, st + n + 1))
        assert np.array_equal(s.rew[i, :n], np.arange(st, st + n))  # reward t pairs with obs t
        assert np.array_equal(s.prev_act[i, 1 : n + 1, 0], s.act[i, :n, 0])
        assert s.prev_act[i, 0, 0] == (st - 1 if st > 0 else 0)


def test_short_episode_mask_and_terminal():
    b = EpisodeReplayBuffer(10_000, 3, 3)
    b.add(*ep(5, terminal=True))
    s = b.sample(200, 16, 0, np.random.default_rng(1))
    for i in range(200):
        n = 5 - s.starts[i]
        assert s.mask[i, :n].all() and not s.mask[i, n:].any()
        assert s.done[i, n - 1] == 1 and s.done[i].sum() == 1  # terminal flagged at the true end only


def test_truncated_episode_has_no_terminal():
    b = EpisodeReplayBuffer(10_000, 3, 3)
    b.add(*ep(5, terminal=False))
    assert b.sample(50, 16, 0, np.random.default_rng(2)).done.sum() == 0


def test_start_index_distribution_uniform():
    b = EpisodeReplayBuffer(10_000, 3, 3)
    b.add(*ep(20))
    s = b.sample(40_000, 4, 0, np.random.default_rng(3))
    counts = np.bincount(s.starts, minlength=20)
    assert counts.shape == (20,)
    expected = 40_000 / 20
    chi2 = ((counts - expected) ** 2 / expected).sum()
    assert chi2 < 45  # 19 dof, p ~ 0.001


def test_episode_choice_uniform():
    b = EpisodeReplayBuffer(10_000, 3, 3)
    for k in range(4):
        b.add(*ep(10 + 20 * k))
    ids = b.sample(20_000, 4, 0, np.random.default_rng(4)).episode_ids
    assert np.allclose(np.bincount(ids) / 20_000, 0.25, atol=0.02)


def test_burn_in_masks_first_steps_except_at_episode_start():
    b = EpisodeReplayBuffer(10_000, 3, 3)
    b.add(*ep(100))
    s = b.sample(500, 8, 4, np.random.default_rng(5))
    assert s.obs.shape[1] == 13
    for i in range(500):
        if s.starts[i] == 0:
            assert s.mask[i, :4].all()
        else:
            assert not s.mask[i, :4].any()
    # every step of the episode carries loss with roughly equal probability
    cover = np.zeros(100)
    for i in range(500):
        idx = s.starts[i] + np.nonzero(s.mask[i])[0]
        cover[idx] += 1
    assert cover.min() > 0.3 * cover.mean()


def test_bad_shapes_rejected():
    b = EpisodeReplayBuffer(100, 3, 3)
    with pytest.raises(ValueError):
        b.add(np.zeros((5, 3)), np.zeros((5, 3)), np.zeros(5), False)


def test_from_start_windows_are_whole_episodes():
    rng = np.random.default_rng(0)
    b = EpisodeReplayBuffer(10_000, 3, 3)
    for T in (5, 12, 20):
        b.add(np.zeros((T + 1, 3)), np.zeros((T, 3)), np.arange(T, dtype=float), False)
    batch = b.sample(16, 20, 0, rng, from_start=True)
    assert np.all(batch.starts == 0)
    lengths = np.array([len(b.episodes[i]) for i in batch.episode_ids])
    assert np.array_equal(batch.mask.sum(1), lengths)  # every step of every episode carries loss, nothing past it
    assert np.allclose(batch.rew[0, : lengths[0]], np.arange(lengths[0]))
