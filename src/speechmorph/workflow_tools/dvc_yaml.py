"""Generate dvc.yaml from the Snakemake workflow: one DVC stage per pipeline stage.

Each stage runs its Snakemake target confined to the stage's rules (:mod:`.dvc_stage`). Outs are marked
``persist``: DVC leaves them in place when it reruns a stage, and Snakemake
redoes only the jobs whose inputs, params or code changed. Its outs are the
output folders of the stage's rules (the path up to the first wildcard; for the shard
rules of a per-utterance step, that of the step's per-utterance pattern), its
metrics the JSON files they write under ``results/<corpus>/metrics/`` (CSV files
there are its plots, drawn by ``dvc plots show``), its deps
the Snakefile, common.smk, the params schema, its rules file, the rule scripts,
the package code they import (the closure :mod:`.code_digest` follows), the declared
extra files and the outs of the stages it runs after; its params the declared
params.yaml keys. Metrics and plots are ``persist``ed too, so that a rerun of a stage does not
delete them before Snakemake decides which of its jobs to run, and cached like the other outs,
so that they travel through a DVC remote with them (``results/`` is not in git).

    python -m speechmorph.workflow_tools.dvc_yaml --write dvc.yaml   # regenerate
    python -m speechmorph.workflow_tools.dvc_yaml --check dvc.yaml   # exit 1 if stale
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

import yaml

from .code_digest import package_files
from .dvc_stage import parsed_workflow

HEADER = ("# Generated from the Snakemake workflow by `make dvc-yaml`; do not edit by hand.\n"
          "# A test fails while this file is stale.\n")
#: A stage's command (DVC_ROOT: the repository, also for a queued experiment, which runs in a
#: copy of the git-tracked files under .dvc/tmp/exps/ without the virtual environment).
STAGE_COMMAND = "$DVC_ROOT/.venv/bin/python -m speechmorph.workflow_tools.dvc_stage"
#: Workflow files every stage depends on.
COMMON_DEPS = ["Snakefile", "workflow/Snakefile", "workflow/rules/common.smk", "src/speechmorph/params.schema.yaml"]
#: The repository this tool writes dvc.yaml for: the checkout the package is installed from (editable).
REPO = Path(__file__).resolve().parents[3]


def render_workflow(snakefile: Path = REPO / "Snakefile") -> str:
    """Parse the workflow with its params.yaml and render its dvc.yaml (paths relative to the
    Snakefile's folder, whose ``src/`` holds the package code the deps list)."""
    with parsed_workflow(snakefile) as workflow:
        return render(workflow, Path(snakefile).parent)


def _out_root(path: str) -> str:
    """The fixed part of an output path: the folder holding its first wildcard
    (``a/b/{uid}`` and ``a/b/x_{lam}.json`` -> ``a/b``), or the path itself without one."""
    if "{" not in path:
        return path
    return os.path.dirname(path.split("{", 1)[0])


#: Axes of the CSV plots DVC draws (``dvc plots show``), by file name.
PLOT_AXES = {"trajectory_sweep.csv": {"x": "lambda", "y": "alpha_trained"}}


def _collapse(paths: list[str]) -> list[str]:
    """Drop paths that lie inside another path of the list; keep order."""
    out = []
    for p in dict.fromkeys(paths):
        if not any(p != q and p.startswith(q.rstrip("/") + "/") for q in paths):
            out.append(p)
    return out


def stage_code(files: list[Path], root: Path = REPO) -> list[str]:
    """The package files (paths relative to ``root``) that a stage's rule scripts import,
    transitively: the code its jobs run, the closure :func:`.code_digest.digest` covers."""
    return sorted({os.path.relpath(f, root) for script in files for f in package_files(script, root / "src")})


def stages(workflow, root: Path = REPO) -> dict:
    """The dvc.yaml ``stages`` mapping (paths relative to the repository ``root``)."""
    from snakemake.io import is_flagged

    declared = workflow.globals["DVC_STAGES"]
    sharded = workflow.globals["SHARDED_STEPS"]
    step_of = {r: step for step, decl in sharded.items() for r in decl["rules"]}

    timing_dir = workflow.globals["RESULTS"] + "/timing/"

    def outputs_of(rule) -> list[str]:
        """A rule's outputs; for a shard rule, its step's per-utterance patterns; temp() ones and the
        timing files (timing/, times differ on every run: :mod:`speechmorph.timing`) left out."""
        if rule.name in step_of:
            return sharded[step_of[rule.name]]["outputs"]
        return [str(f) for f in rule.output if not is_flagged(f, "temp") and not str(f).startswith(timing_dir)]
    metrics_dir = workflow.globals["RESULTS"] + "/metrics/"
    result: dict = {}
    outs_of: dict[str, list[str]] = {}
    for name, decl in declared.items():
        rules = [workflow.get_rule(r) for r in decl["rules"] if workflow.is_rule(r)]
        outputs = list(dict.fromkeys(p for r in rules for p in outputs_of(r)))
        metrics = sorted(p for p in outputs if p.startswith(metrics_dir) and p.endswith(".json"))
        plots = sorted(p for p in outputs if p.startswith(metrics_dir) and p.endswith(".csv"))
        outs = _collapse([_out_root(p) for p in outputs if p not in metrics + plots])
        outs_of[name] = outs + metrics + plots
        rule_files = sorted({os.path.relpath(r.snakefile, root) for r in rules})
        scripts = sorted({os.path.normpath(os.path.join(os.path.relpath(r.basedir, root), r.script))
                          for r in rules if r.script})
        deps = (COMMON_DEPS + rule_files + scripts + stage_code([root / f for f in scripts], root) + decl["extra"]
                + [o for s in decl["after"] for o in outs_of[s]])
        stage = {
            "cmd": f"{STAGE_COMMAND} {name}",
            "deps": deps,
            "params": decl["params"],
            "outs": [{o: {"persist": True}} for o in outs],
        }
        if metrics:
            stage["metrics"] = [{m: {"persist": True}} for m in metrics]
        if plots:
            stage["plots"] = [{p: {"persist": True, **PLOT_AXES.get(os.path.basename(p), {})}} for p in plots]
        result[name] = stage
    return result


def render(workflow, root: Path = REPO) -> str:
    """dvc.yaml as text."""
    return HEADER + yaml.safe_dump({"stages": stages(workflow, root)}, sort_keys=False, width=120)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    group = ap.add_mutually_exclusive_group(required=True)
    group.add_argument("--write", metavar="PATH", help="write dvc.yaml to PATH")
    group.add_argument("--check", metavar="PATH", help="exit 1 if PATH differs from what the workflow generates")
    args = ap.parse_args(argv)
    text = render_workflow()
    if args.write:
        Path(args.write).write_text(text)
        return 0
    current = Path(args.check).read_text() if Path(args.check).exists() else ""
    if current != text:
        print(f"{args.check} is stale: run `make dvc-yaml` and commit it", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
