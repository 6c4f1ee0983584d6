"""Read a recording back (``rerun.chunk.RrdReader``, no extra dependency): what does it hold?"""

from __future__ import annotations

import json
from collections import defaultdict
from pathlib import Path

import numpy as np

from repro.io import RecordingError


def read_chunks(path: str | Path):
    import rerun.chunk as rc

    return rc.RrdReader(str(path)).stream().to_chunks()


def scalar_series(chunks, entity: str) -> tuple[np.ndarray, np.ndarray]:
    """(step indices, values) of a Scalars entity, rows summed across chunks, sorted by step."""
    steps: list[int] = []
    vals: list[float] = []
    for c in chunks:
        if c.entity_path != entity or c.is_static:
            continue
        rb = c.to_record_batch()
        names = rb.schema.names
        if "Scalars:scalars" not in names:
            continue
        steps.extend(rb.column(names.index("step")).to_pylist())
        vals.extend(v[0] if v else np.nan for v in rb.column(names.index("Scalars:scalars")).to_pylist())
    order = np.argsort(steps)
    return np.asarray(steps)[order], np.asarray(vals, dtype=np.float64)[order]


def check_recording(path: str | Path) -> None:
    """A one-line RecordingError unless ``path`` is a complete, readable .rrd (``rerun rrd verify``-like)."""
    import rerun.chunk as rc

    path = Path(path)
    if not path.is_file():
        raise RecordingError(f"{path}: recording not found")
    try:
        chunks = rc.RrdReader(str(path)).stream().to_chunks()
    except Exception as exc:
        raise RecordingError(f"{path}: not a readable Rerun recording ({type(exc).__name__})") from None
    if not chunks:
        raise RecordingError(f"{path}: holds no data (not a Rerun recording, or truncated)")


def inspect_recording(path: str | Path) -> dict:
    import rerun.chunk as rc

    path = Path(path)
    if not path.is_file():
        raise RecordingError(f"{path}: recording not found")
    try:
        reader = rc.RrdReader(str(path))
        chunks = reader.stream().to_chunks()
    except Exception as exc:
        raise RecordingError(f"{path}: not a readable Rerun recording ({type(exc).__name__})") from None
    rows: dict[str, int] = defaultdict(int)
    timelines: set[str] = set()
    steps: set[int] = set()
    duration = 0.0
    props: dict[str, str] = {}
    for c in chunks:
        rows[c.entity_path] += c.num_rows
        timelines.update(c.timeline_names)
        rb = c.to_record_batch()
        names = rb.schema.names
        if "step" in names:
            steps.update(rb.column(names.index("step")).to_pylist())
        if "sim_time" in names:
            t = rb.column(names.index("sim_time")).cast("int64").to_pylist()
            duration = max(duration, max(t) / 1e9 if t else 0.0)
        if c.entity_path == "/__properties/repro":
            for n in names:
                if n.startswith("rerun.") or n in ("sim_time", "step", "log_time"):
                    continue
                v = rb.column(names.index(n)).to_pylist()[0]
                props[n.split(":")[-1]] = v[0] if isinstance(v, list) and v else v
    errors = {}
    for ent in sorted(rows):
        if "/metrics/distance_error/" in ent or "/metrics/angle_error_deg/" in ent:
            _, v = scalar_series(chunks, ent)
            errors[ent] = {"mean": float(np.nanmean(v)), "max": float(np.nanmax(v)), "n": len(v)}
    return {
        "entities": dict(rows),
        "timelines": sorted(timelines),
        "steps": len(steps),
        "duration_s": duration,
        "properties": props,
        "errors": errors,
        "blueprints": len(reader.blueprints()),
        "recordings": [json.dumps(s.recording_id) for s in reader.recordings()],
    }


def summarize_entities(
    entities: dict[str, int], robots: list[str]
) -> tuple[dict[str, int], dict[str, tuple[int, int]]]:
    """Split entity rows into (other entities, robot models): each robot's URDF geometry, its static
    transforms and its joint transforms fold into one (entities, rows) pair per robot."""
    models: dict[str, list[int]] = {}
    rest: dict[str, int] = {}
    for ent, n in entities.items():
        parts = ent.strip("/").split("/")
        robot = None
        if parts and parts[0] in robots:
            robot = parts[0]
        elif (parts[0] == "tf_static" and len(parts) > 1 and parts[1] in robots) or (
            parts[0] == "tf" and len(parts) > 2 and parts[1] in robots
        ):
            robot = parts[1]
        if robot is None:
            rest[ent] = n
        else:
            m = models.setdefault(robot, [0, 0])
            m[0] += 1
            m[1] += n
    return rest, {r: (m[0], m[1]) for r, m in models.items()}
