"""A rule's settings: exactly the configuration keys its code reads, in one canonical order.

Snakemake reruns a job when its params change, comparing them as written; so a rule given a
whole config block reruns for any key of it, and a config file with its keys in another order
reruns everything. :func:`pick` gives a rule the keys it reads, nested as in the block, every dict
sorted by key (:func:`canonical`), so that neither another key nor the order of keys reruns it.
``tests/test_workflow.py`` checks, over every rule of a whole run, that each key a rule is given
is read by its code (:mod:`.param_use`).
"""

from __future__ import annotations


def canonical(value):
    """``value`` with every dict (at any depth) rebuilt with its keys sorted."""
    if isinstance(value, dict):
        return {k: canonical(value[k]) for k in sorted(value)}
    if isinstance(value, list):
        return [canonical(v) for v in value]
    return value


def pick(block: dict, *paths: str) -> dict:
    """The keys ``paths`` of the config ``block`` (dotted within it: ``"sweep.folds"``; a path to a
    dict takes all of it), nested as in the block and :func:`canonical`. A missing key is a KeyError."""
    out: dict = {}
    for path in paths:
        keys = path.split(".")
        src, dst = block, out
        for key in keys[:-1]:
            src = src[key]
            dst = dst.setdefault(key, {})
        dst[keys[-1]] = src[keys[-1]]
    return canonical(out)
