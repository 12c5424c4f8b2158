"""Loading and validating the parameters (params.yaml plus overlays) against the JSON schema."""

from __future__ import annotations

import copy
from pathlib import Path

import jsonschema
import yaml

from .errors import ParamsError

#: The JSON schema of params.yaml, shipped with the package (package data).
SCHEMA = Path(__file__).resolve().with_name("params.schema.yaml")


def _with_defaults(validator_class):
    """A validator that also fills in the schema's defaults (as snakemake.utils.validate does)."""
    validate_props = validator_class.VALIDATORS["properties"]

    def set_defaults(validator, properties, instance, schema):
        if isinstance(instance, dict):
            for key, sub in properties.items():
                if "default" in sub and key not in instance:
                    instance[key] = copy.deepcopy(sub["default"])
        yield from validate_props(validator, properties, instance, schema)

    return jsonschema.validators.extend(validator_class, {"properties": set_defaults})


_Validator = _with_defaults(jsonschema.Draft202012Validator)


def _key(path) -> str:
    return ".".join(str(p) for p in path) or "<top level>"


def _typed_strings(config: dict, schema: dict) -> None:
    """Read as YAML, in place, the string values of keys whose schema type is not a string, at any
    depth and in lists: Snakemake hands nested ``--config key='{sub: 0}'`` values over as strings
    ('0'), list items too (``{orders: [1, 2]}`` arrives as ['1', '2'])."""
    for key, sub in schema.get("properties", {}).items():
        if key in config:
            config[key] = _typed(config[key], sub)


def _typed(value, schema: dict):
    """``value`` with the strings read as their schema type (see :func:`_typed_strings`)."""
    types = schema.get("type", [])
    types = [types] if isinstance(types, str) else types
    if isinstance(value, dict) and "object" in types:
        _typed_strings(value, schema)
    elif isinstance(value, list) and "array" in types and isinstance(schema.get("items"), dict):
        return [_typed(v, schema["items"]) for v in value]
    elif isinstance(value, str) and types and "string" not in types:
        try:
            read = yaml.safe_load(value)
        except yaml.YAMLError:
            return value                            # the schema names the key and the type
        if isinstance(read, str) and "number" in types:
            try:
                return float(read)                  # 1e3, which YAML 1.1 reads as a string
            except ValueError:
                pass
        return read
    return value


def validate(config: dict, root: str | Path = ".", schema: str | Path = SCHEMA) -> dict:
    """Check ``config`` against the schema and the file system; fill in defaults in place.

    Parameters
    ----------
    root : folder that relative paths in the config are relative to (the repository).

    Raises
    ------
    ParamsError
        Naming every offending key and why, e.g.
        ``params: corpus.synthetic.n_utterances: -1 is less than the minimum of 1``.
    """
    schema_doc = yaml.safe_load(Path(schema).read_text())
    _typed_strings(config, schema_doc)
    errors = sorted(_Validator(schema_doc).iter_errors(config), key=lambda e: list(e.absolute_path))
    problems = [f"{_key(e.absolute_path)}: {e.message}" for e in errors]
    if not problems:
        problems = _check_paths(config, Path(root))
    if problems:
        raise ParamsError("invalid parameters:\n  " + "\n  ".join(f"params: {p}" for p in problems))
    return config


def _check_paths(config: dict, root: Path) -> list[str]:
    corpus = config["corpus"]
    out = []
    if corpus["kind"] in ("grid", "folder"):
        if not corpus.get("path"):
            out.append(f"corpus.path: required for corpus.kind {corpus['kind']!r}")
        elif not (root / corpus["path"]).is_dir() and not corpus["fetch"]["enabled"]:
            out.append(f"corpus.path: folder {corpus['path']} does not exist (relative to {root.resolve()})")
    if corpus["kind"] == "synthetic" and corpus["fetch"]["enabled"]:
        out.append("corpus.fetch.enabled: a synthetic corpus is generated, not fetched")
    if corpus["fetch"]["enabled"]:
        if not corpus["fetch"]["source"]:
            out.append("corpus.fetch.source: required when corpus.fetch.enabled is true")
        if not corpus["fetch"]["checksums"]:
            out.append("corpus.fetch.checksums: required when corpus.fetch.enabled is true")
        elif not (root / corpus["fetch"]["checksums"]).is_file():
            out.append(f"corpus.fetch.checksums: file {corpus['fetch']['checksums']} does not exist")
    if isinstance(corpus.get("ids"), str) and not (root / corpus["ids"]).is_file():
        out.append(f"corpus.ids: file {corpus['ids']} does not exist")
    if corpus["kind"] == "synthetic" and sum(corpus["synthetic"]["mix"].values()) <= 0:
        out.append("corpus.synthetic.mix: the frequencies must not all be zero")
    return out


def load(paths: list[str | Path], root: str | Path = ".") -> dict:
    """Load params.yaml and overlays (later files update earlier ones, nested keys merged) and validate."""
    config: dict = {}
    for p in paths:
        _merge(config, yaml.safe_load(Path(p).read_text()) or {})
    return validate(config, root)


def _merge(base: dict, update: dict) -> None:
    for k, v in update.items():
        if isinstance(v, dict) and isinstance(base.get(k), dict):
            _merge(base[k], v)
        else:
            base[k] = v


def check_corpus_limits(config: dict, ids: list[str]) -> None:
    """Values in the schema's range that the corpus cannot meet, found before any job runs
    (``ids``: the corpus' utterance ids); a ParamsError names each key and the limit."""
    from .split import holdout_ids

    every = config["mmm"]["holdout_every"]
    held = holdout_ids(ids, every)
    problems = []
    if not held:
        problems.append(f"mmm.holdout_every: {every} holds out no utterance of the {len(ids)}; the MMM evaluation, "
                        f"held-out renders, lip sync and Turing export need at least one: set it between 1 and "
                        f"{max(len(ids), 1)}")
    folds, training = config["trajectory"]["sweep"]["folds"], len(ids) - len(held)
    subset = config["mmm"]["training_utterances"]
    if subset is not None and subset > training:
        problems.append(f"mmm.training_utterances: {subset}, but the corpus has only {training} training "
                        f"utterances; set it at most {training} (or null: all)")
    training = training if subset is None else min(subset, training)
    if folds > training:
        problems.append(f"trajectory.sweep.folds: {folds} folds, but only {training} training utterances; "
                        f"set it at most {training}")
    if problems:
        raise ParamsError("invalid parameters for this corpus:\n  " + "\n  ".join(problems))


def check_usable_limits(config: dict, usable: int, held_out: int) -> None:
    """:func:`check_corpus_limits` once skipped utterances are known: ``usable`` utterances were
    not skipped, ``held_out`` of them are held out."""
    problems = []
    if not held_out:
        problems.append(f"mmm.holdout_every: {config['mmm']['holdout_every']} holds out none of the {usable} "
                        "utterances that were not skipped; the held-out renders, lip sync and Turing export need "
                        "at least one: set it smaller")
    folds, training = config["trajectory"]["sweep"]["folds"], usable - held_out
    if folds > training:
        problems.append(f"trajectory.sweep.folds: {folds} folds, but only {training} training utterances were not "
                        f"skipped; set it at most {training}")
    if problems:
        raise ParamsError("invalid parameters for the usable utterances:\n  " + "\n  ".join(problems))
