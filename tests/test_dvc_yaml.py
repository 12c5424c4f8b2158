"""dvc.yaml generation: output paths with wildcards become the folders that hold them."""

import pytest

from speechmorph.workflow_tools.dvc_yaml import _out_root


def test_out_root_is_the_folder_of_the_first_wildcard():
    assert _out_root("results/c/stabilize/motion/{uid}") == "results/c/stabilize/motion"
    assert _out_root("results/c/trajectory/sweep/lambda_{lam}_order_{order}.json") == "results/c/trajectory/sweep"
    assert _out_root("results/c/render/heldout/{uid}.mp4") == "results/c/render/heldout"
    assert _out_root("results/c/metrics/mmm.json") == "results/c/metrics/mmm.json"


def test_a_stage_runs_its_own_rules_and_forces_them_without_records():
    from speechmorph.workflow_tools.dvc_stage import snakemake_args

    owned = {"corpus": ["ingest"], "mmm": ["fit_pca", "choose_prototypes"], "render": ["render_heldout"]}
    rules = ["all", "ingest", "fit_pca", "choose_prototypes", "render_heldout", "side_by_side", "mmm"]
    args = snakemake_args("mmm", owned, rules, records=True)
    allowed = args[args.index("--allowed-rules") + 1:]
    assert args[0] == "mmm" and sorted(allowed) == ["all", "choose_prototypes", "fit_pca", "mmm", "side_by_side"]
    assert "mtime" not in args and "--forcerun" not in args
    forced = snakemake_args("mmm", owned, rules, records=False)
    assert forced[forced.index("--forcerun") + 1:] == ["fit_pca", "choose_prototypes"]
    assert forced[forced.index("--allowed-rules") + 1:forced.index("--forcerun")] == allowed
    with pytest.raises(SystemExit, match="no DVC stage 'mm'"):
        snakemake_args("mm", owned, rules, records=True)


def test_records_count_only_in_the_repository_itself(tmp_path, monkeypatch):
    from speechmorph.workflow_tools.dvc_stage import has_records

    (tmp_path / ".snakemake" / "metadata").mkdir(parents=True)
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("DVC_ROOT", str(tmp_path))
    assert has_records()
    monkeypatch.setenv("DVC_ROOT", str(tmp_path.parent))            # a queued experiment's copy
    assert not has_records()
    monkeypatch.setenv("DVC_ROOT", str(tmp_path))
    (tmp_path / ".snakemake" / "metadata").rmdir()                   # a clone that pulled its results
    assert not has_records()


def test_an_experiments_copy_takes_only_the_measurements_it_lacks(tmp_path, monkeypatch):
    from speechmorph.workflow_tools.dvc_stage import copy_missing_measurements

    source, copy = tmp_path / "repo", tmp_path / "copy"
    for root, rel, text in ((source, "timing/fit_pca/job.json", "old"), (source, "timing/ingest/job.json", "run"),
                            (source, "benchmarks/ingest/s00.tsv", "s"), (source, "mmm/pca.npz", "pca"),
                            (copy, "timing/fit_pca/job.json", "new")):
        (root / "results/c" / rel).parent.mkdir(parents=True, exist_ok=True)
        (root / "results/c" / rel).write_text(text)
    monkeypatch.chdir(copy)
    assert copy_missing_measurements(source, "results/c") == 2
    assert (copy / "results/c/timing/ingest/job.json").read_text() == "run"
    assert (copy / "results/c/benchmarks/ingest/s00.tsv").read_text() == "s"
    assert not (copy / "results/c/mmm").exists()
    assert (copy / "results/c/timing/fit_pca/job.json").read_text() == "new"
