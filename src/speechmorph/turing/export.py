"""Export of the visual Turing test: stimuli, per-subject trial lists, the jsPsych experiment,
the answer key and PsychoPy-style conditions files.

Layout (``out_dir``):

- ``experiment/``: self-contained, served by its ``server.py`` on 127.0.0.1:
  ``index.html``, ``experiment.js``, ``jspsych/`` (jsPsych and its video plugin, copied
  from ``node_modules``), ``stimuli/clip_NNN.mp4`` (anonymous names), ``trials/<paradigm>_<n>.json``
  (clip names only); its ``server.py`` saves the answers outside it, in ``answers/`` beside
  ``out_dir`` (see :mod:`speechmorph.turing.web.server`), so that a new export never deletes them;
- ``answer_key.csv`` (clip, utterance, kind) and ``conditions_<paradigm>.csv`` (subject, trial,
  stimulus_1, stimulus_2, correct_key) beside it, never inside ``experiment/``.
"""

from __future__ import annotations

import csv
import json
import shutil
from importlib import resources
from pathlib import Path

from ..atomic import atomic_dir
from .trials import PARADIGMS, clip_names, subject_trials

#: The answer key of an export folder: clip, utterance, kind.
ANSWER_KEY = "answer_key.csv"

#: (file in node_modules, name in experiment/jspsych/)
JSPSYCH_FILES = (("jspsych/dist/index.browser.min.js", "jspsych.js"), ("jspsych/css/jspsych.css", "jspsych.css"),
                 ("@jspsych/plugin-video-keyboard-response/dist/index.browser.min.js",
                  "plugin-video-keyboard-response.js"))
CORRECT_KEY = {"real": "r", "synthetic": "s", 1: "1", 2: "2"}


def export(clips: dict[tuple[str, str], Path], node_modules: Path, *, subjects: int, seed: int, out_dir: Path) -> dict:
    """Write the export for ``clips`` {(utterance, kind): mp4}, kind in {real, synthetic}."""
    missing = [src for src, _ in JSPSYCH_FILES if not (Path(node_modules) / src).is_file()]
    if missing:
        raise FileNotFoundError(f"{node_modules}: missing {', '.join(missing)} (run `make node_modules`)")
    uids = sorted({u for u, _ in clips})
    if not uids:
        raise ValueError("Turing export: no held-out utterance (the corpus has fewer utterances than "
                         "mmm.holdout_every; set it smaller)")
    incomplete = [u for u in uids if (u, "real") not in clips or (u, "synthetic") not in clips]
    if incomplete:
        raise ValueError(f"Turing export: utterances without both clips: {', '.join(incomplete)}")
    names = clip_names(uids, seed)
    with atomic_dir(out_dir) as tmp:
        exp = tmp / "experiment"
        for sub in ("stimuli", "trials", "jspsych"):
            (exp / sub).mkdir(parents=True)
        web = resources.files("speechmorph.turing") / "web"
        for name in ("index.html", "experiment.js", "server.py"):
            (exp / name).write_text((web / name).read_text())
        for src, dst in JSPSYCH_FILES:
            shutil.copyfile(Path(node_modules) / src, exp / "jspsych" / dst)
        for key, path in clips.items():
            shutil.copyfile(path, exp / "stimuli" / names[key])
        with open(tmp / ANSWER_KEY, "w", newline="") as fh:
            w = csv.writer(fh, lineterminator="\n")
            w.writerow(["clip", "utterance", "kind"])
            w.writerows(sorted((n, u, k) for (u, k), n in names.items()))
        for paradigm in PARADIGMS:
            rows = []
            for s in range(subjects):
                trials = subject_trials(uids, paradigm=paradigm, subject=s, names=names, seed=seed)
                (exp / "trials" / f"{paradigm}_{s}.json").write_text(
                    json.dumps([{"stimuli": t["stimuli"]} for t in trials]))
                rows += [(s, i, *(t["stimuli"] + [""])[:2], CORRECT_KEY[t["truth"]]) for i, t in enumerate(trials)]
            with open(tmp / f"conditions_{paradigm}.csv", "w", newline="") as fh:
                w = csv.writer(fh, lineterminator="\n")
                w.writerow(["subject", "trial", "stimulus_1", "stimulus_2", "correct_key"])
                w.writerows(rows)
    return {"utterances": len(uids), "clips": len(names), "subjects_per_paradigm": subjects}
