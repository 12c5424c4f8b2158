"""The intelligibility test of chapter 10: subjects lip-read silent real and synthetic clips.

Responses are scored against the transcript. For GRID's closed grammar (command, colour,
preposition, letter, digit, adverb: six words, each from a small set) the subject picks one word
per slot and a slot is correct when it matches; for any other corpus the subject types the words
and the score is the share of the transcript's words recognised (an edit-distance alignment of the
normalised words; insertions are not counted). Per subject and condition (real, thesis-exact,
synthetic = the default method) the word accuracy is the share of words correct over that
condition's trials; the table gives the mean over subjects, per GRID slot too, and a paired t-test
of each synthetic condition against the real clips over the subjects who saw both.
"""

from __future__ import annotations

import json

import numpy as np
from scipy import stats

from ..words import normalise
from .trials import LIPREADING_KINDS

#: GRID's sentence grammar: "bin blue at f two now" (Cooke et al. 2006); the letter slot has no "w".
GRID_SLOTS = {
    "command": ("bin", "lay", "place", "set"),
    "colour": ("blue", "green", "red", "white"),
    "preposition": ("at", "by", "in", "with"),
    "letter": tuple("abcdefghijklmnopqrstuvxyz"),
    "digit": ("zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine"),
    "adverb": ("again", "now", "please", "soon"),
}
CONDITION_NAMES = {"real": "Real", "thesis": "Thesis-exact", "synthetic": "Default"}


def is_grid(transcript: str) -> bool:
    """Whether ``transcript`` is a sentence of GRID's grammar (six words, each in its slot)."""
    words = normalise(transcript)
    return len(words) == len(GRID_SLOTS) and all(w in options for w, options in zip(words, GRID_SLOTS.values()))


def response_format(transcripts: list[str], setting: str = "auto") -> str:
    """``grid`` (six-slot choices) or ``text`` (typed words): ``setting`` auto picks grid when every
    transcript is a GRID sentence."""
    if setting not in ("auto", "grid", "text"):
        raise ValueError(f"turing.lipreading.response: {setting!r}; expected auto, grid or text")
    if setting == "grid" and not all(map(is_grid, transcripts)):
        bad = next(t for t in transcripts if not is_grid(t))
        raise ValueError(f"turing.lipreading.response: grid, but {bad!r} is not a GRID sentence")
    if setting != "auto":
        return setting
    return "grid" if transcripts and all(map(is_grid, transcripts)) else "text"


def words_recognised(reference: list[str], hypothesis: list[str]) -> int:
    """Words of ``reference`` matched in a minimum edit-distance alignment with ``hypothesis``
    (substitutions, deletions and insertions cost 1): the hits H of word accuracy H / N."""
    n, m = len(reference), len(hypothesis)
    cost = np.zeros((n + 1, m + 1), int)
    hits = np.zeros((n + 1, m + 1), int)
    cost[:, 0], cost[0, :] = np.arange(n + 1), np.arange(m + 1)
    for i in range(1, n + 1):
        for j in range(1, m + 1):
            match = reference[i - 1] == hypothesis[j - 1]
            options = [(cost[i - 1, j - 1] + (not match), -(hits[i - 1, j - 1] + match)),
                       (cost[i - 1, j] + 1, -hits[i - 1, j]), (cost[i, j - 1] + 1, -hits[i, j - 1])]
            c, h = min(options)
            cost[i, j], hits[i, j] = c, -h
    return int(hits[n, m])


def score(response: str, transcript: str, fmt: str) -> dict[str, bool] | tuple[int, int]:
    """One trial's score. ``response`` is the experiment's answer: a JSON object of the form's
    fields ({slot: word} for grid, {"words": text} for text). Grid: {slot: correct}; text: (words
    recognised, words in the transcript)."""
    answer = json.loads(response) if isinstance(response, str) else response
    reference = normalise(transcript)
    if fmt == "grid":
        return {slot: normalise(str(answer.get(slot, ""))) == [word] for slot, word in zip(GRID_SLOTS, reference)}
    return words_recognised(reference, normalise(str(answer.get("words", "")))), len(reference)


def table(rows: list[dict], key: dict, transcripts: dict[str, str], fmt: str) -> dict:
    """The intelligibility table from the lipreading response rows (jsPsych CSV rows with
    ``subject``, ``stimuli``, ``response``; ``participant`` if present): per condition the subjects,
    mean word accuracy (%) and its standard deviation over subjects, per GRID slot too; and for each
    synthetic condition a paired t-test against the real clips."""
    per: dict[str, dict[str, list]] = {}                     # condition -> subject -> [(hits, words, slots)]
    for r in rows:
        clip = key[r["stimuli"]]
        s = score(r["response"], transcripts[clip["utterance"]], fmt)
        hits, words = (sum(s.values()), len(s)) if fmt == "grid" else s
        per.setdefault(clip["kind"], {}).setdefault(_subject(r), []).append((hits, words, s if fmt == "grid" else None))
    accuracy = {kind: {subj: 100 * sum(h for h, _, _ in v) / max(1, sum(w for _, w, _ in v)) for subj, v in subjects.items()}
                for kind, subjects in per.items()}
    conditions = []
    for kind in LIPREADING_KINDS:
        if kind not in per:
            continue
        acc = np.array(list(accuracy[kind].values()))
        row = {"condition": kind, "subjects": len(acc), "trials": sum(map(len, per[kind].values())),
               "word_accuracy": round(float(acc.mean()), 2), "sd": round(float(acc.std(ddof=1)), 2) if len(acc) > 1 else None}
        if fmt == "grid":
            row["slots"] = {slot: round(100 * float(np.mean([t[2][slot] for v in per[kind].values() for t in v])), 2)
                            for slot in GRID_SLOTS}
        conditions.append(row)
    tests = []
    for kind in ("thesis", "synthetic"):
        both = sorted(set(accuracy.get("real", {})) & set(accuracy.get(kind, {})))
        diff = np.array([accuracy["real"][s] - accuracy[kind][s] for s in both])
        t, p = stats.ttest_rel([accuracy["real"][s] for s in both], [accuracy[kind][s] for s in both]) \
            if len(both) > 1 and diff.std() > 0 else (float("nan"),) * 2
        tests.append({"condition": kind, "subjects": len(both), "difference": round(float(diff.mean()), 2) if len(both) else None,
                      "sd_difference": round(float(diff.std(ddof=1)), 2) if len(both) > 1 else None,
                      "t": round(float(t), 3), "p": round(float(p), 4)})
    return {"format": fmt, "conditions": conditions, "paired_tests": tests}


def _subject(row: dict) -> str:
    """A subject of the analysis: the trial list's number and, when given, the recruitment id."""
    return f"{row['subject']}:{row.get('participant') or ''}"


def markdown(result: dict) -> str:
    """The intelligibility table as Markdown (conditions, GRID slots, paired tests)."""
    grid = result["format"] == "grid"
    head = "| Clips | # subjects | # trials | word accuracy | sd |" + ("".join(f" {s} |" for s in GRID_SLOTS) if grid else "")
    lines = [head, "|---|---:|---:|---:|---:|" + ("---:|" * len(GRID_SLOTS) if grid else "")]
    for r in result["conditions"]:
        sd = "" if r["sd"] is None else f"{r['sd']:.1f}"
        slots = "".join(f" {r['slots'][s]:.1f}% |" for s in GRID_SLOTS) if grid else ""
        lines.append(f"| {CONDITION_NAMES[r['condition']]} | {r['subjects']} | {r['trials']} | "
                     f"{r['word_accuracy']:.1f}% | {sd} |{slots}")
    lines += ["", "Paired t-test over subjects, real minus synthetic word accuracy (percentage points):", "",
              "| Against real | # subjects | difference | t | p |", "|---|---:|---:|---:|---:|"]
    for t in result["paired_tests"]:
        diff = "" if t["difference"] is None else f"{t['difference']:.1f}"
        lines.append(f"| {CONDITION_NAMES[t['condition']]} | {t['subjects']} | {diff} | {t['t']:.3f} | {t['p']:.3f} |")
    return "\n".join(lines) + "\n"
