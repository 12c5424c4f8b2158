"""The exported experiment, run end to end in headless Debian chromium by a simulated participant
(consent, media check, practice, trials with attention checks, completion code), in every paradigm;
the answers it saves are analysed into Table 10.1 and the intelligibility table. The JATOS archive
runs the same way with a stand-in for JATOS's jatos.js that records the calls."""

import csv
import io
import json
import re
import shutil
import subprocess
import sys
import zipfile

import numpy as np
import pytest

from speechmorph.render.encode import write_mp4
from speechmorph.turing import analysis, lipreading, stage
from speechmorph.turing.export import JATOS_ARCHIVE, JATOS_DIR, export
from speechmorph.turing.walkthrough import GRID_ANSWER, TYPED_ANSWER, take_part

from conftest import REPO

CHROMIUM = shutil.which("chromium")
NODE_MODULES = REPO / "node_modules"
PARADIGMS = ("single", "fast", "double", "lipreading")
SETTINGS = {"title": "A test study", "information": "<p>About this study.</p>", "consent": "I agree.",
            "instructions": {p: f"Instructions of {p}." for p in PARADIGMS}, "practice": 1, "attention_checks": 1,
            "max_attention_failures": 0, "completion_code": "C0DE42", "completion_url": None}
GRID = {"u1": "bin blue at f two now", "u2": "set red by a nine soon", "p1": "lay green in b one again",
        "bg": "place white with c three please"}
STAND_IN = """
window.__jatos = [];
window.jatos = {
  urlQueryParameters: Object.fromEntries(new URLSearchParams(window.location.search)),
  studyResultId: "17",
  onLoad(callback) { window.__jatos.push(["onLoad"]);
    if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", callback); else callback(); },
  submitResultData(data) { window.__jatos.push(["submitResultData", data]); return Promise.resolve(); },
  endStudy(...args) { window.__jatos.push(["endStudy", ...args]); },
  endStudyAndRedirect(...args) { window.__jatos.push(["endStudyAndRedirect", ...args]); },
};
"""


def _clip(path, shade):
    frames = [np.full((48, 64, 3), shade + k, np.uint8) for k in range(12)]
    audio = (0.05 * np.sin(np.arange(7680) / 4.0))[None].astype(np.float32)
    write_mp4(path, iter(frames), fps=25, size=(48, 64), audio=audio, audio_rate=16000)


def _export(tmp_path, transcripts):
    clips, practice = {}, {}
    for i, uid in enumerate(("u1", "u2", "p1", "bg")):
        for j, kind in enumerate(("real", "synthetic", "thesis")):
            path = tmp_path / f"{uid}_{kind}.mp4"
            _clip(path, 40 * i + 30 * j)
            (practice if uid == "p1" else clips)[(uid, kind)] = path
    media = clips.pop(("bg", "real"))
    for kind in ("synthetic", "thesis"):
        clips.pop(("bg", kind))
    practice.pop(("p1", "thesis"))
    out = tmp_path / "turing"
    fmt = lipreading.response_format([transcripts["u1"], transcripts["u2"]])
    export(clips, NODE_MODULES, subjects=2, seed=7, out_dir=out, transcripts={u: transcripts[u] for u in ("u1", "u2", "p1")},
           media_check=media, media_check_transcript=transcripts["bg"], settings=SETTINGS, response_format=fmt,
           practice=practice)
    return out


def _serve(args):
    server = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    line = server.stdout.readline()
    return server, int(re.search(r"(?::|port )(\d+)", line).group(1))


@pytest.fixture
def browser():
    if CHROMIUM is None:
        pytest.skip("Debian chromium is not installed (make browser installs it, as root)")
    if not (NODE_MODULES / "@jspsych" / "plugin-survey-html-form").is_dir():
        pytest.skip("jsPsych is not installed (make node_modules)")
    pytest.importorskip("playwright.sync_api")
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        chromium = p.chromium.launch(executable_path=CHROMIUM, headless=True,
                                     args=["--no-sandbox", "--autoplay-policy=no-user-gesture-required"])
        yield chromium
        chromium.close()


def test_every_paradigm_runs_in_chromium_and_its_answers_are_analysed(browser, tmp_path):
    out = _export(tmp_path, GRID)
    server, port = _serve([sys.executable, str(out / "experiment" / "server.py"), "0"])
    try:
        page = browser.new_page()
        shots = tmp_path / "shots"
        shots.mkdir()
        for paradigm in PARADIGMS:
            pages = take_part(page, f"http://127.0.0.1:{port}/index.html?paradigm={paradigm}&subject=1", paradigm,
                              shots=shots)
            assert pages[:4] == ["consent", "media_check", "media_check_question", "instructions"], pages
            assert pages[4] == "practice" and "practice_end" in pages and pages[-1] == "completion", pages
            assert "attention" in pages and pages.index("attention") > pages.index("practice_end"), pages
            assert page.inner_text("#code") == "C0DE42"
    finally:
        server.terminate()
        server.wait(10)
    assert (shots / "lipreading_lipreading_answer.png").stat().st_size > 5_000
    saved = sorted((out.parent / "answers").glob("*.csv"))      # beside the export, outside it
    assert [p.name for p in saved] == [f"{p}_1.csv" for p in ("double", "fast", "lipreading", "single")]
    rows = analysis.read_rows(saved)
    tasks = {(r["paradigm"], r["task"]) for r in rows}
    for paradigm in PARADIGMS:
        assert {(paradigm, t) for t in ("consent", "media_check", "practice", "response", "attention")} <= tasks
    assert sum(r["paradigm"] == "double" and r["task"] == "response" for r in rows) == 2   # one answer per pair
    assert all(r["response"] == r["expected"] for r in rows if r["task"] == "attention")
    results = stage.analyze(out, saved, uids=["u1", "u2"], simulated_subjects=2, seed=7, experiment=SETTINGS,
                            power_settings={"accuracy": 0.6, "difference": 0.15, "power": 0.8, "alpha": 0.05},
                            simulated_out=tmp_path / "simulated", table_out=tmp_path / "table_10-1.md",
                            intelligibility_out=tmp_path / "table_intelligibility.md")
    assert results["exclusion"]["excluded"] == [] and results["exclusion"]["subjects"] == 4
    key = analysis.read_key(out / "answer_key.csv")
    for t in results["table_10_1"]:          # subject 1 always pressed the same key: % correct from the key
        own = [r for r in analysis.answers(rows) if r["paradigm"] == t["paradigm"]]
        expected = 100 * np.mean([analysis.score_trial(t["paradigm"], stimuli=r["stimuli"].split("|"),
                                                       response=r["response"], key=key) for r in own])
        assert t["subjects"] == 1 and t["percent_correct"] == pytest.approx(expected)
    reading = results["intelligibility"]
    assert reading["format"] == "grid"
    shown = [key[r["stimuli"]] for r in analysis.answers(rows) if r["paradigm"] == "lipreading"]
    for cond in reading["conditions"]:       # the walker picked GRID_ANSWER: its score is known
        words = [lipreading.score(json.dumps(GRID_ANSWER), GRID[c["utterance"]], "grid") for c in shown
                 if c["kind"] == cond["condition"]]
        assert cond["word_accuracy"] == pytest.approx(100 * np.mean([v for w in words for v in w.values()]), abs=0.01)
    assert "| Single pres. | 1 |" in (tmp_path / "table_10-1.md").read_text()
    assert "Intelligibility" in (tmp_path / "table_intelligibility.md").read_text()


def test_the_jatos_archive_runs_with_jatos_js_and_records_a_prolific_participant(browser, tmp_path):
    transcripts = {"u1": "the cat sat", "u2": "a dog ran home", "p1": "hello there", "bg": "good morning"}
    out = _export(tmp_path, transcripts)
    assets = tmp_path / "jatos"
    with zipfile.ZipFile(out / JATOS_ARCHIVE) as z:
        names = z.namelist()
        # what JATOS 3.10.4's import reads: exactly one .jas file and one folder, the study's dirName
        assert [n for n in names if n.endswith(".jas")] == [f"{JATOS_DIR}.jas"]
        assert {n.split("/")[0] for n in names if "/" in n} == {JATOS_DIR}
        study = json.loads(z.read(f"{JATOS_DIR}.jas"))
        z.extractall(assets)
    assert study["version"] == "3" and study["data"]["dirName"] == JATOS_DIR
    # JATOS 3.10.4's StudyProperties.validate: a title, a legal folder name that is none of its own
    assert study["data"]["title"].strip() and JATOS_DIR not in ("jatos", "publix", "public", "assets",
                                                                "study_assets_root", "study_assets")
    assert not re.search(r"[\s*?\"\\/,`<>|:~!§$%&^°]", JATOS_DIR)
    (component,) = study["data"]["componentList"]
    assert (assets / JATOS_DIR / component["htmlFilePath"]).is_file()
    assert not (assets / JATOS_DIR / "server.py").exists()
    server, port = _serve([sys.executable, "-m", "http.server", "0", "--bind", "127.0.0.1", "--directory",
                           str(assets / JATOS_DIR)])
    try:
        page = browser.new_page()
        page.route("**/jatos.js", lambda route: route.fulfill(body=STAND_IN, content_type="text/javascript"))
        pid = "5f1a2b3c4d"
        pages = take_part(page, f"http://127.0.0.1:{port}/index.html?paradigm=lipreading&PROLIFIC_PID={pid}"
                                f"&STUDY_ID=st1&SESSION_ID=se2", "lipreading")
        assert pages[-1] == "completion" and page.inner_text("#code") == "C0DE42"
        calls = page.evaluate("window.__jatos")
    finally:
        server.terminate()
        server.wait(10)
    assert [c[0] for c in calls] == ["onLoad", "submitResultData", "endStudy"]
    assert calls[2][1:] == [True, "completed", False]
    rows = list(csv.DictReader(io.StringIO(calls[1][1])))
    fnv = 0x811c9dc5
    for c in pid:
        fnv = ((fnv ^ ord(c)) * 0x01000193) % 2 ** 32
    assert {r["subject"] for r in rows} == {str(fnv % 2)}                # the trial list chosen from the id
    assert {(r["participant"], r["study"], r["session"]) for r in rows} == {(pid, "st1", "se2")}
    answers = [r for r in rows if r["task"] == "response"]
    assert len(answers) == 2 and all(json.loads(r["response"]) == {"words": TYPED_ANSWER} for r in answers)
