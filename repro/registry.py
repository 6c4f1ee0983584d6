"""The one registry of controllers and training algorithms.

Every name the CLI accepts, every line of a figure, every row of a report comes from here.
Adding a controller is one entry: its name, label, colour, what kind it is (``policy``: a
trained SAC-MLP / RSAC actor; ``pid``: a PID with gains from a config; ``observer``: a PID with a
Kalman leader-velocity observer (``repro.control.observer``); ``sb3``: trained by
stable-baselines3, shown in Fig. 6 only), its checkpoint folder, its training config, and
whether it is one of the paper's controllers and which figures show it.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from repro.io import REPO_ROOT

CHECKPOINTS = REPO_ROOT / "checkpoints"


@dataclass(frozen=True)
class ControllerSpec:
    name: str
    label: str
    color: str
    # "policy" | "residual" | "pid" | "observer" | "adaptive_observer" | "string_pid" | "sb3" | "onnx" (an export);
    kind: str
    # the factory builds each evaluable kind with the builder it names (repro.control.factory.builder_of)
    paper: bool  # one of the paper's compared controllers
    train_config: str | None = None  # configs/train/*.yaml, relative to the repository root
    pid_config: str | None = None  # configs/pid/*.yaml
    in_sweep: bool = False  # the speed sweep (Fig. 8 / 9 protocol) and the robustness sweep
    in_fig8: bool = False  # drawn in Fig. 8 / 9 themselves (the paper's controllers and the references a reader needs);
    # the other in_sweep entries are drawn in the companion figure (`./reproduce.sh fig8-forms`)
    in_v_shape: bool = False  # Fig. 7
    in_fig7_forms: bool = False  # Fig. 7's companion (`./reproduce.sh fig7-forms`, issue 40), beside the shipped rsac
    in_training_curves: bool = False  # Fig. 6
    oracle: bool = False  # built from the run's true condition instead of the nominal config (a labelled reference)
    # reads each packet's age from its stamp (synchronised clocks, issue 39): told the age of what it measures, not the
    # run's condition; its own category in every verdict, never one of the hidden-delay controllers
    reads_stamp: bool = False
    adaptive: bool = False  # trained across conditions (configs/env_randomized.yaml)
    topology: str = "predecessor"  # what it reads in a formation: Eq. (9) only, or also the root's broadcast
    # which weights of a run folder it loads: "best" (policy_best.pt) or "final" (policy_final.pt)
    weights: str = "best"
    note: str = ""

    @property
    def evaluable(self) -> bool:
        """Can ``repro eval --controller NAME`` run it (SB3 baselines are shown in Fig. 6 only)."""
        return self.kind in ("policy", "residual", "pid", "observer", "adaptive_observer", "string_pid", "onnx")

    @property
    def learned(self) -> bool:
        """A trained actor with weight seeds (a whole policy or a residual on a classical base)."""
        return self.kind in ("policy", "residual")

    @property
    def algo(self) -> str | None:
        """The ``repro train`` algorithm of its config (None for a PID)."""
        if not self.train_config:
            return None
        from repro.config import load_train_config

        return load_train_config(self.train_path).algo

    @property
    def train_path(self) -> Path:
        """Its training config's path (an entry without one is a programming error)."""
        if self.train_config is None:
            raise ValueError(f"{self.name} has no train_config")
        return REPO_ROOT / self.train_config

    @property
    def pid_path(self) -> Path:
        """Its classical config's path (an entry without one is a programming error)."""
        if self.pid_config is None:
            raise ValueError(f"{self.name} has no pid_config")
        return REPO_ROOT / self.pid_config

    def checkpoint(self, seed: int = 0) -> Path | None:
        return CHECKPOINTS / self.name / f"seed{seed}" if self.kind in ("policy", "residual", "sb3") else None


_ENTRIES = (
    ControllerSpec(
        "rsac",
        "RSAC",
        "#d62728",
        "policy",
        True,
        "configs/train/rsac.yaml",
        in_sweep=True,
        in_fig8=True,
        in_v_shape=True,
        in_training_curves=True,
        note="recurrent SAC: the paper's actor on the paper's input; critic feed-forward on privileged state "
        "(training only), 8 pairs, 300k env steps",
    ),
    ControllerSpec(
        "rsac_prev_action",
        "RSAC + prev. action",
        "#ff7f0e",
        "policy",
        False,
        "configs/train/rsac_prev_action.yaml",
        in_sweep=True,
        in_v_shape=True,
        in_training_curves=True,
        note="named deviation: actor and critic also read the previous action",
    ),
    ControllerSpec(
        "rsac_two_lstm",
        "RSAC, two LSTMs (paper form)",
        "#bcbd22",
        "policy",
        False,
        "configs/train/rsac_two_lstm.yaml",
        in_sweep=True,
        in_v_shape=False,
        in_training_curves=False,
        note="the paper's two-LSTM actor-critic, symmetric inputs, 1 pair, 50k env steps",
    ),
    ControllerSpec(
        "sac",
        "SAC-MLP",
        "#1f77b4",
        "policy",
        True,
        "configs/train/sac.yaml",
        in_sweep=True,
        in_fig8=True,
        in_v_shape=True,
        in_training_curves=True,
        note="the paper's common network controller",
    ),
    ControllerSpec(
        "rsac_adaptive",
        "RSAC adaptive",
        "#7b0000",
        "policy",
        False,
        "configs/train/rsac_adaptive.yaml",
        in_sweep=True,
        in_v_shape=False,
        in_training_curves=False,
        adaptive=True,
        note="the shipped RSAC trained across delays, losses, noise, speeds, slots and plants, with CAPS smoothing",
    ),
    ControllerSpec(
        "rsac_prev_action_adaptive",
        "RSAC + prev. action, adaptive",
        "#b35900",
        "policy",
        False,
        "configs/train/rsac_prev_action_adaptive.yaml",
        in_sweep=True,
        in_v_shape=False,
        in_training_curves=False,
        adaptive=True,
        note="RSAC + previous action trained across conditions, with CAPS smoothing",
    ),
    ControllerSpec(
        "rsac_residual",
        "RSAC residual on the adaptive observer",
        "#17a589",
        "residual",
        False,
        "configs/train/rsac_residual.yaml",
        adaptive=True,
        in_sweep=True,
        in_fig7_forms=True,
        note="the recurrent actor as a bounded residual (0.25 of the command range) on pid_observer_adaptive, "
        "trained across conditions with CAPS on the total command",
    ),
    ControllerSpec(
        "rsac_residual_string",
        "RSAC residual on the string-damped observer",
        "#1b7837",
        "residual",
        False,
        "configs/train/rsac_residual_string.yaml",
        adaptive=True,
        weights="final",
        in_fig7_forms=True,
        note="rsac_residual's bounded residual on pid_observer_string, trained in chains of 1-5 followers under the "
        "paper's predecessor topology (issue 40); the last weights, as rsac_chain's",
    ),
    ControllerSpec(
        "rsac_residual_forming",
        "RSAC residual, trained to form",
        "#66c2a5",
        "residual",
        False,
        "configs/train/rsac_residual_forming.yaml",
        adaptive=True,
        weights="final",
        in_fig7_forms=True,
        note="rsac_residual's residual on pid_observer_adaptive trained in chains of 1-5 followers with Fig. 7's start "
        "errors in the draw of start offsets (issue 40); the weights its run chose on perturbed V starts (a run "
        "without that choice: its last weights)",
    ),
    ControllerSpec(
        "sac_adaptive",
        "SAC-MLP adaptive",
        "#0b3d6b",
        "policy",
        False,
        "configs/train/sac_adaptive.yaml",
        in_sweep=True,
        in_v_shape=False,
        in_training_curves=False,
        adaptive=True,
        note="memory-less control: SAC-MLP trained across conditions, with CAPS smoothing",
    ),
    # the chain-trained entries load their last weights: the best of 5 randomised pair evaluations is too noisy a
    # choice (issue 17's diagnosis: the 1M run's kept best was worse than its last weights at every point)
    ControllerSpec(
        "rsac_chain",
        "RSAC chain-trained",
        "#5e3c99",
        "policy",
        False,
        "configs/train/rsac_chain.yaml",
        weights="final",
        note="RSAC + previous action, adaptive recipe, trained in chains of 1-5 followers (paper's predecessor "
        "topology)",
    ),
    ControllerSpec(
        "rsac_chain_lp",
        "RSAC chain-trained, leader-predecessor",
        "#e66101",
        "policy",
        False,
        "configs/train/rsac_chain_lp.yaml",
        topology="leader_predecessor",
        weights="final",
        note="as rsac_chain, every follower also reading the root's broadcast pose and twist (9 inputs)",
    ),
    ControllerSpec(
        "pid",
        "PID",
        "#2ca02c",
        "pid",
        True,
        pid_config="configs/pid/paper.yaml",
        in_sweep=True,
        in_fig8=True,
        in_v_shape=True,
        note="the paper's gains",
    ),
    ControllerSpec(
        "pid_tuned",
        "PID re-tuned (reference)",
        "#7f7f7f",
        "pid",
        False,
        pid_config="configs/pid/tuned.yaml",
        in_v_shape=True,
        note="reference: gains re-tuned by hand (kp 2, ki 1)",
    ),
    ControllerSpec(
        "pid_observer",
        "PID + leader observer (reference)",
        "#e377c2",
        "observer",
        False,
        pid_config="configs/pid/observer.yaml",
        in_sweep=True,
        in_fig8=True,
        in_v_shape=True,
        note="reference: Kalman-estimated leader (slot) velocity as feedforward, delay-compensated",
    ),
    ControllerSpec(
        "pid_observer_stamped",
        "PID + observer, stamped packets (reference)",
        "#17becf",
        "observer",
        False,
        pid_config="configs/pid/observer.yaml",
        reads_stamp=True,
        note="reference (issue 39): pid_observer driven by each packet's age, read from its stamp on synchronised "
        "clocks (off by sensing.clock_sync_s); it learns the age of what it measures, not the run's condition",
    ),
    ControllerSpec(
        "pid_observer_adaptive",
        "PID + adaptive observer (reference)",
        "#6a3d9a",
        "adaptive_observer",
        False,
        pid_config="configs/pid/observer_adaptive.yaml",
        in_sweep=True,
        in_fig7_forms=True,
        note="reference: the observer PID over a bank of delay and noise hypotheses (MMAE), built from the "
        "nominal config and the training ranges, never told the condition; blended toward a raw PID where "
        "its measured noise or packet loss is high",
    ),
    ControllerSpec(
        "pid_observer_oracle",
        "PID + observer, oracle (reference)",
        "#f7b6d2",
        "observer",
        False,
        pid_config="configs/pid/observer.yaml",
        oracle=True,
        note="labelled reference: the observer built from the run's TRUE delay and noise (no deployed robot "
        "knows them)",
    ),
    ControllerSpec(
        "pid_observer_string",
        "PID + observer, string-damped (reference)",
        "#8c6d31",
        "observer",
        False,
        pid_config="configs/pid/observer_string.yaml",
        note="reference for long chains: the observer PID re-tuned on a column (no integral, partial feedforward)",
    ),
    ControllerSpec(
        "pid_leader_predecessor",
        "PID leader-predecessor (reference)",
        "#393b79",
        "string_pid",
        False,
        pid_config="configs/pid/leader_predecessor.yaml",
        topology="leader_predecessor",
        note="reference for long chains: own-leader and root-slot feedback, the root's broadcast twist fed forward",
    ),
    ControllerSpec("td3", "TD3", "#9467bd", "sb3", True, "configs/train/td3.yaml", in_training_curves=True),
    ControllerSpec("ddpg", "DDPG", "#8c564b", "sb3", True, "configs/train/ddpg.yaml", in_training_curves=True),
    ControllerSpec(
        "sb3_sac",
        "SB3 SAC",
        "#17becf",
        "sb3",
        False,
        "configs/train/sb3_sac.yaml",
        in_training_curves=True,
        note="stable-baselines3's SAC, a check of our SAC update",
    ),
)
REGISTRY: dict[str, ControllerSpec] = {e.name: e for e in _ENTRIES}

# The rosters and defaults the commands and experiments use, named here so that no other package
# file spells a controller's name (tests/test_layering.py guards it).
DEFAULT_CONTROLLER = "rsac"  # `repro eval`, `repro bench --train-steps`, `repro check` when none is named
PAPER_FORM = "rsac_two_lstm"  # the paper's RSAC exactly as written (fidelity runs, the ladder, cost estimates)
PAPER_PID, TUNED_PID, OBSERVER_PID = "pid", "pid_tuned", "pid_observer"
DEFAULT_FORMATION_CONTROLLER = "pid_tuned"  # `repro eval formation|formation-cost`
DEFAULT_SWEEP_CONTROLLER = "pid"  # `repro sweep eval`
COST_CONTROLLER = "pid"  # the per-step cost of the world itself (V shape, `repro bench`)
RESIDUAL = "rsac_residual"  # the learned controller of issue 26: a residual on the adaptive observer-PID
ADAPTIVE_CLASSICAL = "pid_observer_adaptive"  # the classical controller that adapts (delay and noise hypotheses)
DIAGNOSED_ADAPTIVE = "rsac_prev_action_adaptive"  # the adaptive form the one-change diagnosis varies (RESULTS)
NOMINAL_OF_DIAGNOSED = "rsac_prev_action"  # the same form trained in the nominal condition only (a reference column)
MEMORYLESS = "sac"  # SAC-MLP: the memory-less control of the ladder and the learner checks
STRING_REFERENCES = ("pid_leader_predecessor", "pid_observer_string")  # `repro tune string`
# trained in chains (issue 18), each with the pair-trained recipe it changes in one thing (the collection scene):
# their 3 weight seeds run the columns (`./reproduce.sh formations`, results/formations/seeds/)
STRING_TRAINED = {"rsac_chain": "rsac_prev_action_adaptive", "rsac_chain_lp": "rsac_prev_action_adaptive"}
STRING_RESIDUAL = "rsac_residual_string"  # issue 40: the learned controller of the paper's topology at scale
FORMING_RESIDUAL = "rsac_residual_forming"  # issue 40: the learned controller trained to form the V fast
# the 100-robot column's roster (issue 40): the string references, the learned entries of the topology issues and
# the pair-trained ones they are compared with
LONG_COLUMN_CONTROLLERS = (
    "pid_observer_string",
    STRING_RESIDUAL,
    "rsac_chain",
    RESIDUAL,
    ADAPTIVE_CLASSICAL,
    TUNED_PID,
)
BENCH_CONTROLLERS = ("rsac", "onnx_rsac", "sac", "pid", "pid_observer")  # onnx_rsac: rsac exported to ONNX
CLASSICAL_REFERENCES = (
    PAPER_PID,
    TUNED_PID,
    OBSERVER_PID,
    ADAPTIVE_CLASSICAL,
)  # the fair classical controllers (nominal config)
SB3_CHECK = ("checkpoints/ablations/sac_50k/seed0", "sb3_sac")  # our SAC-MLP and SB3's SAC at the same 50k budget
LADDER_LEARNERS = {"rsac_two_lstm": "configs/train/rsac_two_lstm.yaml", "sac": "configs/ablations/sac_50k.yaml"}
LADDER_REFERENCE = "pid_tuned"


def resolve(controller: str | ControllerSpec) -> ControllerSpec:
    """The spec of a registry name, of ``onnx:FILE`` (an exported actor: kind ``onnx``), or ``controller`` itself when
    it already is one -- resolve once at the entry and hand the spec on."""
    if isinstance(controller, ControllerSpec):
        return controller
    if controller.startswith("onnx:"):
        return ControllerSpec(controller, controller, "#000000", "onnx", False, note="an exported actor (repro export)")
    return get(controller)


def get(name: str) -> ControllerSpec:
    from repro.io import ReproError

    if name not in REGISTRY:
        raise ReproError(f"unknown controller {name!r}; choose one of {', '.join(REGISTRY)}")
    return REGISTRY[name]


def evaluable() -> list[str]:
    return [e.name for e in _ENTRIES if e.evaluable]


def string_controllers() -> list[str]:
    """Every controller the string columns run (``./reproduce.sh formations``): the evaluable ones but the oracle,
    the string references first (the formation figure's paths panel and the recording show the first one)."""
    names = [e.name for e in _ENTRIES if e.evaluable and not e.oracle]
    return [n for n in STRING_REFERENCES if n in names] + [n for n in names if n not in STRING_REFERENCES]


def string_seed_runs() -> list[tuple[str, str]]:
    """(controller, topology) of the columns' weight-seed runs: the string-trained ones and their pair-trained bases."""
    out = [(c, get(c).topology) for c in STRING_TRAINED]
    return out + sorted({(b, get(b).topology) for b in STRING_TRAINED.values()} - set(out))


def long_column_controllers() -> tuple[str, ...]:
    """The 100-robot column's roster (``./reproduce.sh formations``, issue 40)."""
    return LONG_COLUMN_CONTROLLERS


def trainable() -> list[str]:
    return [e.name for e in _ENTRIES if e.train_config]


def paper_baselines() -> tuple[str, ...]:
    """The paper's compared controllers the shipped RSAC must beat in Fig. 8 (the paper-gain PID, SAC-MLP)."""
    return tuple(e.name for e in _ENTRIES if e.paper and e.in_sweep and e.name != DEFAULT_CONTROLLER)


def adaptive_controllers() -> tuple[str, ...]:
    """The whole-command policies trained across conditions (issue 17); the residual is reported on its own."""
    return tuple(e.name for e in _ENTRIES if e.adaptive and e.kind == "policy")


def classical_references() -> tuple[str, ...]:
    return CLASSICAL_REFERENCES


def sweep_controllers() -> tuple[str, ...]:
    return tuple(e.name for e in _ENTRIES if e.in_sweep)


def fig8_controllers() -> tuple[str, ...]:
    """Drawn in Fig. 8 / 9 (`./reproduce.sh fig8`): the paper's controllers and the references a reader needs."""
    return tuple(e.name for e in _ENTRIES if e.in_fig8)


def fig8_form_controllers() -> tuple[str, ...]:
    """The other speed-sweep entries, drawn in the companion figure (`./reproduce.sh fig8-forms`)."""
    return tuple(e.name for e in _ENTRIES if e.in_sweep and not e.in_fig8)


def v_shape_controllers() -> tuple[str, ...]:
    return tuple(e.name for e in _ENTRIES if e.in_v_shape)


def fig7_form_controllers() -> tuple[str, ...]:
    """Fig. 7's companion (`./reproduce.sh fig7-forms`): the shipped rsac (the reproduction), then the newer entries."""
    return (DEFAULT_CONTROLLER, *(e.name for e in _ENTRIES if e.in_fig7_forms))


def training_curve_algos() -> tuple[str, ...]:
    return tuple(e.name for e in _ENTRIES if e.in_training_curves)


def label(name: str) -> str:
    return REGISTRY[name].label if name in REGISTRY else name


def color(name: str) -> str | None:
    return REGISTRY[name].color if name in REGISTRY else None
