"""Which utterance ids a run works on, known when the workflow is parsed (the DAG is static)."""

from __future__ import annotations

from pathlib import Path

from ..corpus.sources import SourceUtterance, read_id_list, scan, select
from ..errors import InputError
from ..synthetic.ids import utterance_ids


def _requested_ids(corpus: dict, root: Path) -> list[str] | None:
    ids = corpus.get("ids")
    if isinstance(ids, str):
        return read_id_list(root / ids)
    return ids


def sources(corpus: dict, root: str | Path = ".") -> list[SourceUtterance]:
    """The source utterances of a grid or folder corpus, restricted to ``corpus.ids``."""
    root = Path(root)
    found = scan(corpus["kind"], root / corpus["path"])
    ids = _requested_ids(corpus, root)
    return select(found, ids, str(corpus["ids"]) if isinstance(corpus.get("ids"), str) else "corpus.ids")


def ids_for(corpus: dict, root: str | Path = ".") -> list[str]:
    """Utterance ids of the configured corpus.

    synthetic: generated ids (``corpus.ids`` may pick a subset); grid/folder being
    fetched: ``corpus.ids`` or else the ids of the checksum listing; otherwise the
    ids found in ``corpus.path``. With ``corpus.on_error: fail`` a problem visible
    from the file names alone (a missing transcript, a duplicate id) raises here,
    before any job runs; every such problem is listed.
    """
    root = Path(root)
    if corpus["kind"] == "synthetic":
        ids = utterance_ids(corpus["synthetic"]["n_utterances"])
        wanted = _requested_ids(corpus, root)
        if wanted is not None:
            unknown = sorted(set(wanted) - set(ids))
            if unknown:
                raise InputError("corpus.ids", f"not ids of this synthetic corpus: {', '.join(unknown[:10])}")
            ids = [i for i in ids if i in set(wanted)]
        return ids
    if corpus["fetch"]["enabled"] and not (root / corpus["path"]).is_dir():
        return _requested_ids(corpus, root) or read_id_list(root / corpus["fetch"]["checksums"])
    found = sources(corpus, root)
    problems = [u for u in found if u.problem]
    if problems and corpus["on_error"] == "fail":
        lines = "\n  ".join(f"{u.problem_path}: {u.problem}" for u in problems)
        raise InputError(corpus["path"], f"{len(problems)} utterance(s) cannot be ingested "
                                         f"(set corpus.on_error: skip to leave them out):\n  {lines}")
    return [u.uid for u in found]
