"""The robot URDF is valid for an independent parser and matches the documented model."""

import numpy as np
import yourdfpy

from repro.config import EnvConfig, resolve_repo_path
from repro.sim.world import planar_urdf


def test_urdf_valid_for_yourdfpy():
    robot = yourdfpy.URDF.load(str(resolve_repo_path(EnvConfig().robot.urdf)))
    assert robot.validate()
    links = {l.name: l for l in robot.robot.links}
    assert set(links) == {"base_link", "wheel_fl", "wheel_fr", "wheel_rl", "wheel_rr"}
    mass = sum(l.inertial.mass for l in links.values())
    assert 15 < mass < 30
    for l in links.values():
        assert np.all(np.linalg.eigvalsh(l.inertial.inertia) > 0)
    wheels = [j for j in robot.robot.joints if j.type == "continuous"]
    assert len(wheels) == 4
    rc = EnvConfig().robot
    for j in wheels:
        x, y, z = j.origin[:3, 3]
        assert (
            abs(abs(x) - rc.half_length) < 1e-9
            and abs(abs(y) - rc.half_width) < 1e-9
            and abs(z - rc.wheel_radius) < 1e-9
        )
    # rollers drawn on every wheel; wheels carry no collision geometry (they never touch the floor)
    assert all(
        len(links[f"wheel_{w}"].visuals) == 9 and not links[f"wheel_{w}"].collisions for w in ("fl", "fr", "rl", "rr")
    )


def test_planar_copy_has_virtual_joints_and_no_visuals():
    text = planar_urdf(resolve_repo_path(EnvConfig().robot.urdf)).read_text()
    assert "<visual" not in text and 'name="planar_x"' in text and 'name="planar_yaw"' in text


def test_planar_copy_is_written_under_a_temp_name_of_its_own(tmp_path, monkeypatch):
    """Two trainings started together both write the cached copy: neither may trip on the other's
    half-written file (the old fixed `<name>.tmp` made the second one fail). Simulated exactly: the
    fixed name is taken by another writer's entry, and the copy is still written whole."""
    import tempfile

    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))
    urdf = resolve_repo_path(EnvConfig().robot.urdf)
    for keep in (False, True):
        out = planar_urdf(urdf, keep_visuals=keep)
        out.with_suffix(".tmp").mkdir(exist_ok=True)  # what another process holds at the old fixed name
        out.unlink()
        again = planar_urdf(urdf, keep_visuals=keep)
        assert again == out and 'name="planar_yaw"' in again.read_text()
        assert ("<visual" in again.read_text()) == keep
    assert not [p for p in tmp_path.iterdir() if p.is_file() and p.suffix != ".urdf"]
