"""Which of a rule's params its code really reads: the check behind "each rule's params hold exactly
the configuration keys its code reads" (a param the code never reads would rerun the rule for
nothing when it changes).

With ``SPEECHMORPH_RECORD_PARAMS=<folder>`` in the environment, :func:`record` (called by
:func:`speechmorph.logs.start_job`) puts a recording proxy in front of the job's ``params``: a
param read as a whole (a number, a list, a string) counts as read; a dict param is wrapped so that
each key the code looks up counts, and iterating over a dict (``items()``, ``**``, ...) counts as
reading every key under it. When the job's process ends, ``<folder>/<rule>-<pid>.json`` holds
``{"rule", "declared": [leaf paths], "read": [paths]}`` (a path is a list of keys from the param
name down). :func:`unread` compares them.
"""

from __future__ import annotations

import atexit
import json
import os
from pathlib import Path

ENV = "SPEECHMORPH_RECORD_PARAMS"


class _Reads:
    def __init__(self):
        self.paths: set[tuple] = set()

    def add(self, path: tuple) -> None:
        self.paths.add(path)


class RecordingDict(dict):
    """A dict that notes the keys looked up in it (and under it) in ``reads``."""

    def __init__(self, data: dict, path: tuple, reads: _Reads):
        super().__init__(data)
        self._path, self._reads = path, reads

    def _value(self, key):
        value = dict.__getitem__(self, key)
        if isinstance(value, dict):
            return RecordingDict(value, self._path + (key,), self._reads)
        self._reads.add(self._path + (key,))
        return value

    def _whole(self):
        self._reads.add(self._path)

    def __getitem__(self, key):
        return self._value(key)

    def get(self, key, default=None):
        if key in self:
            return self._value(key)
        self._reads.add(self._path + (key,))
        return default

    def __iter__(self):
        self._whole()
        return dict.__iter__(self)

    def keys(self):
        self._whole()
        return dict.keys(self)

    def items(self):
        self._whole()
        return dict.items(self)

    def values(self):
        self._whole()
        return dict.values(self)

    def copy(self):
        self._whole()
        return dict(self)

    def __eq__(self, other):
        self._whole()
        return dict.__eq__(self, other)

    __hash__ = None

    def __repr__(self):
        self._whole()
        return dict.__repr__(self)


class RecordingParams:
    """``snakemake.params`` seen through a recorder: attribute and key access both count."""

    def __init__(self, params, reads: _Reads):
        self._params, self._reads = params, reads

    def _get(self, name: str):
        value = getattr(self._params, name)
        if isinstance(value, dict):
            return RecordingDict(value, (name,), self._reads)
        self._reads.add((name,))
        return value

    def __getattr__(self, name: str):
        return self._get(name)

    def __getitem__(self, name):
        return self._get(name)


def leaves(value, path: tuple = ()) -> list[tuple]:
    """The leaf paths of a param value (a dict's keys, recursively; anything else is one leaf)."""
    if isinstance(value, dict) and value:
        return [leaf for k, v in value.items() for leaf in leaves(v, path + (k,))]
    return [path]


def record(job) -> None:
    """Record the params ``job`` (the injected ``snakemake`` object) reads, when :data:`ENV` is set."""
    folder = os.environ.get(ENV)
    if not folder:
        return
    reads = _Reads()
    declared = [leaf for name in job.params.keys() for leaf in leaves(getattr(job.params, name), (name,))]
    proxy = RecordingParams(job.params, reads)
    # Snakemake's script object makes ``params`` a read-only property: a subclass returns the proxy
    job.__class__ = type(f"Recorded{type(job).__name__}", (type(job),), {"params": property(lambda self: proxy)})

    def write():
        Path(folder).mkdir(parents=True, exist_ok=True)
        out = {"rule": job.rule, "declared": sorted(map(list, declared)), "read": sorted(map(list, reads.paths))}
        (Path(folder) / f"{job.rule}-{os.getpid()}.json").write_text(json.dumps(out, default=str))

    atexit.register(write)


def is_trigger(name: str) -> bool:
    """Params that are rerun triggers by design, never read: ``code`` (the digest of the package code
    a rule's script imports) and ``*_digest`` (the content of a corpus-wide input)."""
    return name == "code" or name.endswith("_digest")


def unread(folder: Path) -> dict[str, list[str]]:
    """Per rule, the declared param leaves (triggers aside) that none of its recorded jobs read
    (dotted paths)."""
    declared: dict[str, set] = {}
    read: dict[str, set] = {}
    for path in sorted(Path(folder).glob("*.json")):
        doc = json.loads(path.read_text())
        declared.setdefault(doc["rule"], set()).update(tuple(p) for p in doc["declared"])
        read.setdefault(doc["rule"], set()).update(tuple(p) for p in doc["read"])
    out = {}
    for rule, leaves_ in declared.items():
        missed = [leaf for leaf in leaves_
                  if not is_trigger(leaf[0]) and not any(leaf[:len(r)] == r for r in read[rule])]
        if missed:
            out[rule] = sorted(".".join(map(str, leaf)) for leaf in missed)
    return out
