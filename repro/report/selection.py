"""Which weights a run of ``select_on: tuning_seeds`` chose (``repro.learn.train.RunLog.select``): every evaluated
actor's score on the held-out tuning motions, from the run's ``policy.json``, beside the training evaluation's pick."""

from __future__ import annotations

from pathlib import Path

from repro import results as R


def selection_table(checkpoints: Path, run: str) -> str:
    """Per seed of a ``select_on: tuning_seeds`` run ``run`` (a folder under checkpoints/): every evaluated actor's
    mean distance error on the tuning motions (``best.candidates`` in policy.json), the chosen one in bold, and the
    env steps the training evaluation's best return would have chosen."""
    import json

    rows = []
    for s in (0, 1, 2):
        meta_path = R.path("run_metadata", checkpoints, controller=run, seed=s)
        if not meta_path.is_file():
            continue
        best = json.loads(meta_path.read_text()).get("best", {})
        if best.get("selected_on") != "tuning_seeds" or not best.get("candidates"):
            continue
        evals = [
            json.loads(x)
            for x in R.path("run_log", checkpoints, controller=run, seed=s).read_text().splitlines()
            if '"eval_return"' in x
        ]
        by_return = max(evals, key=lambda r: r["eval_return"])["env_steps"] if evals else None
        cells = [
            (f"**{int(k) // 1000}k: {v:.4f}**" if int(k) == best["env_steps"] else f"{int(k) // 1000}k: {v:.4f}")
            for k, v in best["candidates"].items()
        ]
        rows.append(f"| {s} | {'; '.join(cells)} | {f'{by_return // 1000}k' if by_return else '-'} |")
    if not rows:
        return f"_no run of `{run}` chose its weights on the tuning seeds (`select_on: tuning_seeds`)_\n"
    return (
        "| seed | env steps: mean distance error on the tuning motions [m] (chosen in bold) | the training "
        "evaluation's "
        "choice |\n|---|---|---|\n" + "\n".join(rows) + "\n"
    )


def ratio_table(checkpoints: Path, runs: tuple[tuple[str, str], ...], condition: str = "delay_s 0") -> str:
    """Per run and seed scored with ``select_score: ratio_to_base`` (``best.candidate_rows`` in policy.json): every
    evaluated actor's error over its base alone's at ``condition`` on the selection motions, and its score (the
    geometric mean of that ratio over the 15 conditions); the chosen one in bold. ``runs``: (folder, label)."""
    import json

    rows = []
    for run, label in runs:
        for s in (0, 1, 2):
            meta_path = R.path("run_metadata", checkpoints, controller=run, seed=s)
            if not meta_path.is_file():
                continue
            best = json.loads(meta_path.read_text()).get("best", {})
            cand = best.get("candidate_rows")
            if not cand or "base_conditions" not in next(iter(cand.values())):
                continue
            cells = []
            for k, r in cand.items():
                cell = (
                    f"{int(k) // 1000}k: {r['conditions'][condition] / r['base_conditions'][condition]:.2f} "
                    f"({r['score']:.3f})"
                )
                cells.append(f"**{cell}**" if int(k) == best["env_steps"] else cell)
            rows.append(f"| {label} | {s} | {'; '.join(cells)} |")
    if not rows:
        return "_no run scored with `select_score: ratio_to_base` is committed_\n"
    return (
        f"| recipe | seed | env steps: error over the base alone at {condition} (score: geometric mean over the 15 "
        f"conditions), chosen in bold |\n|---|---|---|\n" + "\n".join(rows) + "\n"
    )
