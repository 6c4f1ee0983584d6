"""The learner check's short form (CI): the formation learner's own code on Pendulum-P.

The full check (``repro check pendulum-p``, 50k steps, RESULTS.md) takes ~15 min a run; this
5k-step form of the shipped RSAC's input form (recurrent actor on the observation, feed-forward
critic on the observation plus the full pendulum state) takes ~1.5 min and still separates learning
from a random policy (about -1,200): the full check's seed 0 is at -291 by 5k steps (-130 by 10k).
Marked ``long``: CI runs it (``./reproduce.sh test --long``), the quick suite does not.
"""

import numpy as np
import pytest

from repro.config import load_train_config
from repro.learn.pomdp_check import FULL_STATE_DIM, MaskedObservation, evaluate_agent, make_task, run_check


def test_masks_hide_what_they_should():
    env = make_task("pendulum-p")
    o, _ = env.reset(seed=0)
    assert o.shape == (2,) and np.isclose(o[0] ** 2 + o[1] ** 2, 1.0, atol=1e-5)  # cos, sin: no velocity
    assert make_task("pendulum-v").reset(seed=0)[0].shape == (1,)
    assert isinstance(env, MaskedObservation)


@pytest.mark.slow
@pytest.mark.long
def test_pendulum_p_short_check_learns(tmp_path):
    cfg = load_train_config("configs/checks/pendulum.yaml")
    s = run_check("pendulum-p", "rsac", cfg, 0, tmp_path, steps=5_000, eval_every=5_000, progress=False)
    assert s["env_steps"] == 5_000 and (tmp_path / "summary.json").is_file()
    # an untrained actor on the same evaluation episodes
    from repro.learn.pomdp_check import algo_config
    from repro.learn.state import TrainState

    env = make_task("pendulum-p")
    fresh = TrainState.fresh(algo_config(cfg, "rsac"), 0, 2, 1, privileged_dim=FULL_STATE_DIM).agent
    untrained = evaluate_agent(fresh, env, 10, 2.0)
    assert untrained < -1000
    assert s["final_eval_return"] > -900, s["eval_returns"]
    assert s["final_eval_return"] > untrained + 300
