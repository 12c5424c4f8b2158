# Helpers shared by every rules file: parameter validation, paths, the utterance ids.

from pathlib import Path

from snakemake.exceptions import WorkflowError

import speechmorph
from speechmorph import config as params_schema
from speechmorph.artifacts import (
    Alignment,
    Analysis,
    Articulator,
    Background,
    CorpusMasks,
    Correspondences,
    Flows,
    IngestedUtterance,
    Motion,
    NoiseModel,
    Pca,
    PhoneModels,
    Prototypes,
    Region,
    SaidSentence,
    StabilizedUtterance,
    SweepOptimum,
    SyntheticTruth,
    TextureBank,
)
from speechmorph.errors import InputError, ParamsError
from speechmorph.split import holdout_ids
from speechmorph.sweeps.points import SWEEP_KEYS, with_setting
from speechmorph.trajectory import METHODS as ARTICULATION_METHODS
from speechmorph.workflow_tools import corpus_ids
from speechmorph.workflow_tools.novel_inputs import input_names
from speechmorph.workflow_tools.shards import shard_rule, utterance_shards
from speechmorph.workflow_tools.code_digest import digest as script_code_digest
from speechmorph.workflow_tools.compare import content_digest
from speechmorph.workflow_tools.settings import canonical, pick

import hashlib
import json
import os

# One job, one core: numerical libraries in rule scripts run single-threaded (the jobs run
# in parallel instead, and the per-core speeds in the metrics mean what they say).
for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

#: The repository (this file is workflow/rules/common.smk, whichever Snakefile includes it).
REPO = Path(workflow.current_basedir).parents[1]
#: Where the imported speechmorph package's source lives (its code is what the rules run).
PACKAGE_SRC = Path(speechmorph.__file__).resolve().parents[1]
#: The one software environment of every rule (with --software-deployment-method conda).
ENV = "../envs/speechmorph.yaml"

try:
    params_schema.validate(config, root=REPO)
except ParamsError as err:
    raise WorkflowError(str(err))

CORPUS = config["corpus"]
#: Where the outputs land: params' results, else results/<corpus name> (a sweep point sets its own).
RESULTS = config["results"] or f"results/{CORPUS['name']}"

try:
    UTTERANCES = corpus_ids.ids_for(CORPUS, REPO)
except InputError as err:
    raise WorkflowError(f"corpus: {err}")


def corpus_limits(wildcards=None):
    """No files: checks, while Snakemake builds the DAG of a run that includes the MMM stage and
    before any job starts, that the corpus can meet mmm.holdout_every and the sweep's folds (a
    corpus-only run of a small corpus is not stopped by them)."""
    try:
        params_schema.check_corpus_limits(config, UTTERANCES)
    except ParamsError as err:
        raise WorkflowError(str(err))
    return []


# With the MMM region made already the check runs whenever the workflow is read: Snakemake gives
# an existing output to the jobs that read it without building the job that made it, so the
# input function above would not be called (at 8766ae5 `mmm={holdout_every: 30}` ran 4 jobs then).
if Region(Region.pattern(RESULTS)).box_path.exists():
    corpus_limits()


#: Shard name -> its utterance ids: the per-utterance steps run one job per shard.
UTTERANCE_SHARDS = utterance_shards(UTTERANCES, CORPUS["shard_size"])

#: The per-utterance steps: step name -> its shard rules' names and the per-utterance output
#: patterns (with ``{uid}``), for dvc.yaml and the timing table.
SHARDED_STEPS = {}


def sharded_step(step, outputs):
    """Declare per-utterance step ``step`` (its rules ``<step>_<shard>``, one per shard) whose
    outputs per utterance are ``outputs`` (patterns with ``{uid}``); the rules' names, in shard order."""
    SHARDED_STEPS[step] = {"rules": [shard_rule(step, s) for s in UTTERANCE_SHARDS], "outputs": list(outputs)}
    return SHARDED_STEPS[step]["rules"]


def per_utterance(pattern, ids):
    """``pattern`` (with ``{uid}``) for each of ``ids``, in order."""
    return [pattern.format(uid=uid) for uid in ids]


wildcard_constraints:
    uid="[A-Za-z0-9_.-]+",


def heldout_ids(wildcards=None) -> list[str]:
    """The held-out utterances of the MMM evaluation, renders, lip sync and Turing stages, sorted:
    every mmm.holdout_every-th utterance of the corpus that was not skipped (the region of the
    checkpoint extract_region holds exactly those). Known once that checkpoint has run; then the
    corpus' limits are checked again on the usable utterances."""
    region = Region(checkpoints.extract_region.get().output.region)
    box = json.loads(region.box_path.read_text())
    try:
        params_schema.check_usable_limits(config, box["utterances"], len(box["holdout_utterances"]))
    except ParamsError as err:
        raise WorkflowError(f"{region.box_path}: {err}")
    return sorted(box["holdout_utterances"])


def rendered_ids(wildcards=None) -> list[str]:
    """The held-out utterances re-synthesised (the error table, lip sync, the observer): the first
    render.heldout_utterances, or turing.utterances if more, since the Turing test's clips are among them."""
    return heldout_ids()[: max(config["render"]["heldout_utterances"], config["turing"]["utterances"])]


def side_by_side_ids(wildcards=None) -> list[str]:
    """The held-out utterances of the side-by-side videos (the first render.side_by_side rendered ones)."""
    return rendered_ids()[: config["render"]["side_by_side"]]


def turing_ids(wildcards=None) -> list[str]:
    """The utterances of the Turing tests: the first turing.utterances held-out ones."""
    return heldout_ids()[: config["turing"]["utterances"]]


def practice_ids(wildcards=None) -> list[str]:
    """The practice utterances of the exported experiment: the rendered held-out ones after the
    Turing test's (turing.experiment.practice of them, fewer if fewer are left)."""
    m = config["turing"]["utterances"]
    return rendered_ids()[m : m + config["turing"]["experiment"]["practice"]]


def heldout_renders(method):
    """The folder of the held-out renders of ``method`` (render_heldout's output), <uid>.mp4 and <uid>.npz."""
    return rules.render_heldout.output.renders.format(method=method)


def code_digest(script):
    """Digest of the package code a rule script runs (its speechmorph imports, transitively).

    Rules carry it as a param, so that Snakemake's params trigger reruns their jobs
    when that code changes, whatever the files' modification times.
    """
    return script_code_digest(REPO / "workflow" / "scripts" / script, PACKAGE_SRC)


def corpus_wide(checkpoint, key):
    """A corpus-wide output (output ``key`` of ``checkpoint``) that per-utterance shard jobs read,
    as (input function, param function). The input is ancient(): that the checkpoint ran again
    (a change to any utterance reruns it) does not by itself rerun every shard. The param is the
    digest of the output's content: it reruns them when that content changed (through the
    params rerun trigger, on by default). Snakemake evaluates both once the checkpoint has run."""

    def output(wildcards):
        return getattr(getattr(checkpoints, checkpoint).get().output, key)

    return (lambda wildcards: ancient(output(wildcards))), (lambda wildcards: content_digest(output(wildcards)))


def is_synthetic():
    return CORPUS["kind"] == "synthetic"


#: The synthetic generator's source files of an utterance (what ingest reads), by kind.
SYNTHETIC_SOURCES = {
    kind: f"{RESULTS}/corpus/source/{{uid}}.{ext}"
    for kind, ext in (("video", "mkv"), ("transcript", "txt"), ("textgrid", "TextGrid"))
}


def ingest_sources(uid):
    """The source files of one utterance, so that a changed file re-ingests it."""
    if is_synthetic():
        return [p.format(uid=uid) for p in SYNTHETIC_SOURCES.values()]
    if CORPUS["fetch"]["enabled"]:
        return [f"{CORPUS['path']}/SHA256SUMS"]
    root = REPO / CORPUS["path"]
    if CORPUS["kind"] == "grid":
        candidates = [f"video/{uid}.mpg", f"align/{uid}.align"]
    else:
        candidates = [p.name for p in sorted(root.glob(f"{uid}.*"))]
    return [str(Path(CORPUS["path"]) / v) for v in candidates if (root / v).is_file()]


def source_root(wildcards):
    """The folder ingest finds each utterance's source files in (their layout is the corpus
    kind's; the shard's input lists them, so that a changed file re-ingests its shard)."""
    return f"{RESULTS}/corpus/source" if is_synthetic() else CORPUS["path"]


#: The synthetic corpus' face and reference masks (its ground truth of figure 5-1).
TRUTH_FACE = str(SyntheticTruth(SyntheticTruth.pattern(RESULTS)).face_path)


def truth_files(wildcards=None):
    """The synthetic corpus' ground truth (the face and every utterance's), for rules that measure
    against it; none for a real corpus."""
    if not is_synthetic():
        return []
    return [TRUTH_FACE, *expand(SyntheticTruth.utterance_pattern(RESULTS), uid=UTTERANCES)]


def benchmark_of(rule, *wildcards):
    """The one benchmark path scheme: ``benchmarks/<rule>/<wildcard values joined by _>.tsv``
    (``job.tsv`` for a rule without wildcards)."""
    name = "_".join(f"{{{w}}}" for w in wildcards) or "job"
    return f"{RESULTS}/benchmarks/{rule}/{name}.tsv"


def timing_of(rule, *wildcards):
    """The one timing file scheme (:mod:`speechmorph.timing`): ``timing/<rule>/<wildcard values
    joined by _>.json`` (``job.json`` for a rule without wildcards); DVC does not track timing/."""
    name = "_".join(f"{{{w}}}" for w in wildcards) or "job"
    return f"{RESULTS}/timing/{rule}/{name}.json"


def shard_benchmark(step, shard):
    """The benchmark file of one shard job of a per-utterance step (the scheme of :func:`benchmark_of`)."""
    return benchmark_of(step, "shard").format(shard=shard)


def utterance_dirs(wildcards=None):
    """The ingest folders of every utterance of the run."""
    return expand(IngestedUtterance.pattern(RESULTS), uid=UTTERANCES)


# DVC stages: one per pipeline stage, each running that stage's Snakemake target.
# `make dvc-yaml` writes dvc.yaml from these declarations and the rules' outputs.
DVC_STAGES = {}


def dvc_stage(name, *, rules, params, after=(), extra=()):
    """Declare pipeline stage ``name`` for dvc.yaml.

    rules: the rules whose outputs the stage owns; params: params.yaml keys it reads; after:
    stages whose outputs it reads; extra: files it depends on besides its rules, their scripts
    and the package code these import (which dvc.yaml lists by itself).
    """
    DVC_STAGES[name] = {"rules": list(rules), "params": list(params), "after": list(after), "extra": list(extra)}


def background_uid() -> str:
    """The background utterance of new renders (the checkpoint choose_background of render.smk)."""
    with open(checkpoints.choose_background.get().output.background) as fh:
        return json.load(fh)["id"]


def real_clip_ids() -> list[str]:
    """The utterances whose real clips the lip-sync stage measures: the held-out ones and the background."""
    return sorted({*heldout_ids(), background_uid()})


def render_priority(wildcards):
    """Scheduling priority of a render job (render_heldout, render_from_audio): the renders are the
    run's last long jobs, so they start before the small ones that can wait, the default method's
    (the slower: it selects and blends textures) first; longest first packs two cores best."""
    return 4 if wildcards.method == "default" else 3


def synthesis_of(method):
    """The render params of the mouths' synthesis for ``method`` (None: the rule's method
    wildcard). render.synthesis, the settings of the synthesis it names, render.compositing, the
    camera noise's level and temporal contrast and render.jaw_gain apply to the default method
    only; the thesis-exact path is MMM synthesis composited bilinearly with the thesis' noise and
    the background's chin, so that a change to them reruns only the default's renders."""
    keys = ("synthesis", "selection", "samples", "compositing", "noise_level", "temporal_contrast", "jaw_gain")
    if method is None:
        return {k: (lambda wc, k=k: synthesis_of(wc.method)[k]) for k in keys}
    render = config["render"]
    if method == "default":
        chosen = render["synthesis"]
        return {
            **pick(render, "synthesis", "compositing", "noise_level", "temporal_contrast", "jaw_gain"),
            "selection": canonical(render["selection"]) if chosen == "selection" else {},
            "samples": canonical(render["samples"]) if chosen == "samples" else {},
        }
    return {
        "synthesis": "mmm",
        "selection": {},
        "samples": {},
        "compositing": "linear",
        "noise_level": 1.0,
        "temporal_contrast": 0.0,
        "jaw_gain": 0.0,
    }


def texture_of(method):
    """The texture bank a render of ``method`` reads (None: the rule's method wildcard): the default
    method's with render.synthesis samples, none otherwise."""
    if method is None:
        return lambda wc: texture_of(wc.method)
    used = method == "default" and config["render"]["synthesis"] == "samples"
    return [TextureBank.pattern(RESULTS)] if used else []


def point_limits(wildcards):
    """No files: a corpus-size value the corpus cannot meet stops the sweep before any job, named."""
    check_point_limits(wildcards.sweep, wildcards.value)
    return []


def sweep_limits(wildcards=None):
    """No files: :func:`point_limits` for every value of every sweep (the summary's check, which
    Snakemake reports; a point's own input function failing only drops the point from the plan)."""
    for sweep in SWEEP_KEYS:
        for value in config["sweeps"][sweep]:
            check_point_limits(sweep, value)
    return []


def check_point_limits(sweep, value):
    """Raise a WorkflowError naming ``sweeps.<sweep>: <value>`` if the corpus cannot meet the point."""
    try:
        params_schema.check_corpus_limits(with_setting(config, sweep, int(value)), UTTERANCES)
    except (ParamsError, ValueError) as err:
        raise WorkflowError(f"sweeps.{sweep}: {value}: {err}")


def given_cores():
    """The cores given to this Snakemake (--cores); 1 where none were (a cluster executor's run,
    whose jobs each get their own)."""
    return workflow._cores or 1


def workflow_code():
    """The digest of everything a point's nested run executes: every rule script's code (with the
    package code it imports) and the workflow's rule files, so that a change to any reruns the points."""
    h = hashlib.sha256()
    for script in sorted((REPO / "workflow" / "scripts").glob("*.py")):
        h.update(code_digest(script.name).encode())
    for smk in sorted((REPO / "workflow").glob("**/*.smk")) + [REPO / "workflow" / "Snakefile"]:
        h.update(smk.read_bytes())
    return h.hexdigest()[:16]
