"""A participant's way through the exported experiment in a browser (Playwright), page by page:
what the browser test does, and how the screenshots of each page are made.

    python -m speechmorph.turing.walkthrough results/<corpus>/turing/export docs/experiment [--completion-code CODE]

serves the export with its ``server.py`` (answers into a temporary folder), takes part once in each
paradigm in headless chromium, and saves the screenshots of :data:`SHOWN` (``<paradigm>_<page>.png``);
``--completion-code`` shows the last page as it looks with a code (e.g. Prolific's), whatever the
export's ``config.json`` says.
Needs Debian's chromium and the Playwright client (``make browser``).
"""

from __future__ import annotations

import json
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

#: The pages worth a screenshot: those every paradigm shares once, and each paradigm's own.
SHOWN = ("single_consent", "single_media_check", "single_media_check_question", "single_instructions",
         "single_practice", "single_attention", "single_completion", "double_trial", "lipreading_media_check_question",
         "lipreading_trial", "lipreading_lipreading_answer")
#: The key a walker presses in the clip trials of each paradigm.
KEYS = {"single": "r", "fast": "s", "double": "1"}
#: What the walker picks in GRID's six slots (the first word of each).
GRID_ANSWER = {"command": "bin", "colour": "blue", "preposition": "at", "letter": "a", "digit": "zero", "adverb": "again"}
TYPED_ANSWER = "bin blue"
#: The buttons of a page of choices (not a form's submit button).
BUTTONS = "#jspsych-html-button-response-btngroup .jspsych-btn"
#: Presses a key (keydown and keyup on jsPsych's root element, the body) if a clip is on the page.
PRESS_DURING_CLIP = """key => {
  if (!document.querySelector("video")) return false;
  for (const type of ["keydown", "keyup"]) document.body.dispatchEvent(new KeyboardEvent(type, {key, bubbles: true}));
  return true;
}"""
ATTENTION = re.compile(r"Attention check: press the (\w) key now")
#: Notes in the page itself that the media check's clip was shown: a short clip can end between
#: two looks of the walker's loop on a busy machine.
MEDIA_CHECK_SEEN = """() => {
  if (window.__mediaCheckObserver) return;
  window.__mediaCheckObserver = new MutationObserver(() => {
    if (document.querySelector("video") && document.body.innerText.includes("A test of your video"))
      window.__mediaCheckShown = true;
  });
  window.__mediaCheckObserver.observe(document.documentElement, {childList: true, subtree: true});
}"""


def take_part(page, url: str, paradigm: str, *, shots: Path | None = None, timeout_s: float = 120) -> list[str]:
    """Go through the experiment at ``url`` as a participant who consents, answers the media check
    right, presses :data:`KEYS` (or picks :data:`GRID_ANSWER` / types :data:`TYPED_ANSWER`) and
    passes every attention check; returns the kinds of page seen, in order (a screenshot of the
    first of each kind in ``shots``)."""
    page.goto(url)
    page.evaluate(MEDIA_CHECK_SEEN)
    config = json.loads(page.evaluate("fetch('config.json').then(r => r.text())"))
    seen: list[str] = []
    phase = "trial"                                     # clips before the practice's end page are practice

    def saw(kind: str) -> None:
        if not seen or seen[-1] != kind:
            seen.append(kind)
            if shots is not None and not (shots / f"{paradigm}_{kind}.png").exists():
                page.screenshot(path=str(shots / f"{paradigm}_{kind}.png"))

    deadline = time.monotonic() + timeout_s
    while True:
        if time.monotonic() > deadline:
            raise TimeoutError(f"{paradigm}: the experiment did not finish; pages seen: {seen}")
        if page.query_selector("#failed"):
            raise RuntimeError(f"{paradigm}: {page.inner_text('#failed')}")
        if page.query_selector("#done"):
            saw("completion")
            return seen
        text = page.inner_text("body")
        check = ATTENTION.search(text)
        if check:
            saw("attention")
            page.keyboard.press(check.group(1).lower())
        elif page.query_selector("#consent"):
            saw("consent")
            page.check("#consent")
            page.click("#jspsych-survey-html-form-next")
        elif page.query_selector("form select"):
            saw("lipreading_answer")
            for slot, word in GRID_ANSWER.items():
                page.select_option(f"select[name={slot}]", word)
            page.click("#jspsych-survey-html-form-next")
        elif page.query_selector("input[name=words]"):
            saw("lipreading_answer")
            page.fill("input[name=words]", TYPED_ANSWER)
            page.click("#jspsych-survey-html-form-next")
        elif page.query_selector(BUTTONS):
            buttons = page.query_selector_all(BUTTONS)
            labels = [b.inner_text().strip() for b in buttons]
            if config["media_check"]["answer"] in labels or any(label.startswith("Yes, I saw") for label in labels):
                if page.evaluate("window.__mediaCheckShown === true"):
                    saw("media_check")                  # shown, if it ended before the loop looked
                saw("media_check_question")
                want = config["media_check"]["answer"] if paradigm != "lipreading" else labels[0]
                buttons[labels.index(want)].click()
            else:
                if "That was the practice" in page.inner_text("body"):    # this page's text, not the last one's
                    saw("practice_end")
                    phase = "trial"
                else:
                    saw("instructions")
                    phase = "practice" if "practice" in " ".join(labels).lower() else "trial"
                buttons[0].click()
        elif page.query_selector("video"):
            saw("media_check" if "A test of your video" in text else phase)
            if paradigm in KEYS:        # pressed in the page only while a clip shows (a fast clip ends by itself)
                page.evaluate(PRESS_DURING_CLIP, KEYS[paradigm])
        page.wait_for_timeout(100)


def main(argv=None) -> int:
    from playwright.sync_api import sync_playwright

    import argparse

    ap = argparse.ArgumentParser(description="Screenshots of the exported experiment's pages.")
    ap.add_argument("export", type=Path, help="results/<corpus>/turing/export")
    ap.add_argument("out", type=Path, help="folder of the screenshots")
    ap.add_argument("--completion-code", help="the completion code the last page shows")
    args = ap.parse_args(argv)
    export, out = args.export, args.out
    out.mkdir(parents=True, exist_ok=True)
    config = json.loads((export / "experiment" / "config.json").read_text())
    if args.completion_code:
        config["completion_code"] = args.completion_code
    chromium = shutil.which("chromium")
    if chromium is None:
        raise SystemExit("Debian chromium is not installed (make browser installs it, as root)")
    with tempfile.TemporaryDirectory() as answers, tempfile.TemporaryDirectory() as shots:
        server = subprocess.Popen([sys.executable, str(export / "experiment" / "server.py"), "0", "--data", answers],
                                  stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
        try:
            port = int(re.search(r":(\d+)/", server.stdout.readline()).group(1))
            with sync_playwright() as p:
                browser = p.chromium.launch(executable_path=chromium, headless=True,
                                            args=["--no-sandbox", "--autoplay-policy=no-user-gesture-required"])
                page = browser.new_page(viewport={"width": 900, "height": 640})
                page.route("**/config.json", lambda route: route.fulfill(body=json.dumps(config),
                                                                         content_type="application/json"))
                for paradigm in ("single", "fast", "double", "lipreading"):
                    pages = take_part(page, f"http://127.0.0.1:{port}/index.html?paradigm={paradigm}&subject=0",
                                      paradigm, shots=Path(shots), timeout_s=900)
                    print(f"{paradigm}: {' -> '.join(pages)}")
                for name in SHOWN:             # a corpus without practice utterances has no practice page
                    if (Path(shots) / f"{name}.png").exists():
                        shutil.copyfile(Path(shots) / f"{name}.png", out / f"{name}.png")
                browser.close()
        finally:
            server.terminate()
            server.wait(10)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
