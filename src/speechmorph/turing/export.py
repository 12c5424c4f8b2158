"""Export of the chapter 10 experiments: stimuli, per-subject trial lists, the jsPsych experiment
(information and consent, a media check, instructions, practice, trials with attention checks, a
completion page), a JATOS study archive of the same files, the answer key and PsychoPy-style
conditions files.

Layout (``out_dir``):

- ``experiment/``: self-contained, served by its ``server.py`` on 127.0.0.1:
  ``index.html``, ``experiment.js``, ``config.json`` (the texts, the completion code, the media
  check, the lipreading response format), ``jspsych/`` (jsPsych and its plugins, copied from
  ``node_modules``), ``stimuli/clip_NNN.mp4`` (anonymous names; the lipreading clips have no audio
  stream) and ``stimuli/media_check*.mp4``, ``trials/<paradigm>_<n>.json`` (clip names and
  attention checks) and ``trials/practice_<paradigm>.json``; its ``server.py`` saves the answers
  outside it, in ``answers/`` beside ``out_dir`` (see :mod:`speechmorph.turing.web.server`), so
  that a new export never deletes them;
- ``jatos_study.jzip``: the same experiment as a JATOS study archive ("Import study"): a ``.jas``
  study description (version 3, as JATOS 3.10 writes it) and the study assets folder, whose
  ``index.html`` loads ``jatos.js``;
- ``answer_key.csv`` (clip, utterance, kind, sound), ``transcripts.csv`` (utterance, transcript)
  and ``conditions_<paradigm>.csv`` (subject, trial, type, stimulus_1, stimulus_2, correct_key)
  beside it, never inside ``experiment/``.
"""

from __future__ import annotations

import json
import shutil
import uuid
import zipfile
from importlib import resources
from pathlib import Path

import numpy as np

from ..atomic import atomic_dir, write_csv
from ..words import normalise
from .lipreading import GRID_SLOTS
from .silent import silent_copy
from .trials import (PARADIGMS, attention_checks_for, clip_keys, clip_names, practice_keys, practice_trials,
                     subject_trials, with_attention_checks)

#: The answer key of an export folder: clip, utterance, kind, sound.
ANSWER_KEY = "answer_key.csv"
#: The transcripts of the test and practice utterances, beside the answer key.
TRANSCRIPTS = "transcripts.csv"
#: The JATOS study archive of an export folder.
JATOS_ARCHIVE = "jatos_study.jzip"
JATOS_DIR = "speechmorph_turing"

#: (file in node_modules, name in experiment/jspsych/)
JSPSYCH_FILES = (("jspsych/dist/index.browser.min.js", "jspsych.js"), ("jspsych/css/jspsych.css", "jspsych.css"),
                 *((f"@jspsych/plugin-{p}/dist/index.browser.min.js", f"plugin-{p}.js")
                   for p in ("video-keyboard-response", "html-button-response", "html-keyboard-response",
                             "survey-html-form")))
CORRECT_KEY = {"real": "r", "synthetic": "s", 1: "1", 2: "2"}
CONDITION_COLUMNS = ("subject", "trial", "type", "stimulus_1", "stimulus_2", "correct_key")
#: What index.html says where the JATOS copy loads jatos.js.
JATOS_SLOT = "<!-- jatos.js -->"
_FIXED_DATE = (2020, 1, 1, 0, 0, 0)
#: Other answers of the media check when the corpus has fewer than three other words.
SPARE_WORDS = ("garden", "river", "table", "window")


def export(clips: dict[tuple[str, str], Path], node_modules: Path, *, subjects: int, seed: int, out_dir: Path,
           transcripts: dict[str, str], media_check: Path, media_check_transcript: str, settings: dict,
           response_format: str, practice: dict[tuple[str, str], Path] | None = None) -> dict:
    """Write the export for the test clips ``clips`` {(utterance, kind): mp4}, kind in {real,
    synthetic, thesis}, and the ``practice`` clips (utterances not in the test; kinds real and
    synthetic). ``transcripts``: utterance -> transcript of every test and practice utterance;
    ``media_check``: a clip with sound (not in the test) and its transcript; ``settings``: the
    ``turing.experiment`` block (a trial list of M trials gets at most M attention checks);
    ``response_format``: the lipreading answer (grid or text)."""
    practice = practice or {}
    missing = [src for src, _ in JSPSYCH_FILES if not (Path(node_modules) / src).is_file()]
    if missing:
        raise FileNotFoundError(f"{node_modules}: missing {', '.join(missing)} (run `make node_modules`)")
    uids = sorted({u for u, _ in clips})
    if not uids:
        raise ValueError("Turing export: no held-out utterance (the corpus has fewer utterances than "
                         "mmm.holdout_every; set it smaller)")
    incomplete = [u for u in uids if any((u, k) not in clips for k in ("real", "synthetic", "thesis"))]
    incomplete += [u for u in sorted({u for u, _ in practice}) if any((u, k) not in practice for k in ("real", "synthetic"))]
    if incomplete:
        raise ValueError(f"Turing export: utterances without all their clips: {', '.join(incomplete)}")
    practice_uids = sorted({u for u, _ in practice})
    if set(practice_uids) & set(uids):
        raise ValueError(f"Turing export: practice utterances in the test: {sorted(set(practice_uids) & set(uids))}")
    names = clip_names(clip_keys(uids) + practice_keys(practice_uids), seed)
    sources = {**clips, **practice}
    checks = attention_checks_for(settings["attention_checks"], uids)
    with atomic_dir(out_dir) as tmp:
        exp = tmp / "experiment"
        for sub in ("stimuli", "trials", "jspsych"):
            (exp / sub).mkdir(parents=True)
        web = resources.files("speechmorph.turing") / "web"
        for name in ("experiment.js", "server.py"):
            (exp / name).write_text((web / name).read_text())
        page = (web / "index.html").read_text()
        (exp / "index.html").write_text(page.replace(JATOS_SLOT + "\n", ""))
        for src, dst in JSPSYCH_FILES:
            shutil.copyfile(Path(node_modules) / src, exp / "jspsych" / dst)
        for (uid, kind, sound), name in names.items():
            if sound == "silent":
                silent_copy(sources[(uid, kind)], exp / "stimuli" / name)
            else:
                shutil.copyfile(sources[(uid, kind)], exp / "stimuli" / name)
        shutil.copyfile(media_check, exp / "stimuli" / "media_check.mp4")
        silent_copy(media_check, exp / "stimuli" / "media_check_silent.mp4")
        config = page_config(settings, subjects=subjects, response_format=response_format, seed=seed,
                             media_check_transcript=media_check_transcript,
                             vocabulary=sorted({w for t in transcripts.values() for w in normalise(t)}))
        (exp / "config.json").write_text(json.dumps(config, indent=1) + "\n")
        write_csv(tmp / ANSWER_KEY, [{"clip": n, "utterance": u, "kind": k, "sound": s}
                                     for n, u, k, s in sorted((n, u, k, s) for (u, k, s), n in names.items())])
        write_csv(tmp / TRANSCRIPTS, [{"utterance": u, "transcript": t} for u, t in sorted(transcripts.items())])
        for paradigm in PARADIGMS:
            (exp / "trials" / f"practice_{paradigm}.json").write_text(
                json.dumps(practice_trials(practice_uids, paradigm=paradigm, names=names)))
            rows = []
            for s in range(subjects):
                trials = with_attention_checks(subject_trials(uids, paradigm=paradigm, subject=s, names=names, seed=seed),
                                               checks=checks, paradigm=paradigm, subject=s, seed=seed)
                (exp / "trials" / f"{paradigm}_{s}.json").write_text(
                    json.dumps([t if "attention" in t else {"stimuli": t["stimuli"]} for t in trials]))
                rows += [dict(zip(CONDITION_COLUMNS, (s, i, *condition_row(t)))) for i, t in enumerate(trials)]
            write_csv(tmp / f"conditions_{paradigm}.csv", rows)
        write_jatos_archive(exp, tmp / JATOS_ARCHIVE, page=page, seed=seed, title=settings["title"])
    return {"utterances": len(uids), "practice_utterances": len(practice_uids), "clips": len(names),
            "subjects_per_paradigm": subjects, "attention_checks": checks, "lipreading_response": response_format}


def condition_row(trial: dict) -> tuple:
    """(type, stimulus_1, stimulus_2, correct_key) of a trial for the conditions files; lipreading's
    correct answer is its condition's transcript (in ``transcripts.csv``), so its key is the condition."""
    if "attention" in trial:
        return "attention", "", "", trial["attention"]
    truth = trial["truth"]
    return ("trial", *(trial["stimuli"] + [""])[:2], CORRECT_KEY.get(truth, truth))


def page_config(settings: dict, *, subjects: int, response_format: str, seed: int, media_check_transcript: str,
                vocabulary: list[str]) -> dict:
    """``config.json`` of the experiment: the ``turing.experiment`` texts and completion, the trial
    lists per paradigm, the lipreading answer form and the media check: "which word did the talker
    say last?" among the last word of ``media_check_transcript`` and three other corpus words."""
    words = normalise(media_check_transcript)
    if not words:
        raise ValueError(f"Turing export: the media check clip's transcript {media_check_transcript!r} has no word")
    last = words[-1]
    others = sorted({w for w in (*vocabulary, *SPARE_WORDS) if w != last})
    rng = np.random.default_rng([seed, 11])
    choices = [last, *rng.choice(others, size=min(3, len(others)), replace=False).tolist()]
    return {
        "title": settings["title"], "information": settings["information"], "consent": settings["consent"],
        "instructions": settings["instructions"], "completion_code": settings["completion_code"],
        "completion_url": settings["completion_url"], "subjects": subjects,
        "lipreading": {"format": response_format, "slots": {k: list(v) for k, v in GRID_SLOTS.items()}},
        "media_check": {"clip": "media_check.mp4", "silent_clip": "media_check_silent.mp4",
                        "choices": sorted(choices), "answer": last},
    }


def write_jatos_archive(experiment: Path, path: Path, *, page: str, seed: int, title: str) -> None:
    """A JATOS study archive (``.jzip``, what JATOS's "Import study" reads: one ``.jas`` file, the
    study as ``{"version": "3", "data": {...}}``, and one folder, the study assets, named by its
    ``dirName``) of the experiment folder, without ``server.py``; its ``index.html`` loads
    ``jatos.js``. Layout and fields as JATOS 3.10.4 exports a study (ImportExportService,
    JsonUtils.studyAsJsonForIO). UUIDs come from ``seed``: a new export replaces the imported study."""
    ids = [str(uuid.uuid5(uuid.NAMESPACE_URL, f"speechmorph-turing/{seed}/{part}")) for part in ("study", "component", "batch")]
    study = {"version": "3", "data": {
        "uuid": ids[0], "title": title, "description": "Visual Turing tests and lipreading (Ezzat 2002, chapter 10), "
        "exported by speechmorph. Add ?paradigm=single|fast|double|lipreading to the study link.",
        "groupStudy": False, "linearStudy": False, "allowPreview": False, "dirName": JATOS_DIR, "comments": "",
        "jsonData": None, "endRedirectUrl": None, "studyEntryMsg": None,
        "componentList": [{"uuid": ids[1], "title": "Experiment", "htmlFilePath": "index.html", "reloadable": False,
                           "active": True, "comments": "", "jsonData": None}],
        "batchList": [{"uuid": ids[2], "title": "Default", "active": True, "maxActiveMembers": None,
                       "maxTotalMembers": None, "maxTotalWorkers": None,
                       "allowedWorkerTypes": ["Jatos", "PersonalSingle", "PersonalMultiple", "GeneralSingle",
                                              "GeneralMultiple"], "comments": None, "jsonData": None}]}}
    files = sorted(p for p in experiment.rglob("*") if p.is_file() and p.name not in ("server.py", "index.html"))
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        def add(name: str, data: bytes) -> None:
            info = zipfile.ZipInfo(name, date_time=_FIXED_DATE)
            info.compress_type, info.external_attr = zipfile.ZIP_DEFLATED, 0o644 << 16
            z.writestr(info, data)
        add(f"{JATOS_DIR}.jas", json.dumps(study, indent=2).encode())
        add(f"{JATOS_DIR}/index.html", page.replace(JATOS_SLOT, '<script src="jatos.js"></script>').encode())
        for p in files:
            add(f"{JATOS_DIR}/{p.relative_to(experiment).as_posix()}", p.read_bytes())
