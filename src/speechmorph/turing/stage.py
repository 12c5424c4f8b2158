"""The Turing stage's analysis job: Table 10.1 and the intelligibility table (a simulated
chance-level run, or a real experiment's answers; the attention checks' exclusion rule applied),
the subjects each paradigm needs and a real run's achieved power, and the objective observer of each
articulation method on what a viewer sees: the encoded clips' mouths (:func:`.analysis.viewer_features`)."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np

from .. import media
from ..atomic import atomic_dir, write_json, write_text
from ..artifacts import IngestedUtterance
from ..lipsync import stage as lipsync_stage
from ..words import normalise
from . import analysis, lipreading, power
from .export import ANSWER_KEY, TRANSCRIPTS, export
from .simulate import simulate
from .trials import TURING_PARADIGMS, attention_checks_for


def export_job(i, p, out: Path) -> dict:
    """Rule export_turing: the export of the test clips (``i.real`` of ``p.uids``, and theirs in the
    held-out render folders ``i.synthetic``, ``i.thesis``), the practice clips (of ``p.practice_uids``)
    and the media check clip, with the transcripts of the ingested utterances ``i.utterances``."""
    synthetic, thesis = Path(i.synthetic), Path(i.thesis)
    clips, practice = {}, {}
    for uid, real in zip(p.uids, i.real):
        clips.update({(uid, "real"): Path(real), (uid, "synthetic"): synthetic / f"{uid}.mp4",
                      (uid, "thesis"): thesis / f"{uid}.mp4"})
    for uid, real in zip(p.practice_uids, i.practice_real):
        practice.update({(uid, "real"): Path(real), (uid, "synthetic"): synthetic / f"{uid}.mp4"})
    said = {r["id"]: r["transcript"] for r in (IngestedUtterance(d).record for d in i.utterances)}
    fmt = lipreading.response_format([said[u] for u in p.uids], p.lipreading["response"])
    return export(clips, Path(i.node_modules).parent, subjects=p.subjects, seed=p.seed, out_dir=Path(out),
                  transcripts={u: said[u] for u in [*p.uids, *p.practice_uids]}, media_check=Path(i.media_check[0]),
                  media_check_transcript=said[p.media_check_uid], settings=p.experiment, response_format=fmt,
                  practice=practice)


def analysis_job(i, p, o) -> dict:
    """Rule analyze_turing: :func:`analyze`, the objective observers and ``metrics/turing.json``."""
    results = analyze(i.export, i.responses, uids=list(p.uids), simulated_subjects=p.turing["simulated_subjects"],
                      seed=p.seed, experiment=p.turing["experiment"], power_settings=p.turing["power"],
                      simulated_out=o.simulated, table_out=o.table, intelligibility_out=o.intelligibility)
    seen = {m: viewed(lipsync_stage.clip_paths(i[m]), i[f"{m}_landmarks"], i[f"{m}_appearance"])
            for m in ("real", *p.methods)}
    observed = observers(seen["real"], {m: seen[m] for m in p.methods}, seed=p.seed, fold_seeds=p.fold_seeds)
    return write_metrics(o.metrics, results=results, observed=observed, method=p.method, utterances=len(p.uids))


def read_export(export_dir: Path) -> tuple[dict, dict[str, str], str]:
    """The export's answer key, transcripts (utterance -> transcript) and lipreading answer format."""
    export_dir = Path(export_dir)
    with open(export_dir / TRANSCRIPTS, newline="") as fh:
        transcripts = {r["utterance"]: r["transcript"] for r in csv.DictReader(fh)}
    config = json.loads((export_dir / "experiment" / "config.json").read_text())
    return analysis.read_key(export_dir / ANSWER_KEY), transcripts, config["lipreading"]["format"]


def analyze(export_dir: Path, responses: list[Path], *, uids: list[str], simulated_subjects: int, seed: int,
            experiment: dict, power_settings: dict, simulated_out: Path, table_out: Path,
            intelligibility_out: Path) -> dict:
    """Score ``responses`` (jsPsych CSVs; none: simulated subjects answering at chance, written to
    ``simulated_out``) against the export's answer key, leave out the subjects the exclusion rule
    (``experiment.max_attention_failures``) excludes, and write Table 10.1 and the intelligibility
    table (Markdown) with the sample sizes of ``power_settings``; returns what they show."""
    key, transcripts, fmt = read_export(export_dir)
    names = {(c["utterance"], c["kind"], c["sound"]): clip for clip, c in key.items()}
    with atomic_dir(Path(simulated_out)) as tmp:                 # the simulated run appears whole or not at all
        simulated = simulate(uids, names, subjects=simulated_subjects, seed=seed, out_dir=tmp, transcripts=transcripts,
                             response_format=fmt, attention_checks=attention_checks_for(experiment["attention_checks"], uids))
        paths, source = (responses, f"responses in {Path(responses[0]).parent}") if responses else \
            (simulated, "simulated subjects answering at chance")
        rows = analysis.read_rows(paths)
    rule = experiment["max_attention_failures"]
    left_out = analysis.excluded(rows, rule)
    kept = [r for r in analysis.answers(rows) if analysis.subject_of(r) not in left_out]
    turing = analysis.table([r for r in kept if r["paradigm"] in TURING_PARADIGMS], key)
    reading = lipreading.table([r for r in kept if r["paradigm"] == "lipreading"], key, transcripts, fmt)
    sizes = sample_sizes(turing, reading, power_settings, trials=len(uids),
                         words=len(uids) / 3 * np.mean([len(normalise(transcripts[u])) for u in uids]))
    subjects = sorted({analysis.subject_of(r) for r in rows})
    exclusion = {"rule": f"more than {rule} failed attention checks", "subjects": len(subjects),
                 "excluded": [list(s) for s in sorted(left_out, key=lambda s: (s[0], int(s[1]), s[2]))]}
    note = exclusion_note(exclusion)
    write_text(table_out, f"Table 10.1 ({source})\n\n" + analysis.markdown(turing) + "\n" +
               power_markdown(sizes, TURING_PARADIGMS, power_settings) + note)
    write_text(intelligibility_out, f"Intelligibility: lipreading of silent clips ({source}; {fmt} answers)\n\n" +
               lipreading.markdown(reading) + "\n" + power_markdown(sizes, ("lipreading",), power_settings) + note)
    return {"table_10_1": turing, "intelligibility": reading, "power": sizes, "exclusion": exclusion, "source": source}


def sample_sizes(turing: list[dict], reading: dict, settings: dict, *, trials: int, words: float) -> dict:
    """Per paradigm the subjects needed (:mod:`.power`: ``settings.accuracy`` against 50 % over
    ``trials`` trials a subject; lipreading: ``settings.difference`` over ``words`` words a
    condition) and the achieved power of this run (its subjects and their sd)."""
    alpha, target = settings["alpha"], settings["power"]
    out = {}
    for paradigm in TURING_PARADIGMS:
        row = next((r for r in turing if r["paradigm"] == paradigm), None)
        out[paradigm] = {**power.plan(effect=power.accuracy_effect(settings["accuracy"], trials), power=target, alpha=alpha),
                         "detect": f"{100 * settings['accuracy']:.0f} % correct against 50 %",
                         "achieved_power": power.achieved(shift=100 * (settings["accuracy"] - 0.5), sd=row and row["sd"],
                                                          n=row["subjects"] if row else 0, alpha=alpha)}
    test = next((t for t in reading["paired_tests"] if t["condition"] == "synthetic"), None)
    out["lipreading"] = {**power.plan(effect=power.difference_effect(settings["difference"], max(1, round(words))),
                                      power=target, alpha=alpha),
                         "detect": f"real minus default word accuracy of {100 * settings['difference']:.0f} points",
                         "achieved_power": power.achieved(shift=100 * settings["difference"], sd=test and test["sd_difference"],
                                                          n=test["subjects"] if test else 0, alpha=alpha)}
    return out


def power_markdown(sizes: dict, paradigms: tuple[str, ...], settings: dict) -> str:
    """The sample-size lines under a table."""
    lines = [f"Subjects needed (power {settings['power']}, two-sided α {settings['alpha']}; subjects differing only by "
             "their trials' binomial noise, so a lower bound), and this run's achieved power (its own sd over subjects):", ""]
    for p in paradigms:
        s = sizes[p]
        achieved = "n/a" if s["achieved_power"] is None else f"{s['achieved_power']:.2f}"
        lines.append(f"- {p}: to detect {s['detect']}: {s['subjects_needed']} subjects (d = {s['effect_size_d']:.2f}); "
                     f"achieved power {achieved}")
    return "\n".join(lines) + "\n"


def exclusion_note(exclusion: dict) -> str:
    """The exclusion rule's line under a table."""
    who = ", ".join(f"{p} {s}{' ' + pid if pid else ''}" for p, s, pid in exclusion["excluded"]) or "none"
    return (f"\nExcluded ({exclusion['rule']}): {len(exclusion['excluded'])} of {exclusion['subjects']} subject "
            f"trial lists ({who}).\n")


def viewed(videos: dict[str, Path], landmarks: Path, looks: Path) -> dict[str, np.ndarray]:
    """uid -> :func:`.analysis.viewer_features` of each encoded clip (``videos``: uid -> mp4) with its
    landmarks and mouth appearance (the lip-sync stage's files of the clip set)."""
    marks, appearance = lipsync_stage.load(landmarks), lipsync_stage.load_appearance(looks)
    return {uid: analysis.viewer_features(media.read_frames(path), marks[uid], appearance[uid])
            for uid, path in sorted(videos.items())}


def observers(real: dict[str, np.ndarray], synthetic: dict[str, dict[str, np.ndarray]], *, seed: int,
              fold_seeds: int) -> dict:
    """The objective observer of each method (``synthetic``: method -> uid -> features) against the
    real clips' features (uid -> features), on the utterances both have (5 folds, or fewer)."""
    out = {}
    for method, features in synthetic.items():
        uids = sorted(set(features) & set(real))
        out[method] = analysis.observe_features({u: (real[u], features[u]) for u in uids}, analysis.VIEWER_FEATURES,
                                                folds=min(5, len(uids)), seed=seed, fold_seeds=fold_seeds)
    return out


def write_metrics(metrics_out: Path, *, results: dict, observed: dict, method: str, utterances: int) -> dict:
    """``metrics/turing.json``: Table 10.1, the intelligibility table, sample sizes, the exclusions,
    the objective observer of ``method`` and of every method."""
    metrics = {**results, "objective_observer": observed[method], "objective_observer_by_method": observed,
               "method": method, "utterances": utterances, "observer_utterances": observed[method]["clips"] // 2}
    write_json(metrics_out, metrics)
    return metrics
