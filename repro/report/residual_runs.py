"""Issue 26's residual, its runs: how the shipped seeds were trained, the earlier attempts (one change each), the
candidates chosen on the tuning seeds, and the faster update tried on ``rsac`` (``repro.report.residual`` renders them).
"""

from __future__ import annotations

from pathlib import Path

from repro import registry, runs
from repro import results as R

RES = registry.RESIDUAL


def _num(x) -> str:
    return "-" if x is None else f"{x:.3f}"


def design(checkpoints: Path) -> str:
    """How the shipped seeds were trained (their policy.json), in one table."""
    rows = ["| seed | env steps | updates | wall [min] | final eval dist [m] | commit |", "|---|---|---|---|---|---|"]
    for s in (0, 1, 2):
        m = R.load("run_metadata", checkpoints, controller=RES, seed=s)
        if m:
            f = m.get("final", {})
            rows.append(
                f"| {s} | {m.get('env_steps')} | {m.get('updates')} | {m.get('wall_time_s', 0) / 60:.1f} | "
                f"{f.get('eval_distance_error_m', float('nan')):.3f} | `{str(m.get('git_commit'))[:7]}` |"
            )
    if len(rows) == 2:
        return R.missing("run_metadata", controller=RES, seed=0)
    return (
        "The residual's runs (`configs/train/rsac_residual.yaml`; training evaluations are 5 randomised episodes):\n\n"
        + "\n".join(rows)
        + "\n"
    )


def validation_table(results: Path, name: str | None = None, base_name: str | None = None) -> str:
    """The residual's candidate weights on the tuning seeds (``repro eval validate``), with the median per recipe
    (``name``/``base_name``: the candidates' and the base's files under results/diagnostics, default the current)."""
    import statistics

    from repro.report.common import load_json

    name, base_name = name or VALIDATION, base_name or VALIDATION_BASE
    rows = load_json(R.path("residual_validation", Path(results), tag=name))
    if not rows:
        return "_not run yet: `repro eval validate --controller rsac_residual --checkpoints ...`_\n"
    head = [
        "| weights | mean of 15 conditions [m] | " + " | ".join(VALIDATION_COLUMNS) + " | lost |",
        "|---|---|" + "---|" * len(VALIDATION_COLUMNS) + "---|",
    ]

    def line(label: str, r: dict) -> str:
        return (
            f"| {label} | {r['mean_distance_m']:.4f} | "
            + " | ".join(f"{r['conditions'][c][0]:.3f}" for c in VALIDATION_COLUMNS)
            + f" | {r['lost']} |"
        )

    recipes: dict[str, list[float]] = {}
    for r in rows:
        ck = str(r["checkpoint"])
        recipes.setdefault(ck.rsplit("/seed", 1)[0], []).append(r["mean_distance_m"])
        head.append(line(f"`{ck}`", r))
    base = load_json(R.path("residual_validation", Path(results), tag=base_name))
    if base:
        head.append(line(f"base alone, `{base[0]['controller']}`", base[0]))
    med = "; ".join(f"`{k}`: median {statistics.median(v):.4f} m over {len(v)} seeds" for k, v in recipes.items())
    return "\n".join(head) + "\n\n" + med + ".\n"


# issue 26 item 4: the nominal rsac recipe with the residual's faster update, one variant per seed
# (configs/runs.yaml variants, configs/ablations/rsac_fast_update.yaml); accepted for rsac if the median over
# seeds is at most 0.10 m with no lost leader at 1.0 m/s (the Fig. 8 protocol, 10 episodes)
FAST_UPDATE_VARIANTS, FAST_UPDATE_BAR_M = tuple(f"rsac_fast_update_seed{s}" for s in (0, 1, 2)), 0.10


def fast_update_verdict(results: Path) -> str:
    import statistics

    from repro.report.common import load_json

    runs = {n: load_json(Path(results) / R.ABLATIONS / n / R.SUMMARY) for n in FAST_UPDATE_VARIANTS}
    if not all(runs.values()):
        return "_not run yet: `repro eval ablations --only " + ",".join(FAST_UPDATE_VARIANTS) + "`_"
    d = [r["distance_error_mean_m"] for r in runs.values()]
    med, lost = statistics.median(d), sum(r["lost_leader_episodes"] for r in runs.values())
    holds = med <= FAST_UPDATE_BAR_M and lost == 0
    return (
        f"seeds 0, 1, 2: {', '.join(f'{x:.3f}' for x in d)} m, median {med:.3f} m, "
        f"{lost} lost leaders in {sum(r['episodes'] for r in runs.values())} episodes at 1.0 m/s: "
        f"the bar (median <= {FAST_UPDATE_BAR_M:.2f} m, no lost leader) "
        + ("holds" if holds else "does not hold, so the faster update is not accepted for `rsac`")
    )


def _residual_train_config():
    from repro.config import load_train_config

    return load_train_config(registry.get(RES).train_path)


def _trained_at(checkpoints: Path, run: str = RES) -> str:
    """The short git commit the run's seeds were trained at (one commit, or every distinct one)."""
    import json

    metas = (R.path("run_metadata", checkpoints, controller=run, seed=s) for s in (0, 1, 2))
    commits = dict.fromkeys(json.loads(m.read_text()).get("git_commit", "?")[:7] for m in metas if m.is_file())
    return ", ".join(commits) or "?"


SELECT20 = "ablations/rsac_residual_select20"  # 0.14.0's shipped weights (trained at 240k, chosen on 20 tuning motions)
HOLD = "ablations/rsac_residual_hold"  # 0.15.0's shipped weights (the same recipe on the base with the start-up hold)


# the residual's earlier attempts (checkpoints/ablations/<run>/seed<s>), each one change from the one before, and
# the shipped config last: why the critic's target rate (tau) was the limit at this update budget (the runs tagged
# residual-attempt in the catalogue, configs/runs.yaml, in its order)
def attempts() -> tuple[tuple[str, str], ...]:
    return runs.labelled("residual-attempt")


# the tags of results/diagnostics/residual_validation{tag}.json (R "residual_validation"): the first candidates (""),
# the base alone ("_base"); the base retuned on randomised draws (0.12.0) and it alone; the 0.11.0 recipe reading its
# base's sigma hypothesis (0.12.0); the 0.11.0 recipe on the base scored by prediction and that base alone, and the
# 240k budget (0.13.0); the training evaluation on 20 episodes, the choice on 20 tuning motions and on 5 (0.14.0); the
# retrained residual on the base with the start-up hold, and that base alone (0.15.0, shipped), and on its first form,
# whose hold a long delay did not end (0.15.0, not shipped)
VALIDATION, VALIDATION_BASE = "", "_base"
VALIDATION_BASE035, VALIDATION_BASE_BASE035 = "_base035", "_base_base035"
VALIDATION_NOISE_INPUT = "_noise_input"
VALIDATION_PREDICTION, VALIDATION_BASE_PREDICTION, VALIDATION_240K = "_pred120k", "_base_prediction", "_240k"
VALIDATION_EVAL20, VALIDATION_SELECT, VALIDATION_SELECT5 = "_eval20", "_select", "_select5"
VALIDATION_HOLD, VALIDATION_BASE_HOLD = "_hold", "_base_hold"  # 0.15.0: the base with the start-up hold
VALIDATION_PENALTY1 = "_penalty1"  # 0.16.0 (shipped): the residual penalty at 1.0 (its base: VALIDATION_BASE_HOLD)
VALIDATION_HOLD_UNRELEASED, VALIDATION_BASE_HOLD_UNRELEASED = "_hold_unreleased", "_base_hold_unreleased"
VALIDATION_COLUMNS = ("delay_s 0.1", "delay_s 0.5", "packet_loss 0.3", "noise_m 0.05", "max_speed 1.5")


def attempts_table(checkpoints: Path) -> str:
    """Training evaluation (5 randomised episodes) and the critic's mean Q at each evaluation, per attempt and seed."""
    import json

    rows = ["| attempt | seed | env steps: eval distance [m] / mean Q (last update) |", "|---|---|---|"]
    for run, what in attempts():
        for s in (0, 1, 2):
            log = R.path("run_log", checkpoints, controller=run, seed=s)
            if not log.is_file():
                continue
            last_q, cells = None, []
            for line in log.read_text().splitlines():
                r = json.loads(line)
                last_q = r.get("q_mean", last_q)
                if "eval_distance_error_m" in r:
                    cells.append(f"{r['env_steps'] // 1000}k: {r['eval_distance_error_m']:.3f} / {last_q or 0:.1f}")
            rows.append(f"| {what} | {s} | {'; '.join(cells)} |")
    return "\n".join(rows) + "\n" if len(rows) > 2 else R.missing("run_log", controller=RES, seed=0)
