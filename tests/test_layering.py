"""Architecture guards: imports run one way through the layers; controller names live in the registry."""

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PKG = ROOT / "repro"
# the layers, lowest first (README "Layout", repro/__init__.py): a module may import its own layer and the ones below
LAYERS = [
    "io",
    "extras",
    "config",
    "results",
    "registry",
    "runs",
    "sim",
    "envs",
    "rollout",
    "learn",
    "control",
    "viz",
    "experiments",
    "report",
    "paper",
    "cli",
]


def layer_of(module: str) -> int | None:
    parts = module.split(".")
    if parts[0] != "repro" or len(parts) < 2:
        return None
    return LAYERS.index(parts[1]) if parts[1] in LAYERS else None


def imports_of(path: Path) -> list[tuple[int, str]]:
    """(line, module) of every repro import in a file, at any depth (function-level imports count too)."""
    out = []
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            out.append((node.lineno, node.module))
            if node.module == "repro":  # `from repro import registry`
                out += [(node.lineno, f"repro.{a.name}") for a in node.names]
        elif isinstance(node, ast.Import):
            out += [(node.lineno, a.name) for a in node.names]
    return [(n, m) for n, m in out if m.startswith("repro.")]


def module_name(path: Path) -> str:
    rel = path.relative_to(ROOT).with_suffix("")
    return ".".join(rel.parts[:-1] if rel.name == "__init__" else rel.parts)


def test_every_package_module_belongs_to_a_layer():
    unplaced = [
        module_name(p) for p in PKG.rglob("*.py") if layer_of(module_name(p)) is None and p != PKG / "__init__.py"
    ]
    assert not unplaced, f"modules outside the layer list {LAYERS}: {unplaced}"


def test_imports_run_down_the_layers_only():
    bad = []
    for p in sorted(PKG.rglob("*.py")):
        me = layer_of(module_name(p))
        if me is None:
            continue
        for line, mod in imports_of(p):
            them = layer_of(mod)
            if them is not None and them > me:
                bad.append(f"{p.relative_to(ROOT)}:{line} ({LAYERS[me]}) imports {mod} ({LAYERS[them]})")
    assert not bad, "imports against the layer order " + " -> ".join(LAYERS) + ":\n" + "\n".join(bad)


def test_the_layer_order_is_stated_where_people_read_it():
    order = " → ".join(LAYERS[:-3]) + " → report/paper → cli"
    assert order in (ROOT / "README.md").read_text(), order
    assert order in (PKG / "__init__.py").read_text(), order


def _kind_or_algo_literals(tree: ast.AST) -> set[int]:
    """ids of string literals compared with ``.kind`` / ``.algo`` (a controller kind such as "pid", an
    algorithm such as "rsac": the same words, other vocabularies)."""

    def names_field(x) -> bool:  # x.kind, x.algo, c["kind"], c["algo"]
        return (isinstance(x, ast.Attribute) and x.attr in ("kind", "algo")) or (
            isinstance(x, ast.Subscript) and isinstance(x.slice, ast.Constant) and x.slice.value in ("kind", "algo")
        )

    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Compare):
            sides = [node.left, *node.comparators]
            if any(names_field(x) for x in sides):
                out |= {id(c) for x in sides for c in ast.walk(x) if isinstance(c, ast.Constant)}
        if isinstance(node, ast.Dict):  # {"algo": "rsac"}: an algorithm
            out |= {
                id(v)
                for k, v in zip(node.keys, node.values, strict=True)
                if isinstance(k, ast.Constant) and k.value in ("kind", "algo") and isinstance(v, ast.Constant)
            }
    return out


def test_controller_names_are_spelled_only_in_the_registry():
    """A controller's name as a string literal appears only in repro/registry.py (and configs, tests, docs):
    everything else asks the registry (its entries' flags, kinds, defaults and rosters). config.py is
    exempt: its ``algo`` field lists the training algorithms, whose names some controllers share."""
    from repro import registry

    names = set(registry.REGISTRY) | {"onnx_" + n for n in registry.REGISTRY}
    bad = []
    for p in sorted(PKG.rglob("*.py")):
        if p in (PKG / "registry.py", PKG / "config.py"):
            continue
        tree = ast.parse(p.read_text())
        skip = _kind_or_algo_literals(tree)
        for node in ast.walk(tree):
            if (
                isinstance(node, ast.Constant)
                and isinstance(node.value, str)
                and node.value in names
                and id(node) not in skip
            ):
                bad.append(f"{p.relative_to(ROOT)}:{node.lineno} {node.value!r}")
    assert not bad, "controller names spelled outside the registry:\n" + "\n".join(bad)


def test_the_guards_see_real_violations(tmp_path):
    """The guards above would fail on a violation (they are not vacuous)."""
    f = tmp_path / "x.py"
    f.write_text("def f():\n    from repro.viz import recording\n")
    assert imports_of(f) == [(2, "repro.viz")] and layer_of("repro.viz") > layer_of("repro.learn")
    tree = ast.parse("spec.kind == 'pid'\nname = 'pid'\n")
    skipped = _kind_or_algo_literals(tree)
    flagged = [
        n.lineno for n in ast.walk(tree) if isinstance(n, ast.Constant) and n.value == "pid" and id(n) not in skipped
    ]
    assert flagged == [2]  # a kind comparison is exempt, a bare name is caught
