"""The novel inputs in ``render.inputs``: which names the workflow renders (read at DAG build)."""

from __future__ import annotations

from pathlib import Path


def input_names(folder: str | Path | None) -> list[str]:
    """Names of the renderable inputs in ``folder`` (a TextGrid, or a wav with a txt)."""
    if not folder:
        return []
    root = Path(folder)
    if not root.is_dir():
        raise FileNotFoundError(f"render.inputs: folder {root} does not exist")
    names = {p.stem for p in root.glob("*.TextGrid")}
    names |= {p.stem for p in root.glob("*.wav") if (root / f"{p.stem}.txt").is_file()}
    return sorted(names)
