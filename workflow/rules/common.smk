# Helpers shared by every rules file: parameter validation, paths, the utterance ids.

from pathlib import Path

from snakemake.exceptions import WorkflowError

from speechmorph import config as params_schema
from speechmorph.errors import InputError, ParamsError
from speechmorph.mmm.region import holdout_ids
from speechmorph.render.novel import input_names
from speechmorph.trajectory.articulator import METHODS as ARTICULATION_METHODS
from speechmorph.workflow_tools import corpus_ids
from speechmorph.workflow_tools.code_digest import digest as script_code_digest

import json
import os

# One job, one core: numerical libraries in rule scripts run single-threaded (the jobs run
# in parallel instead, and the per-core speeds in the metrics mean what they say).
for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

REPO = Path(workflow.basedir)
#: Where the imported speechmorph package lives (its code is what the rules run).
PACKAGE_REPO = params_schema.REPO
ENV = "../envs/speechmorph.yaml"

try:
    params_schema.validate(config, root=REPO)
except ParamsError as err:
    raise WorkflowError(str(err))

CORPUS = config["corpus"]
RESULTS = f"results/{CORPUS['name']}"

try:
    UTTERANCES = corpus_ids.ids_for(CORPUS, REPO)
except InputError as err:
    raise WorkflowError(f"corpus: {err}")


wildcard_constraints:
    uid="[A-Za-z0-9_.-]+",


def code_digest(script):
    """Digest of the package code a rule script runs (its speechmorph imports, transitively).

    Rules carry it as a param, so that Snakemake's params trigger reruns their jobs
    when that code changes, whatever the files' modification times.
    """
    return script_code_digest(REPO / "workflow" / "scripts" / script, PACKAGE_REPO / "src")


#: Package code every stage runs (the DVC stages depend on it).
SHARED_CODE = ["src/speechmorph/atomic.py", "src/speechmorph/errors.py", "src/speechmorph/media.py",
               "src/speechmorph/alignment.py", "src/speechmorph/workflow_tools/logs.py",
               "src/speechmorph/workflow_tools/code_digest.py"]


def is_synthetic():
    return CORPUS["kind"] == "synthetic"


def ingest_inputs(wildcards):
    """The source files of one utterance, so that a changed file re-ingests it."""
    if is_synthetic():
        return {k: v.format(uid=wildcards.uid) for k, v in rules.generate_synthetic_utterance.output.items()
                if k != "truth"}
    if CORPUS["fetch"]["enabled"]:
        return {"listing": rules.fetch_corpus.output.listing}
    root = REPO / CORPUS["path"]
    if CORPUS["kind"] == "grid":
        candidates = {"video": f"video/{wildcards.uid}.mpg", "align": f"align/{wildcards.uid}.align"}
    else:
        candidates = {f"source_{i}": p.name for i, p in enumerate(sorted(root.glob(f"{wildcards.uid}.*")))}
    return {k: str(Path(CORPUS["path"]) / v) for k, v in candidates.items() if (root / v).is_file()}


def utterance_dirs(wildcards=None):
    """The ingest folders of every utterance of the run."""
    return expand(f"{RESULTS}/corpus/utterances/{{uid}}", uid=UTTERANCES)


# DVC stages: one per pipeline stage, each running that stage's Snakemake target.
# `make dvc-yaml` writes dvc.yaml from these declarations and the rules' outputs.
DVC_STAGES = {}


def dvc_stage(name, *, rules, params, code, after=()):
    """Declare pipeline stage ``name`` for dvc.yaml.

    rules: the rules whose outputs the stage owns; params: params.yaml keys it reads;
    code: package folders/files it runs; after: stages whose outputs it reads.
    """
    DVC_STAGES[name] = {"rules": list(rules), "params": list(params), "code": list(code), "after": list(after)}


def background_uid() -> str:
    """The background utterance of new renders (the checkpoint choose_background of render.smk)."""
    with open(checkpoints.choose_background.get().output.background) as fh:
        return json.load(fh)["id"]
