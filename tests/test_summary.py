"""The run's headline figures, the committed references, the tables generated from them and
`speechmorph check`."""

import json
import re

import pytest

from speechmorph import cli
from speechmorph.errors import InputError
from speechmorph.report import reference, summary
from speechmorph.workflow_tools import config_docs

from conftest import REPO


def _metrics(folder, **overrides):
    """A metrics folder with a few of the stages' files (values as the stages write them)."""
    folder.mkdir(parents=True, exist_ok=True)
    files = {
        "corpus.json": {"ok": 300, "duration_s": 899.92},
        "align.json": {"word_boundary_error": {"median_ms": 20.0, "within_one_frame": 0.8642}},
        "mmm.json": {"reconstruction": {"mmm": {"psnr_mean_db": 33.8034, "ssim_mean": float("nan")}}},
    }
    for name, data in {**files, **overrides}.items():
        (folder / name).write_text(json.dumps(data))
    return folder


def test_summarize_reads_scales_and_rounds_and_leaves_out_what_the_run_lacks(tmp_path):
    figures = summary.summarize(_metrics(tmp_path / "metrics"))
    assert figures["corpus.utterances"] == 300
    assert figures["corpus.minutes"] == 15.0                        # 899.92 s / 60, one digit
    assert figures["align.within_one_frame"] == 86.4                # a share printed as %
    assert figures["mmm.mmm.psnr"] == 33.80
    assert "mmm.mmm.ssim" not in figures                            # NaN: not a figure
    assert "lipsync.from_audio.default.opening_r" not in figures    # no lipsync.json
    assert list(figures) == [f.key for f in summary.FIGURES if f.key in figures]


def test_every_figure_has_a_unique_key_a_known_group_and_a_tolerance():
    keys = [f.key for f in summary.FIGURES]
    assert len(keys) == len(set(keys))
    assert {f.group for f in summary.FIGURES} <= set(summary.GROUPS)
    assert all(f.tolerance >= 0 for f in summary.FIGURES)


def _reference(figures):
    return {"corpus": "x", "commit": "abc1234", "machine": "m", "figures": figures,
            "cost": {"wall_min": 39.7, "jobs_summed_min": 65.5}}


def test_check_says_ok_within_tolerance_moved_outside_it_and_missing():
    ref = _reference({"mmm.mmm.psnr": 33.80, "mmm.mmm.ssim": 0.948, "align.boundary_median_ms": 20})
    rows = {r["key"]: r for r in reference.check({"mmm.mmm.psnr": 33.88, "mmm.mmm.ssim": 0.940}, ref)}
    assert rows["mmm.mmm.psnr"]["verdict"] == "ok"                  # 0.08 dB <= 0.1
    assert rows["mmm.mmm.ssim"]["verdict"] == "moved"               # 0.008 > 0.005
    assert rows["mmm.mmm.ssim"]["difference"] == pytest.approx(-0.008)
    assert rows["align.boundary_median_ms"]["verdict"] == "missing"
    text = reference.check_table(list(rows.values()))
    assert "1 of 3 figures within tolerance:" in text
    assert "- moved: Multidimensional morphable model: MMM analysis-synthesis (thesis 6.4): held-out SSIM " \
           "(0.948 -> 0.940)" in text


def test_a_pivot_table_has_a_row_per_clip_and_a_column_per_measure():
    ref = _reference({"lipsync.from_audio.reencoded.opening_r": 0.97, "lipsync.from_audio.default.opening_r": 0.802,
                      "lipsync.from_audio.default.lmd": 2.28})
    lines = reference.table(ref, "lipsync", pivot=True).splitlines()
    assert lines[0] == "| | landmark opening r | LMD (% inter-ocular distance) |"
    assert lines[2] == "| ceiling, real re-encoded | 0.970 | — |"
    assert lines[3] == "| default | 0.802 | 2.28 |"
    assert reference.table(ref, "cost").splitlines()[2] == "| `snakemake all`, every job run, wall (min) | 39.7 |"


def test_fill_rewrites_only_the_generated_blocks(tmp_path):
    (tmp_path / "x.json").write_text(json.dumps(_reference({"corpus.utterances": 300})))
    text = "intro 1.5\n<!-- reference: x corpus -->\nstale\n<!-- /reference -->\nend\n"
    new = reference.fill(text, tmp_path)
    assert new.startswith("intro 1.5\n<!-- reference: x corpus -->\n*x: the run of commit abc1234 on m.*\n")
    assert "| utterances | 300 |\n\n<!-- /reference -->\nend\n" in new and "stale" not in new
    assert reference.fill(new, tmp_path) == new


def test_the_disk_a_run_takes_counts_its_files_once_and_no_linked_file(tmp_path):
    (tmp_path / "run" / "a" / "b").mkdir(parents=True)
    (tmp_path / "run" / "a" / "b" / "x.bin").write_bytes(b"1" * 1000)
    (tmp_path / "run" / "y.bin").write_bytes(b"2" * 234)
    (tmp_path / "big.bin").write_bytes(b"3" * 5000)
    (tmp_path / "run" / "link.bin").symlink_to(tmp_path / "big.bin")
    assert reference.disk_bytes(tmp_path / "run") == 1234


def test_sweeps_join_a_reference_only_after_a_run_that_reproduces_it(tmp_path):
    """add_sweeps: the sweeps after a later run that reproduces the reference's figures join it
    (their own commit in the sweep tables' caption, the sweep's wall time in the cost); after a
    run whose figures moved they are refused, naming the figure."""
    path, run = tmp_path / "x.json", tmp_path / "x"
    path.write_text(json.dumps(_reference({"mmm.mmm.psnr": 33.80})))
    (run / "metrics").mkdir(parents=True)
    (run / "metrics" / "summary.json").write_text(json.dumps({"figures": {"mmm.mmm.psnr": 33.85}}))
    with pytest.raises(InputError, match="sweeps.json: missing; run `snakemake sweeps`"):
        reference.add_sweeps(run, "def5678", 600.0, path)
    points = {"prototypes": {"sweep": "prototypes", "points": [], "heldout": [], "references": {}}}
    (run / "metrics" / "sweeps.json").write_text(json.dumps({"sweeps": points}))
    ref = reference.add_sweeps(run, "def5678", 600.0, path)
    assert ref["sweeps"] == points and ref["sweeps_commit"] == "def5678" and ref["commit"] == "abc1234"
    assert ref["cost"] == {"wall_min": 39.7, "jobs_summed_min": 65.5, "sweeps_wall_min": 10.0}
    assert json.loads(path.read_text()) == ref
    caption = reference.fill("<!-- reference: x sweep_prototypes -->\n<!-- /reference -->\n", tmp_path).splitlines()[1]
    assert caption == ("*x: `snakemake sweeps` at commit def5678 on m, after a run whose figures equal those of "
                       "commit abc1234.*")
    ref = reference.add_sweeps(run, "def5678", 600.0, path, machine="m2")
    assert reference.caption(ref, "cost") == ("*x: the run of commit abc1234 on m; `snakemake sweeps` at commit def5678 "
                                              "on m2, after a run whose figures equal those of commit abc1234.*\n\n")
    assert reference.caption(ref, "corpus") == "*x: the run of commit abc1234 on m.*\n\n"
    (run / "metrics" / "summary.json").write_text(json.dumps({"figures": {"mmm.mmm.psnr": 34.5}}))
    with pytest.raises(InputError, match=r"1 figures differ from .*x.json: mmm.mmm.psnr \(33.8 -> 34.5\)"):
        reference.add_sweeps(run, "def5678", 600.0, path)


def test_the_committed_tables_agree_with_the_references():
    stale = [p.name for p in reference.documents() if reference.fill(p.read_text()) != p.read_text()]
    assert not stale, f"{stale}: tables disagree with docs/reference; run `make reference-tables`"


def test_the_references_name_only_known_figures():
    for path in sorted(reference.REFERENCES.glob("*.json")):
        ref = json.loads(path.read_text())
        assert set(ref["figures"]) <= set(summary.BY_KEY), path
        assert set(ref["cost"]) <= set(reference.COST_LABELS), path


def _prose(text: str) -> str:
    """``text`` without its generated blocks, fenced code and inline code."""
    text = reference.BLOCK.sub("", text)
    text = re.sub(r"\b(?:Table|table|equation|figure|figures) \d+\.\d+", "", text)     # the thesis' numbering
    text = re.sub(r"```.*?```", "", text, flags=re.S)
    return re.sub(r"`[^`\n]*`", "", text)


def test_every_measured_number_in_the_readme_comes_from_a_reference():
    """Outside the generated tables the README states no measured figure (a decimal number or a
    percentage); counts such as "300 utterances" are facts of the corpus, and "Table 10.1" is the
    thesis' numbering, not measurements."""
    prose = _prose((REPO / "README.md").read_text())
    measured = re.findall(r"(?<![\w.])\d+\.\d+(?![\w.])|\d+ ?%", prose)
    assert not measured, f"numbers in README.md outside the generated tables: {measured}"


def test_the_readme_is_short():
    """A newcomer's page: the set-up, the outputs, the GRID figures and the open questions' answers,
    each in a screenful or two; the rest lives in docs/."""
    assert len((REPO / "README.md").read_text().splitlines()) <= 275


def test_check_command_prints_the_table_and_exits_by_the_verdict(tmp_path, capsys):
    run = tmp_path / "results" / "x"
    (run / "metrics").mkdir(parents=True)
    ref = tmp_path / "x.json"
    ref.write_text(json.dumps(_reference({"mmm.mmm.psnr": 33.80, "corpus.utterances": 300})))
    (run / "metrics" / "summary.json").write_text(json.dumps({"figures": {"mmm.mmm.psnr": 33.85,
                                                                        "corpus.utterances": 300}}))
    assert cli.main(["check", str(run), "--reference", str(ref)]) == 0
    out = capsys.readouterr().out
    assert "| Multidimensional morphable model: MMM analysis-synthesis (thesis 6.4): held-out PSNR (dB) | 33.80 | " \
           "33.85 | +0.05 | 0.1 | ok |" in out and "2 of 2 figures within tolerance\n" in out
    (run / "metrics" / "summary.json").write_text(json.dumps({"figures": {"mmm.mmm.psnr": 33.5,
                                                                        "corpus.utterances": 300}}))
    assert cli.main(["check", str(run), "--reference", str(ref)]) == 1
    assert "- moved: Multidimensional morphable model: MMM analysis-synthesis (thesis 6.4): held-out PSNR (dB) " \
           "(33.80 -> 33.50)" in capsys.readouterr().out


def test_check_command_says_when_the_run_rendered_from_audio_onto_another_background(tmp_path, capsys,
                                                                                     monkeypatch):
    run = tmp_path / "results" / "x"
    (run / "metrics").mkdir(parents=True)
    (run / "render").mkdir()
    (run / "metrics" / "summary.json").write_text(json.dumps({"figures": {"corpus.utterances": 300}}))
    ref = tmp_path / "x.json"
    ref.write_text(json.dumps(_reference({"corpus.utterances": 300}) | {"background": "pbivzp"}))
    (run / "render" / "background.json").write_text(json.dumps({"id": "lrik4p", "rule": "the rule"}))
    assert cli.main(["check", str(run), "--reference", str(ref)]) == 0
    out = capsys.readouterr().out
    assert "composited onto utterance lrik4p, the reference's onto pbivzp" in out
    assert "--config 'render={background: pbivzp}'" in out
    (run / "render" / "background.json").write_text(json.dumps({"id": "pbivzp", "rule": "the rule"}))
    assert cli.main(["check", str(run), "--reference", str(ref)]) == 0
    assert "composited onto" not in capsys.readouterr().out
    monkeypatch.setattr(reference, "cost", lambda *args: {})           # the run's timing files are not needed here
    written = reference.write(run, "c0ffee0", "m", "cmd", None, None, tmp_path / "new.json")
    assert written["background"] == json.loads((tmp_path / "new.json").read_text())["background"] == "pbivzp"


def test_check_command_names_a_missing_summary_and_a_missing_reference(tmp_path, capsys):
    run = tmp_path / "results" / "x"
    run.mkdir(parents=True)
    ref = tmp_path / "x.json"
    ref.write_text(json.dumps(_reference({})))
    assert cli.main(["check", str(run), "--reference", str(ref)]) == 2
    assert f"{run / 'metrics' / 'summary.json'}: missing; make the run's summary first" in capsys.readouterr().err
    assert cli.main(["check", str(run), "--reference", str(tmp_path / "no.json")]) == 2
    assert f"{tmp_path / 'no.json'}: no reference to compare {run} with" in capsys.readouterr().err
    (tmp_path / "bad.json").write_text("{not json")
    assert cli.main(["check", str(run), "--reference", str(tmp_path / "bad.json")]) == 2
    assert f"{tmp_path / 'bad.json'}: not a reference file (" in capsys.readouterr().err


def test_the_configuration_page_is_current_and_describes_every_setting():
    text = config_docs.render()
    assert (REPO / "config" / "README.md").read_text() == text, "config/README.md is stale: run `make config-docs`"
    undocumented = [k for k, t, _, m in config_docs.rows(config_docs.yaml.safe_load(config_docs.SCHEMA.read_text()))
                    if not m]
    assert not undocumented, f"settings without a description in the params schema: {undocumented}"


def test_a_figure_that_rounds_to_zero_is_printed_without_a_sign():
    key = next(f.key for f in summary.FIGURES if f.key.endswith("frozen.opening_r"))
    assert (summary.formatted(key, -0.0001), summary.formatted(key, -0.5), summary.formatted(key, 0.0)) == \
        ("0.000", "-0.500", "0.000")
