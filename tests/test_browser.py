"""The exported jsPsych experiment, run end to end in headless Debian chromium with simulated
key presses; the answers it saves are scored by the analysis."""

import re
import shutil
import subprocess
import sys
import time

import numpy as np
import pytest

from speechmorph.render.encode import write_mp4
from speechmorph.turing import analysis
from speechmorph.turing.export import export

from conftest import REPO

CHROMIUM = shutil.which("chromium")
NODE_MODULES = REPO / "node_modules"
KEYS = {"single": "r", "fast": "s", "double": "1"}


def _clip(path, shade):
    frames = [np.full((48, 64, 3), shade + k, np.uint8) for k in range(12)]
    audio = (0.05 * np.sin(np.arange(7680) / 4.0))[None].astype(np.float32)
    write_mp4(path, iter(frames), fps=25, size=(48, 64), audio=audio, audio_rate=16000)


@pytest.fixture
def experiment(tmp_path):
    if CHROMIUM is None:
        pytest.skip("Debian chromium is not installed (make browser installs it, as root)")
    if not (NODE_MODULES / "jspsych").is_dir():
        pytest.skip("jsPsych is not installed (make node_modules)")
    pytest.importorskip("playwright.sync_api")
    clips = {}
    for i, uid in enumerate(("u1", "u2")):
        for kind in ("real", "synthetic"):
            clips[(uid, kind)] = tmp_path / f"{uid}_{kind}.mp4"
            _clip(clips[(uid, kind)], 40 * i + (0 if kind == "real" else 100))
    out = tmp_path / "turing"
    export(clips, NODE_MODULES, subjects=2, seed=7, out_dir=out)
    server = subprocess.Popen([sys.executable, str(out / "experiment" / "server.py"), "0"], stdout=subprocess.PIPE,
                              stderr=subprocess.DEVNULL, text=True)
    line = server.stdout.readline()
    port = int(re.search(r":(\d+)/", line).group(1))
    yield out, port
    server.terminate()
    server.wait(10)


def test_experiment_runs_in_chromium_and_its_answers_are_analysed(experiment):
    from playwright.sync_api import sync_playwright

    out, port = experiment
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, headless=True,
                                    args=["--no-sandbox", "--autoplay-policy=no-user-gesture-required"])
        page = browser.new_page()
        for paradigm, key in KEYS.items():
            page.goto(f"http://127.0.0.1:{port}/index.html?paradigm={paradigm}&subject=1")
            page.click("#start")
            deadline = time.monotonic() + 60
            while not page.query_selector("#done"):
                assert not page.query_selector("#failed"), "the experiment could not save its answers"
                assert time.monotonic() < deadline, f"{paradigm}: the experiment did not finish"
                page.keyboard.press(key)
                page.wait_for_timeout(150)
        browser.close()
    saved = sorted((out.parent / "answers").glob("*.csv"))      # beside the export, outside it
    assert [p.name for p in saved] == ["double_1.csv", "fast_1.csv", "single_1.csv"]
    rows = analysis.read_responses(saved)
    assert {r["paradigm"] for r in rows} == {"single", "fast", "double"}
    assert sum(r["paradigm"] == "double" for r in rows) == 2          # one answer per pair
    table = {r["paradigm"]: r for r in analysis.table(rows, analysis.read_key(out / "answer_key.csv"))}
    assert all(t["subjects"] == 1 for t in table.values())
    # subject 1 always pressed the same key: its % correct is what the answer key implies
    key = analysis.read_key(out / "answer_key.csv")
    for paradigm, t in table.items():
        own = [r for r in rows if r["paradigm"] == paradigm]
        expected = 100 * np.mean([analysis.score_trial(paradigm, stimuli=r["stimuli"].split("|"),
                                                       response=KEYS[paradigm], key=key)
                                  for r in own])
        assert t["percent_correct"] == pytest.approx(expected)
