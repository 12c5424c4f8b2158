"""Run one DVC stage: its Snakemake target, confined to the stage's own rules.

DVC decides which stages rerun; Snakemake, which of a stage's jobs. The other stages' rules are
not allowed, so that Snakemake reruns none of their jobs (it would rerun one whose inputs DVC
restored after its outputs: it compares file times where its records lack a checksum). Where
Snakemake's records are not those of the outputs (a queued DVC experiment runs in a copy of the
git-tracked files, away from DVC_ROOT, with the outputs DVC restored; a clone that pulled its
results has no ``.snakemake/metadata``), it cannot tell which of the stage's jobs a changed
parameter reaches, so all of them are forced. There the jobs' timing and benchmark files
(``results/<corpus>/timing/``, ``benchmarks/``: what DVC does not track, the timing table's inputs)
of the stages DVC restored are missing, and Snakemake would rerun those jobs for them: an
experiment's copy takes the ones it lacks from DVC_ROOT.

    python -m speechmorph.workflow_tools.dvc_stage mmm      # what dvc.yaml's mmm stage runs
"""

from __future__ import annotations

import os
import shutil
import sys
from contextlib import contextmanager
from pathlib import Path

#: Snakemake's rerun triggers for DVC stages: mtime left out (DVC restores files with new mtimes).
RERUN_TRIGGERS = ["code", "input", "params", "software-env"]
#: The folders under results/<corpus>/ of the jobs' own measurements, which DVC does not track.
MEASUREMENTS = ("timing", "benchmarks")
#: Where Snakemake keeps its records of the jobs it ran (params, code, input checksums).
RECORDS = Path(".snakemake") / "metadata"


@contextmanager
def parsed_workflow(snakefile: Path):
    """The parsed workflow of ``snakefile`` (with its params.yaml), no job run."""
    from snakemake.api import SnakemakeApi
    from snakemake.settings.types import OutputSettings, Quietness, ResourceSettings

    cwd = os.getcwd()
    try:
        with SnakemakeApi(OutputSettings(quiet={Quietness.ALL})) as api:
            wapi = api.workflow(resource_settings=ResourceSettings(cores=1), snakefile=snakefile,
                                workdir=snakefile.parent)
            yield wapi._workflow
    finally:
        os.chdir(cwd)


def stage_rules(workflow) -> dict[str, list[str]]:
    """The rules each DVC stage owns (workflow/rules/common.smk's ``dvc_stage`` declarations)."""
    return {name: [r for r in decl["rules"] if workflow.is_rule(r)]
            for name, decl in workflow.globals["DVC_STAGES"].items()}


def snakemake_args(stage: str, owned: dict[str, list[str]], all_rules: list[str], records: bool) -> list[str]:
    """Snakemake's arguments for ``stage``: every rule but the other stages' allowed; the stage's
    own forced when there are no ``records``."""
    if stage not in owned:
        raise SystemExit(f"dvc_stage: no DVC stage {stage!r} (stages: {', '.join(owned)})")
    others = {r for name, rules in owned.items() if name != stage for r in rules}
    args = [stage, "--cores", "all", "--rerun-triggers", *RERUN_TRIGGERS,
            "--allowed-rules", *sorted(r for r in all_rules if r not in others)]
    return args if records else [*args, "--forcerun", *owned[stage]]


def has_records() -> bool:
    """Whether Snakemake's records here are those of the outputs: the repository itself (DVC_ROOT,
    which DVC sets for a stage's command), not an experiment's copy, and one Snakemake has run in."""
    here = Path.cwd().resolve()
    return Path(os.environ.get("DVC_ROOT", here)).resolve() == here and RECORDS.is_dir()


def copy_missing_measurements(source: Path, results: str) -> int:
    """Copy into the working directory the files under ``source/<results>/{timing,benchmarks}``
    that it lacks; how many were copied."""
    copied = 0
    for src in sorted(f for folder in MEASUREMENTS for f in (source / results / folder).rglob("*") if f.is_file()):
        dst = Path(results) / src.relative_to(source / results)
        if not dst.exists():
            dst.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dst)
            copied += 1
    return copied


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 1:
        raise SystemExit("usage: python -m speechmorph.workflow_tools.dvc_stage <stage>")
    records = has_records()
    with parsed_workflow(Path.cwd() / "Snakefile") as workflow:
        args = snakemake_args(argv[0], stage_rules(workflow), [r.name for r in workflow.rules], records)
        results = workflow.globals["RESULTS"]
    root = Path(os.environ.get("DVC_ROOT", ".")).resolve()
    if root != Path.cwd().resolve():                 # a queued experiment's copy
        copied = copy_missing_measurements(root, results)
        print(f"dvc_stage {argv[0]}: {copied} timing and benchmark files taken from {root}", file=sys.stderr)
    snakemake = Path(sys.executable).with_name("snakemake")
    print(f"dvc_stage {argv[0]}: {'' if records else 'no Snakemake records of these outputs: the stage forced; '}"
          f"snakemake {' '.join(args[:4])} ...", file=sys.stderr, flush=True)
    os.execv(snakemake, [str(snakemake), *args])


if __name__ == "__main__":
    sys.exit(main())
