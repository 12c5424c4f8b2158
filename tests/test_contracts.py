"""The stage contracts: artifact classes name each file once, rule scripts stay thin, and
dvc.yaml's code deps are exactly the code each stage's scripts import."""

import re
from pathlib import Path

import pytest
import yaml

from speechmorph.artifacts import IngestedUtterance, Motion, Recorded, Region, StabilizedUtterance
from speechmorph.report.timing import rule_costs
from speechmorph.workflow_tools.code_digest import package_files

REPO = Path(__file__).resolve().parents[1]
CODE = [p for d in ("src", "workflow", "benchmarks") for p in (REPO / d).rglob("*")
        if p.suffix in (".py", ".smk") and "egg-info" not in str(p)]


@pytest.mark.parametrize("name", ["region.mkv", "record.json", "homographies.npy", "frames.npy", "index.tsv",
                                  "region.json", "masks.npz", "frame_phones.tsv", "audio_16k.wav", "alpha.npy"])
def test_stage_file_names_are_defined_once(name):
    hits = [f"{p.relative_to(REPO)}:{i}" for p in CODE for i, line in enumerate(p.read_text().splitlines(), 1)
            if f'"{name}"' in line or f"'{name}'" in line]
    assert len(hits) == 1 and hits[0].startswith("src/speechmorph/artifacts.py"), hits


@pytest.mark.parametrize("name", ["models.npz", "articulator.npz", "noise.npz", "background.json", "optimum.json",
                                  "texture_bank", "bank.json", "correspondences.npy"])
def test_downstream_outputs_are_named_once(name):
    """A string literal ending in the file's name (a path or the bare name) appears once, in artifacts.py."""
    hits = [f"{p.relative_to(REPO)}:{i}" for p in CODE for i, line in enumerate(p.read_text().splitlines(), 1)
            if re.search(rf"""[/"']{re.escape(name)}["']""", line)]
    assert len(hits) == 1 and hits[0].startswith("src/speechmorph/artifacts.py"), hits


def test_every_report_result_has_a_caption_file():
    """Every output marked for `snakemake --report` names a caption, and the caption file exists."""
    calls = [(p.name, m.group(1)) for p in (REPO / "workflow" / "rules").glob("*.smk")
             for m in re.finditer(r"\breport\((.*?)\)", p.read_text(), re.S)]
    assert len(calls) >= 18
    for name, args in calls:
        caption = re.search(r'caption="\.\./report/([^"]+)"', args)
        assert caption and (REPO / "workflow" / "report" / caption.group(1)).is_file(), (name, args)


def test_rule_scripts_are_thin():
    long = {p.name: n for p in (REPO / "workflow" / "scripts").glob("*.py")
            if (n := len(p.read_text().splitlines())) > 15}
    assert not long


def test_artifacts_know_their_paths_and_records(tmp_path):
    assert IngestedUtterance.pattern("results/x") == "results/x/corpus/utterances/{uid}"
    u = IngestedUtterance.of(tmp_path, uid="a1")
    assert u.path == tmp_path / "corpus" / "utterances" / "a1" and u.audio_16k.name == "audio_16k.wav"
    assert Region.of(tmp_path).index_path == tmp_path / "mmm" / "region" / "index.tsv"
    for uid, status in (("a1", "ok"), ("b2", "skipped")):
        d = Motion.of(tmp_path, uid=uid).path
        d.mkdir(parents=True)
        Recorded(d).write_record({"id": uid, "status": status, "reason": "no audio stream"})
    found = Motion.every(tmp_path)
    assert [m.name for m in found] == ["a1", "b2"]
    assert found[0].ok and found[0].skip_reason is None
    assert not found[1].ok and found[1].skip_reason == "no audio stream"
    with pytest.raises(FileNotFoundError, match="not a complete stage output"):
        StabilizedUtterance(tmp_path / "nowhere").record


def test_rule_costs_sum_each_rules_jobs(tmp_path):
    header = "s\th:m:s\tmax_rss\tmax_vms\tmax_uss\tmax_pss\tio_in\tio_out\tmean_load\tcpu_time\n"
    files = []
    for rule, name, s, rss in (("ingest", "a", 2.0, 100), ("ingest", "b", 3.5, 250), ("fit_pca", "job", 7.0, "")):
        f = tmp_path / rule / f"{name}.tsv"
        f.parent.mkdir(exist_ok=True)
        f.write_text(header + f"{s}\t0:00:02\t{rss}\t0\t0\t0\t0\t0\t0\t0\n")
        files.append(f)
    rows = {r["rule"]: r for r in rule_costs(files)}
    assert rows["ingest"] == {"rule": "ingest", "jobs": 2, "summed_s": 5.5, "longest_s": 3.5, "peak_mb": 250}
    assert rows["fit_pca"]["jobs"] == 1 and rows["fit_pca"]["peak_mb"] == 0


def test_dvc_code_deps_are_the_import_closure():
    stages = yaml.safe_load((REPO / "dvc.yaml").read_text())["stages"]
    with_homography = set()
    for name, stage in stages.items():
        deps = [d for d in stage["deps"] if isinstance(d, str)]
        runs = [REPO / d for d in deps if d.startswith("workflow/scripts/")]
        closure = {str(f.relative_to(REPO)) for s in runs for f in package_files(s, REPO / "src")}
        assert {d for d in deps if d.startswith("src/") and d.endswith(".py")} == closure, name
        if "src/speechmorph/stabilize/homography.py" in deps:
            with_homography.add(name)
    assert with_homography == {"masks", "stabilize"}


def test_no_module_imports_a_later_stage():
    order = ["corpus", "align", "masks", "stabilize", "mmm", "trajectory", "render", "say", "lipsync", "turing"]
    for p in (REPO / "src" / "speechmorph").rglob("*.py"):
        rel = p.relative_to(REPO / "src" / "speechmorph").parts
        if rel[0] not in order:
            continue
        imported = set(re.findall(r"^from \.\.(\w+)", p.read_text(), flags=re.M))
        later = {m for m in imported if m in order and order.index(m) > order.index(rel[0])}
        assert not later, f"{p}: imports {later}"
