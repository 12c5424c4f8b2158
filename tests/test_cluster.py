"""Beyond one machine: the workflow on a real (single-node) SLURM cluster, and results shared
through a DVC remote."""

from __future__ import annotations

import json
import shutil
import subprocess
import time

import pytest
import yaml

from speechmorph.workflow_tools import compare, dvc_yaml

from conftest import REPO, SNAKEMAKE, dvc, merged, run

CLUSTER = REPO / "workflow" / "cluster" / "slurm-local.sh"


def _slurm_up() -> bool:
    return shutil.which("sinfo") is not None and subprocess.run(
        ["sinfo", "-h", "-o", "%T"], capture_output=True, text=True).stdout.strip() == "idle"


@pytest.fixture(scope="module")
def cluster():
    """The local cluster of workflow/cluster/slurm-local.sh (started, and stopped after, unless it
    already ran); skipped, with the script's reason, where it cannot be brought up."""
    if _slurm_up():
        yield
        return
    proc = subprocess.run([str(CLUSTER), "start"], capture_output=True, text=True, timeout=600)
    if proc.returncode != 0:
        last = (proc.stderr or proc.stdout).strip().splitlines()[-1:] or [f"exit status {proc.returncode}"]
        pytest.skip(f"no local SLURM cluster: {last[0]}")
    yield
    subprocess.run([str(CLUSTER), "stop"], capture_output=True, timeout=120)


def _jobs_since(first: int) -> list[dict]:
    """The finished SLURM jobs numbered ``first`` and later (job-completion log), as dicts."""
    out = subprocess.run(["sacct", "--completion", "-n", "-P", "--format=JobID,State,Elapsed"],
                         capture_output=True, text=True, check=True).stdout
    rows = [dict(zip(("id", "state", "elapsed"), line.split("|"))) for line in out.splitlines() if line]
    return [r for r in rows if r["id"].isdigit() and int(r["id"]) >= first]


def _next_job_id() -> int:
    out = subprocess.run(["sacct", "--completion", "-n", "-P", "--format=JobID"], capture_output=True,
                         text=True).stdout.split()
    running = subprocess.run(["squeue", "-h", "-o", "%i"], capture_output=True, text=True).stdout.split()
    return max([int(i) for i in out + running if i.isdigit()], default=0) + 1


@pytest.mark.cluster
def test_the_corpus_stage_on_slurm_survives_a_cancelled_job_and_equals_a_local_run(cluster, repo):
    """`snakemake corpus --workflow-profile profiles/slurm` on one utterance of the ci corpus: the
    ingest group job is cancelled with scancel while it runs; the profile's retry resubmits it, the
    run completes, and the outputs equal those of a local run (made meanwhile in a copy of the
    repository, while the cluster jobs wait for their status checks), file by file (timings aside)."""
    (repo / "one.yaml").write_text(yaml.safe_dump({"corpus": {"synthetic": {"n_utterances": 1}}}))   # jobs of a few s
    local_repo = repo.parent / "local"
    shutil.copytree(repo, local_repo, symlinks=True)
    first = _next_job_id()
    args = ["corpus", "--configfile", "configs/ci.yaml", "one.yaml"]
    local_log = local_repo / "run.log"           # a file, not a pipe that nobody reads meanwhile
    local = subprocess.Popen(SNAKEMAKE + args + ["--cores", "1"], cwd=local_repo, stdout=local_log.open("w"),
                             stderr=subprocess.STDOUT)
    quick = ["--seconds-between-status-checks", "1", "--slurm-init-seconds-before-status-checks", "1"]   # one idle node
    proc = subprocess.Popen(SNAKEMAKE + args + ["--workflow-profile", "profiles/slurm", *quick], cwd=repo,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    cancelled = None
    deadline = time.monotonic() + 600
    while cancelled is None and proc.poll() is None and time.monotonic() < deadline:
        queue = subprocess.run(["squeue", "-h", "-o", "%i %k %T %r"], capture_output=True, text=True).stdout
        for job, comment, state, reason in (line.split() for line in queue.splitlines()):
            if reason == "PartitionConfig":                  # asks for more than the cluster has
                proc.kill()
                pytest.fail(f"SLURM job {job} ({comment}) can never run: {reason}")
            if "ingest_utterance" in comment and state == "RUNNING" and int(job) >= first:
                subprocess.run(["scancel", job], check=True)
                cancelled = job
        time.sleep(0.5)
    log, _ = proc.communicate(timeout=900)
    assert cancelled, f"the ingest job was never seen running:\n{log[-3000:]}"
    assert proc.returncode == 0, log[-4000:]
    states = {j["id"]: j["state"] for j in _jobs_since(first)}
    assert states[cancelled] == "CANCELLED" and len(states) >= 4
    assert sorted(set(s for j, s in states.items() if j != cancelled)) == ["COMPLETED"]
    assert local.wait(timeout=900) == 0, local_log.read_text()[-4000:]
    on_slurm, here = (compare.outputs(r / "results" / "ci") for r in (repo, local_repo))
    assert "metrics/corpus.json" in here and compare.differences(on_slurm, here) == []


def test_results_travel_through_a_dvc_remote(repo, tmp_path):
    """`dvc push` to a directory remote after a run; a clone with neither results nor cache
    `dvc pull`s them, and then `dvc status` has nothing to do."""
    params = merged(yaml.safe_load((repo / "params.yaml").read_text()),
                    yaml.safe_load((repo / "configs" / "ci.yaml").read_text()))
    params["corpus"]["synthetic"]["n_utterances"] = 1           # the corpus stage of one utterance
    (repo / "params.yaml").write_text(yaml.safe_dump(params, sort_keys=False))
    shutil.copytree(REPO / "src", repo / "src", ignore=shutil.ignore_patterns("__pycache__", "*.egg-info"))
    (repo / "dvc.yaml").write_text(dvc_yaml.render_workflow(repo / "Snakefile"))
    dvc(repo, "init", "--no-scm", "-q")
    dvc(repo, "remote", "add", "-d", "shared", str(tmp_path / "remote"))
    run(repo, "corpus")
    dvc(repo, "commit", "--force", "-q", "corpus")
    dvc(repo, "push", "-q", "corpus")
    clone = tmp_path / "clone"
    shutil.copytree(repo, clone, ignore=shutil.ignore_patterns("results", "cache", "tmp", ".snakemake"))
    assert not (clone / "results").exists() and not (clone / ".dvc" / "cache").exists()
    dvc(clone, "pull", "-q", "corpus")
    assert json.loads(dvc(clone, "status", "--json", "corpus")) == {}
    manifest = "results/ci/corpus/manifest.tsv"
    assert (clone / manifest).read_bytes() == (repo / manifest).read_bytes()
    assert compare.differences(compare.outputs(repo / "results" / "ci"), compare.outputs(clone / "results" / "ci")) == []
