"""What a checkpoint was trained as (its *form*), and the one-line refusal of weights of another form.

A run folder's ``policy.json`` records the training config and the actor's architecture. Its form is what a
controller built from it depends on:

- a whole command or a residual on a classical base (and which base);
- a recurrent (LSTM) or a feed-forward (MLP) actor;
- one LSTM (the actor's; a feed-forward critic) or two (actor and critic: the paper's RSAC as written);
- the actor's inputs: how many columns it reads (Eq. 9's 3, a broadcast's 9, a residual's 13, + the previous action).

A registry entry's form is that of its shipped weights (``checkpoints/NAME/seed0``), else the one its training
config implies. Loading a checkpoint of another form as that entry fails in one line naming both; an ablation of
the same form (another budget, slice scheme, critic input) loads, as the diagnosis runs need. The catalogued
variants of ``repro eval ablations`` (the ``variants:`` of ``configs/runs.yaml``) are checked on their actor's form
only: several are critic ablations of ``rsac`` (an LSTM critic), labelled as such in the catalogue.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from repro.io import CheckpointError, read_json


@dataclass(frozen=True)
class PolicyForm:
    residual_base: str | None  # None: the actor commands the whole twist
    recurrent: bool
    lstms: int  # 0 (MLP), 1 (the actor's) or 2 (actor and critic)
    inputs: int | None  # the actor's input columns; None where unknown (an entry without shipped weights)

    def describe(self) -> str:
        net = (
            ("an LSTM actor and an LSTM critic" if self.lstms == 2 else "an LSTM actor") if self.recurrent else "an MLP"
        )
        what = f"a residual policy on {self.residual_base}" if self.residual_base else "a whole-command policy"
        n = f", {self.inputs} inputs" if self.inputs is not None else ""
        return f"{what} ({net}{n})"

    def differs_from(self, other: PolicyForm, critic: bool = True) -> bool:
        """Whether weights of this form cannot stand for ``other``; ``critic=False`` leaves the critic's memory
        out (the actor, what is deployed, is the same): the catalogued critic ablations of ``repro eval ablations``."""
        mine, theirs = (self.residual_base, self.recurrent), (other.residual_base, other.recurrent)
        same = mine == theirs and (not critic or self.lstms == other.lstms)
        inputs = self.inputs is None or other.inputs is None or self.inputs == other.inputs
        return not (same and inputs)


def _train_form(tc: dict[str, Any]) -> tuple[str | None, bool, int]:
    """(residual base, recurrent, LSTM count) of a training config as a dict (a run's record, or a config's dump);
    a key an older run did not record takes :class:`~repro.config.TrainConfig`'s default."""
    from repro.config import TrainConfig

    default = TrainConfig.model_fields["critic_memory"].default
    recurrent = tc["algo"] == "rsac"
    lstms = (2 if tc.get("critic_memory", default) else 1) if recurrent else 0
    residual = tc.get("residual") or None
    return (residual["base"] if residual else None), recurrent, lstms


def form_of_run(folder: Path) -> PolicyForm | None:
    """The form recorded in ``folder/policy.json`` (a run folder of ``repro train``); None for a folder that records no
    training config (not a run of this package's: the loader then says what is wrong with it)."""
    meta = read_json(Path(folder) / "policy.json")
    if not isinstance(meta.get("train_config"), dict) or "algo" not in meta["train_config"]:
        return None
    try:
        arch = meta["architecture"]
        inputs = int(arch["obs_dim"]) + (int(arch["act_dim"]) if arch.get("prev_action") else 0)
        base, recurrent, lstms = _train_form(dict(meta["train_config"]))
    except (KeyError, TypeError, ValueError):
        raise CheckpointError(
            f"{folder}/policy.json: no readable 'architecture' and 'train_config' (not a repro train run folder?)"
        ) from None
    if bool(arch.get("recurrent", recurrent)) != recurrent:
        recurrent, lstms = bool(arch["recurrent"]), 1 if arch["recurrent"] else 0
    return PolicyForm(base, recurrent, lstms, inputs)


def form_of_entry(name: str) -> PolicyForm:
    """The form a learned registry entry needs: its shipped weights' (``checkpoints/NAME/seed0``), else its config's."""
    from repro import registry
    from repro.config import load_train_config

    spec = registry.get(name)
    shipped = spec.checkpoint()
    if shipped is not None and (shipped / "policy.json").is_file() and (form := form_of_run(shipped)) is not None:
        return form
    base, recurrent, lstms = _train_form(load_train_config(spec.train_path).model_dump())
    return PolicyForm(base, recurrent, lstms, None)


def check_form(name: str, folder: Path, critic: bool = True) -> None:
    """Refuse, in one line, the weights in ``folder`` for registry entry ``name`` when their forms differ
    (``critic=False``: when their actors' forms differ, see :meth:`PolicyForm.differs_from`)."""
    folder = Path(folder)
    if folder.is_file():  # one weights file of a run folder
        folder = folder.parent
    if not (folder / "policy.json").is_file():
        return  # load_policy names the missing file
    have, need = form_of_run(folder), form_of_entry(name)
    if have is not None and have.differs_from(need, critic):
        raise CheckpointError(f"{folder} holds {have.describe()}; `{name}` needs {need.describe()}")
