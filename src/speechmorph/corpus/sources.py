"""Where the utterances of a corpus come from, per corpus kind, before anything is decoded.

Kinds
-----
``grid``
    ``<root>/video/<id>.mpg`` with ``<root>/align/<id>.align`` (GRID's word
    alignment; the transcript is its words).
``folder``
    ``<root>/<id>.{mp4,mov,mkv,avi,mpg}`` with ``<root>/<id>.txt`` (the
    transcript) and optionally ``<root>/<id>.TextGrid`` (an alignment).
``synthetic``
    The ``folder`` layout, written by the synthetic generator.

A scan only looks at file names; problems it can see (a missing transcript, a
duplicate id) are attached to the utterance, so that the workflow fails before any
job with ``corpus.on_error: fail``, or reports the utterance as skipped.
"""

from __future__ import annotations

from collections import defaultdict
from dataclasses import dataclass
from pathlib import Path

from ..errors import InputError

VIDEO_EXTENSIONS = (".mp4", ".mov", ".mkv", ".avi", ".mpg")


@dataclass(frozen=True)
class SourceUtterance:
    """One utterance as found on disk.

    Attributes
    ----------
    uid : str
        Utterance id (file stem).
    video : Path or None
        The audiovisual file.
    transcript : Path or None
        ``.txt`` transcript (folder kind) or ``.align`` word alignment (grid kind).
    alignment : Path or None
        A time alignment shipped with the corpus (``.TextGrid`` or ``.align``).
    problem : str or None
        Why the utterance cannot be ingested, when the file names already show it.
    problem_path : Path or None
        The file or folder the problem is about.
    """

    uid: str
    video: Path | None
    transcript: Path | None
    alignment: Path | None = None
    problem: str | None = None
    problem_path: Path | None = None


def scan(kind: str, root: str | Path) -> list[SourceUtterance]:
    """All utterances of a corpus of ``kind`` under ``root``, sorted by id.

    Raises
    ------
    InputError
        ``root`` (or a folder the layout requires) does not exist, or holds no
        utterance at all.
    """
    root = Path(root)
    if not root.is_dir():
        raise InputError(root, f"corpus folder does not exist (corpus.kind: {kind})")
    if kind == "grid":
        found = _scan_grid(root)
    elif kind in ("folder", "synthetic"):
        found = _scan_folder(root)
    else:
        raise ValueError(f"unknown corpus kind {kind!r}")
    if not found:
        raise InputError(root, f"no utterances found for corpus kind {kind!r} (expected {_layout(kind)})")
    return sorted(found, key=lambda u: u.uid)


def _layout(kind: str) -> str:
    if kind == "grid":
        return "video/<id>.mpg and align/<id>.align"
    return "<id>.{" + ",".join(e[1:] for e in VIDEO_EXTENSIONS) + "} with <id>.txt"


def _visible(folder: Path) -> list[Path]:
    """Entries of ``folder`` except hidden ones (such as files being written, ``.<name>.<random>``)."""
    return [p for p in folder.iterdir() if not p.name.startswith(".")]


def _group_by_id(paths: list[Path]) -> dict[str, list[Path]]:
    """Group files by id; ids differing only in case count as the same id."""
    groups: dict[str, list[Path]] = defaultdict(list)
    for p in paths:
        groups[p.stem.casefold()].append(p)
    return groups


def _duplicate(uid: str, paths: list[Path]) -> SourceUtterance:
    names = ", ".join(sorted(p.name for p in paths))
    return SourceUtterance(uid, None, None, problem=f"duplicate id {uid!r}: {names}", problem_path=paths[0].parent)


def _scan_grid(root: Path) -> list[SourceUtterance]:
    for sub in ("video", "align"):
        if not (root / sub).is_dir():
            raise InputError(root / sub, "GRID corpus folder lacks this sub-folder (expected video/ and align/)")
    videos = _group_by_id([p for p in _visible(root / "video") if p.suffix.lower() == ".mpg"])
    aligns = _group_by_id([p for p in _visible(root / "align") if p.suffix.lower() == ".align"])
    out = []
    for key in sorted(set(videos) | set(aligns)):
        vids, als = videos.get(key, []), aligns.get(key, [])
        uid = (vids or als)[0].stem
        if len(vids) > 1 or len(als) > 1:
            out.append(_duplicate(uid, vids if len(vids) > 1 else als))
        elif not vids:
            out.append(SourceUtterance(uid, None, als[0], als[0], "no video for this alignment", als[0]))
        elif not als:
            missing = root / "align" / f"{uid}.align"
            out.append(SourceUtterance(uid, vids[0], None, None, f"missing transcript: {missing} does not exist", vids[0]))
        else:
            out.append(SourceUtterance(uid, vids[0], als[0], als[0]))
    return out


def _scan_folder(root: Path) -> list[SourceUtterance]:
    videos = _group_by_id([p for p in _visible(root) if p.suffix.lower() in VIDEO_EXTENSIONS and p.is_file()])
    out = []
    for key in sorted(videos):
        vids = videos[key]
        uid = vids[0].stem
        if len(vids) > 1:
            out.append(_duplicate(uid, vids))
            continue
        transcript = root / f"{uid}.txt"
        textgrid = root / f"{uid}.TextGrid"
        alignment = textgrid if textgrid.exists() else None
        if not transcript.exists():
            out.append(SourceUtterance(uid, vids[0], None, alignment,
                                       f"missing transcript: {transcript} does not exist", vids[0]))
        else:
            out.append(SourceUtterance(uid, vids[0], transcript, alignment))
    return out


def select(utterances: list[SourceUtterance], ids: list[str] | None, source: str) -> list[SourceUtterance]:
    """Keep the utterances whose id is in ``ids`` (all when ``ids`` is None).

    Raises
    ------
    InputError
        An id in ``ids`` is not in the corpus (``source`` names where the ids came from).
    """
    if ids is None:
        return utterances
    by_id = {u.uid: u for u in utterances}
    missing = [i for i in ids if i not in by_id]
    if missing:
        shown = ", ".join(missing[:10]) + (" ..." if len(missing) > 10 else "")
        raise InputError(source, f"{len(missing)} listed ids are not in the corpus: {shown}")
    return [by_id[i] for i in dict.fromkeys(ids)]


def read_id_list(path: str | Path) -> list[str]:
    """Ids from a text file: the last token of each non-empty line, extension stripped.

    Accepts a plain list (one id per line) or a ``sha256sum`` listing such as
    GRID's ``SHA256SUMS`` (``<hash>  video/<id>.mpg``), of which only video lines count.
    """
    path = Path(path)
    if not path.is_file():
        raise InputError(path, "id list does not exist")
    ids = []
    for line in path.read_text().splitlines():
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        name = line.split()[-1].lstrip("*")
        if "/" in name and not name.startswith("video/"):
            continue
        ids.append(Path(name).stem)
    return list(dict.fromkeys(ids))
