"""Fetch a corpus into its folder and verify it against a sha256sum listing.

Sources
-------
- a folder in the corpus layout (a path, or a ``file://`` URL): the listed files
  are copied;
- archives (zip, tar, tar.gz) under a base URL (``https://``, ``file://``) or a
  folder: each is downloaded and the listed files are taken from it by file name
  (an archive's own folder structure does not matter). For GRID from its official
  source (Zenodo record 3625687) that is ``s1.zip`` (videos) and ``alignments.zip``.

Every file of the listing must arrive with its checksum; the folder appears only
once all have (it is built beside the destination and renamed into place).
"""

from __future__ import annotations

import hashlib
import logging
import shutil
import tarfile
import tempfile
import urllib.parse
import urllib.request
import zipfile
from pathlib import Path

from ..atomic import atomic_dir
from ..errors import InputError
from ..logs import Progress

log = logging.getLogger(__name__)
CHUNK = 1 << 20


def read_checksums(path: str | Path) -> dict[str, str]:
    """A sha256sum listing as ``{relative path: hex digest}``."""
    path = Path(path)
    out = {}
    for lineno, line in enumerate(path.read_text().splitlines(), 1):
        if not line.strip():
            continue
        parts = line.split(maxsplit=1)
        if len(parts) != 2 or len(parts[0]) != 64:
            raise InputError(path, f"line {lineno}: expected '<sha256>  <path>', got {line!r}")
        out[parts[1].strip().lstrip("*")] = parts[0].lower()
    if not out:
        raise InputError(path, "checksum listing is empty")
    return out


def sha256(path: str | Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(CHUNK), b""):
            h.update(block)
    return h.hexdigest()


def _local_path(source: str) -> Path | None:
    """The local path a source names (a path or a file:// URL), or None for a remote URL."""
    parsed = urllib.parse.urlparse(source)
    if parsed.scheme == "file":
        return Path(urllib.request.url2pathname(parsed.path))
    if parsed.scheme in ("", ) or len(parsed.scheme) == 1:  # plain path (or a Windows drive letter)
        return Path(source)
    return None


def _download(url: str, dest: Path) -> None:
    log.info("downloading %s", url)
    try:
        with urllib.request.urlopen(url) as resp, open(dest, "wb") as out:
            total = int(resp.headers.get("Content-Length") or 0)
            done = 0
            for block in iter(lambda: resp.read(CHUNK), b""):
                out.write(block)
                done += len(block)
                if done % (64 * CHUNK) < CHUNK:
                    log.info("  %d MB of %s", done >> 20, f"{total >> 20} MB" if total else "?")
    except OSError as err:
        raise InputError(url, f"download failed: {err}") from err


def _unpack(archive: Path, wanted: dict[str, str], out: Path) -> set[str]:
    """Extract the members whose file name is a key of ``wanted`` (name -> relative path); return the names found."""
    found = set()
    try:
        if zipfile.is_zipfile(archive):
            with zipfile.ZipFile(archive) as zf:
                for info in zf.infolist():
                    name = Path(info.filename).name
                    if not info.is_dir() and name in wanted:
                        target = out / wanted[name]
                        target.parent.mkdir(parents=True, exist_ok=True)
                        with zf.open(info) as src, open(target, "wb") as dst:
                            shutil.copyfileobj(src, dst, CHUNK)
                        found.add(name)
        elif tarfile.is_tarfile(archive):
            with tarfile.open(archive) as tf:
                for member in tf:
                    name = Path(member.name).name
                    if member.isfile() and name in wanted:
                        target = out / wanted[name]
                        target.parent.mkdir(parents=True, exist_ok=True)
                        with tf.extractfile(member) as src, open(target, "wb") as dst:
                            shutil.copyfileobj(src, dst, CHUNK)
                        found.add(name)
        else:
            raise InputError(archive, "not a zip or tar archive")
    except (zipfile.BadZipFile, tarfile.TarError, EOFError) as err:
        raise InputError(archive, f"corrupt archive: {err}") from err
    return found


def fetch(source: str, *, archives: list[str], checksums: str | Path, dest: str | Path) -> int:
    """Fetch every file of the ``checksums`` listing from ``source`` into ``dest``; return how many.

    Raises
    ------
    InputError
        A file is missing from the source, a checksum differs, a download fails or
        an archive is corrupt; ``dest`` is then left as it was.
    """
    listing = read_checksums(checksums)
    dest = Path(dest)
    with atomic_dir(dest) as tmp:
        if archives:
            by_name = {Path(rel).name: rel for rel in listing}
            if len(by_name) != len(listing):
                raise InputError(checksums, "file names in the listing are not unique; cannot match archive members")
            found: set[str] = set()
            with tempfile.TemporaryDirectory(dir=tmp.parent) as dl:
                for name in archives:
                    local = _local_path(source)
                    archive = (local / name) if local is not None else Path(dl) / name
                    if local is None:
                        _download(source.rstrip("/") + "/" + urllib.parse.quote(name), archive)
                    elif not archive.is_file():
                        raise InputError(archive, "archive does not exist")
                    found |= _unpack(archive, by_name, tmp)
            missing = sorted(by_name[n] for n in by_name if n not in found)
            if missing:
                raise InputError(source, f"{len(missing)} listed files are in none of the archives "
                                         f"{', '.join(archives)}: {', '.join(missing[:5])}")
        else:
            root = _local_path(source)
            if root is None or not root.is_dir():
                raise InputError(source, "a source without archives must be a folder or a file:// URL of one")
            for rel in listing:
                src = root / rel
                if not src.is_file():
                    raise InputError(src, "listed in the checksums but missing from the source")
                (tmp / rel).parent.mkdir(parents=True, exist_ok=True)
                shutil.copyfile(src, tmp / rel)
        progress = Progress(log, "verified files", len(listing))
        for rel, digest in listing.items():
            got = sha256(tmp / rel)
            if got != digest:
                raise InputError(f"{source} ({rel})", f"checksum mismatch: expected {digest}, got {got}")
            progress.step()
        shutil.copyfile(checksums, tmp / "SHA256SUMS")
    log.info("fetched and verified %d files into %s", len(listing), dest)
    return len(listing)
