"""Chapter 10's experiments: balanced, reproducible trial lists with attention checks; Table 10.1
statistics and the exclusion rule; lipreading scores; sample sizes; the objective observer."""

import csv
import json

import numpy as np
import pytest

from speechmorph.turing import analysis, lipreading, power, trials

UIDS = [f"u{i:02d}" for i in range(16)]


def test_single_trial_lists_are_balanced_and_reproducible_from_the_seed():
    names = trials.clip_names(trials.clip_keys(UIDS), 5)
    assert len(set(names.values())) == 16 * 5                      # real and synthetic with sound; 3 silent
    a = trials.subject_trials(UIDS, paradigm="single", subject=3, names=names, seed=5)
    assert a == trials.subject_trials(UIDS, paradigm="single", subject=3, names=names, seed=5)
    assert a != trials.subject_trials(UIDS, paradigm="single", subject=4, names=names, seed=5)
    assert sorted(t["utterance"] for t in a) == UIDS                 # every utterance once
    assert sum(t["truth"] == "real" for t in a) == 8                 # half real, half synthetic
    key = {n: k for (u, k, _), n in names.items()}
    assert all(key[t["stimuli"][0]] == t["truth"] for t in a)


def test_double_trials_pair_the_real_and_synthetic_clip_of_one_utterance():
    names = trials.clip_names(trials.clip_keys(UIDS), 5)
    key = {n: (u, k) for (u, k, sound), n in names.items() if sound == "sound"}
    d = trials.subject_trials(UIDS, paradigm="double", subject=0, names=names, seed=5)
    for t in d:
        (u1, k1), (u2, k2) = key[t["stimuli"][0]], key[t["stimuli"][1]]
        assert u1 == u2 == t["utterance"] and {k1, k2} == {"real", "synthetic"}
        assert (k1 == "real") == (t["truth"] == 1)
    firsts = [t["truth"] for s in range(40) for t in trials.subject_trials(UIDS, paradigm="double", subject=s,
                                                                           names=names, seed=5)]
    assert 0.4 < np.mean(np.array(firsts) == 1) < 0.6
    with pytest.raises(ValueError, match="unknown paradigm"):
        trials.subject_trials(UIDS, paradigm="triple", subject=0, names=names, seed=5)


def test_lipreading_shows_silent_clips_in_a_latin_square_of_the_three_conditions():
    names = trials.clip_names(trials.clip_keys(UIDS[:15]), 5)
    key = {n: k for k, n in names.items()}
    seen = {}
    for s in range(3):
        lists = trials.subject_trials(UIDS[:15], paradigm="lipreading", subject=s, names=names, seed=5)
        assert sorted(t["utterance"] for t in lists) == UIDS[:15]
        kinds = [key[t["stimuli"][0]] for t in lists]
        assert all(sound == "silent" and kind == t["truth"] for (_, kind, sound), t in zip(kinds, lists))
        assert sorted(t["truth"] for t in lists) == sorted(["real", "thesis", "synthetic"] * 5)   # 5 of each
        for t in lists:
            seen.setdefault(t["utterance"], set()).add(t["truth"])
    assert all(v == {"real", "thesis", "synthetic"} for v in seen.values())   # three subjects: each condition once


def test_attention_checks_are_placed_by_the_seed_between_trials():
    names = trials.clip_names(trials.clip_keys(UIDS), 5)
    plain = trials.subject_trials(UIDS, paradigm="single", subject=2, names=names, seed=5)
    checked = trials.with_attention_checks(plain, checks=3, paradigm="single", subject=2, seed=5)
    assert checked == trials.with_attention_checks(plain, checks=3, paradigm="single", subject=2, seed=5)
    items = [t for t in checked if "attention" in t]
    assert len(items) == 3 and len({t["attention"] for t in items}) == 3
    assert all(t["attention"] in trials.ATTENTION_KEYS and t["attention"] not in "rs12" for t in items)
    assert [t for t in checked if "attention" not in t] == plain and "attention" not in checked[0]
    assert not any("attention" in a and "attention" in b for a, b in zip(checked, checked[1:]))
    with pytest.raises(ValueError, match="4 attention checks in 3 trials"):
        trials.with_attention_checks(plain[:3], checks=4, paradigm="single", subject=2, seed=5)


def test_the_exclusion_rule_leaves_out_subjects_who_failed_more_checks_than_allowed():
    rows = [{"paradigm": "single", "subject": "0", "task": "attention", "response": "k", "expected": "k"},
            {"paradigm": "single", "subject": "0", "task": "attention", "response": "K", "expected": "k"},
            {"paradigm": "single", "subject": "1", "task": "attention", "response": "b", "expected": "k"},
            {"paradigm": "single", "subject": "1", "task": "attention", "response": "k", "expected": "k"},
            {"paradigm": "single", "subject": "2", "task": "attention", "response": "", "expected": "k"},
            {"paradigm": "single", "subject": "2", "task": "attention", "response": "x", "expected": "f"},
            {"paradigm": "single", "subject": "3", "task": "response", "response": "r", "stimuli": "a.mp4"}]
    assert analysis.attention_failures(rows) == {("single", "0", ""): 0, ("single", "1", ""): 1,
                                                 ("single", "2", ""): 2, ("single", "3", ""): 0}
    assert analysis.excluded(rows, 0) == {("single", "1", ""), ("single", "2", "")}
    assert analysis.excluded(rows, 1) == {("single", "2", "")}


def test_lipreading_scores_grid_slots_and_typed_words():
    assert lipreading.is_grid("bin blue at f two now") and not lipreading.is_grid("bin blue at w two now")
    assert lipreading.response_format(["bin blue at f two now", "set red by a nine soon"]) == "grid"
    assert lipreading.response_format(["bin blue at f two now", "judge"]) == "text"
    with pytest.raises(ValueError, match="'judge' is not a GRID sentence"):
        lipreading.response_format(["judge"], "grid")
    slots = lipreading.score(json.dumps({"command": "bin", "colour": "red", "preposition": "at", "letter": "F",
                                         "digit": "two", "adverb": ""}), "bin blue at f two now", "grid")
    assert slots == {"command": True, "colour": False, "preposition": True, "letter": True, "digit": True, "adverb": False}
    # typed words: hits of an edit-distance alignment; an extra word costs nothing, a missed one counts
    assert lipreading.words_recognised("the cat sat on the mat".split(), "a cat sat on mat".split()) == 4
    assert lipreading.words_recognised("one two three".split(), "three two one".split()) == 1
    assert lipreading.score(json.dumps({"words": "Café, sat!"}), "the cafe sat", "text") == (2, 3)


def test_the_intelligibility_table_matches_a_hand_computed_example():
    key = {"r1": {"utterance": "u1", "kind": "real"}, "t1": {"utterance": "u1", "kind": "thesis"},
           "s1": {"utterance": "u1", "kind": "synthetic"}, "r2": {"utterance": "u2", "kind": "real"},
           "s2": {"utterance": "u2", "kind": "synthetic"}}
    transcripts = {"u1": "one two three four", "u2": "five six"}
    said = {("0", "r1"): "one two three four", ("0", "s2"): "five", ("1", "r2"): "five six",
            ("1", "s1"): "one", ("2", "r1"): "one two", ("2", "s2"): "", ("2", "t1"): "two"}
    rows = [{"paradigm": "lipreading", "subject": s, "stimuli": clip, "response": json.dumps({"words": w})}
            for (s, clip), w in said.items()]
    result = lipreading.table(rows, key, transcripts, "text")
    by = {r["condition"]: r for r in result["conditions"]}
    # per subject: real 100, 100, 50; default 50, 25, 0; thesis (subject 2) 25
    assert by["real"]["word_accuracy"] == pytest.approx(250 / 3, abs=0.01)
    assert by["synthetic"]["word_accuracy"] == 25.0 and by["thesis"]["word_accuracy"] == 25.0
    test = next(t for t in result["paired_tests"] if t["condition"] == "synthetic")
    diff = np.array([50.0, 75.0, 50.0])
    assert test["difference"] == pytest.approx(diff.mean(), abs=0.01)
    assert test["t"] == pytest.approx(diff.mean() / (diff.std(ddof=1) / np.sqrt(3)), abs=1e-3)
    assert next(t for t in result["paired_tests"] if t["condition"] == "thesis")["subjects"] == 1
    assert "| Real | 3 | 3 | 83.3% |" in lipreading.markdown(result)


def test_power_matches_statsmodels_and_a_simulation():
    # statsmodels 0.15.0: TTestPower().power(0.5, 34, 0.05) = 0.8077775, solve_power(0.5, power=0.8) = 33.37,
    # solve_power(0.2, power=0.8) = 198.15, power(1.3, 5, 0.01) = 0.2291319
    assert power.t_test_power(0.5, 34, 0.05) == pytest.approx(0.8077775, abs=1e-6)
    assert power.subjects_needed(0.5, 0.8, 0.05) == 34 and power.subjects_needed(0.2, 0.8, 0.05) == 199
    assert power.t_test_power(1.3, 5, 0.01) == pytest.approx(0.2291319, abs=1e-6)
    # Monte Carlo: subjects at 60 % over 16 binomial trials, 14 subjects, t-test against 50 %
    d = power.accuracy_effect(0.6, 16)
    assert d == pytest.approx(0.1 / np.sqrt(0.24 / 16))
    n = power.subjects_needed(d)
    rng = np.random.default_rng(0)
    from scipy import stats
    scores = rng.binomial(16, 0.6, (4000, n)) / 16
    rejected = np.mean(stats.ttest_1samp(scores, 0.5, axis=1).pvalue < 0.05)
    assert rejected == pytest.approx(power.t_test_power(d, n), abs=0.03)
    assert power.achieved(shift=10.0, sd=None, n=5, alpha=0.05) is None


def test_table_10_1_statistics_match_a_hand_computed_example(tmp_path):
    key = {"a.mp4": {"utterance": "u", "kind": "real"}, "b.mp4": {"utterance": "u", "kind": "synthetic"}}
    # three subjects, four single trials each: 3/4, 2/4, 4/4 correct -> 75%, 50%, 100%
    answers = {0: ["r", "s", "r", "r"], 1: ["s", "s", "r", "r"], 2: ["r", "s", "r", "s"]}
    stimuli = ["a.mp4", "b.mp4", "a.mp4", "b.mp4"]
    rows = [{"paradigm": "single", "subject": str(s), "stimuli": st, "response": r}
            for s, resp in answers.items() for st, r in zip(stimuli, resp)]
    (t,) = analysis.table(rows, key)
    scores = np.array([75.0, 50.0, 100.0])
    mean, sd = scores.mean(), scores.std(ddof=1)
    t_hand = (mean - 50) / (sd / np.sqrt(3))                         # = 25 / (25 / sqrt 3) = sqrt 3
    assert t["subjects"] == 3 and t["percent_correct"] == 75.0
    assert t["t"] == pytest.approx(t_hand, abs=1e-3) == pytest.approx(np.sqrt(3), abs=1e-3)
    assert t["p"] == pytest.approx(0.2254, abs=1e-3)                 # two-sided, 2 degrees of freedom
    path = tmp_path / "single_0.csv"
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=["paradigm", "subject", "stimuli", "response", "rt"])
        w.writeheader()
        w.writerow({"paradigm": "single", "subject": 0, "stimuli": "a.mp4", "response": "r", "rt": 800})
        w.writerow({"paradigm": "single", "subject": 0, "stimuli": "b.mp4", "response": "null", "rt": ""})
    assert len(analysis.read_responses([path])) == 1                 # a missed trial has no answer


def test_objective_observer_separates_clearly_different_clips_and_not_identical_ones():
    rng = np.random.default_rng(0)
    feats, labels, groups = [], [], []
    for i in range(10):
        base = rng.uniform(0.3, 0.7, (20, 16, 16, 3)).astype(np.float32)
        for label, clip in ((1, base), (0, np.clip(base * 0.5 + 0.25, 0, 1))):    # synthetic: lower contrast
            feats.append(analysis.clip_features(clip, np.ones((16, 16), bool)))
            labels.append(label)
            groups.append(f"u{i}")
    sep = analysis.observer_accuracy(np.array(feats), np.array(labels), np.array(groups), folds=5, seed=0)
    assert sep["accuracy"] >= 0.9
    same = analysis.observer_accuracy(np.array([f for f, l in zip(feats, labels) if l == 1] * 2),
                                      np.array([1] * 10 + [0] * 10), np.array(groups[::2] * 2), folds=5, seed=0)
    assert same["accuracy"] <= 0.6


def test_observer_over_fold_seeds_averages_the_accuracies_of_each_fold_assignment():
    rng = np.random.default_rng(1)
    mask = np.ones((12, 12), bool)
    real = {f"u{i}": rng.uniform(0.3, 0.7, (15, 12, 12, 3)).astype(np.float32) for i in range(8)}
    synthetic = {u: np.clip(c * rng.uniform(0.6, 1.0) + 0.1, 0, 1).astype(np.float32) for u, c in real.items()}
    seen = analysis.observe(real, synthetic, mask, folds=4, seed=5, fold_seeds=3)
    feats = np.array([analysis.clip_features(c, mask) for u in sorted(real) for c in (real[u], synthetic[u])])
    labels, groups = np.array([1, 0] * 8), np.repeat(sorted(real), 2)
    each = [analysis.observer_accuracy(feats, labels, groups, folds=4, seed=s)["accuracy"] for s in (5, 6, 7)]
    assert seen["accuracy"] == each[0]
    assert seen["accuracy_over_fold_seeds"] == {"seeds": 3, "mean": round(float(np.mean(each)), 4),
                                                "min": min(each), "max": max(each)}
    assert "accuracy_over_fold_seeds" not in analysis.observe(real, synthetic, mask, folds=4, seed=5)


def _mouth_clip(teeth: bool, blur: bool, seed: int):
    """A clip of 10 frames (60, 80) with lips drawn at known landmarks: a red lip ring, a dark inner
    mouth, white teeth in it when ``teeth``; blurred when ``blur``."""
    import cv2

    from speechmorph.lipsync import appearance

    rng = np.random.default_rng(seed)
    outer, inner = np.linspace(0, 2 * np.pi, 12, endpoint=False), np.linspace(0, 2 * np.pi, 8, endpoint=False)
    frames, marks, looks = [], [], None
    for t in range(10):
        pts = np.zeros((68, 2))
        pts[27:48] = rng.normal([40, 15], 0.3, (21, 2))                   # a still nose and eyes
        pts[36:42], pts[42:48] = [25, 14], [55, 14]
        pts[48:60] = np.c_[40 + 20 * np.cos(outer), 40 + 9 * np.sin(outer)]
        pts[60:68] = np.c_[40 + 12 * np.cos(inner), 40 + (3 + t % 3) * np.sin(inner)]
        image = np.full((60, 80, 3), (200, 160, 130), np.uint8) + rng.integers(0, 12, (60, 80, 3)).astype(np.uint8)
        cv2.fillPoly(image, [np.round(pts[48:60]).astype(np.int32)], (170, 60, 70))
        cv2.fillPoly(image, [np.round(pts[60:68]).astype(np.int32)], (240, 240, 235) if teeth else (40, 10, 15))
        frames.append(cv2.GaussianBlur(image, (5, 5), 1.5) if blur else image)
        marks.append(pts)
    frames, marks = np.stack(frames), np.stack(marks)
    return frames, marks, appearance.clip_measures(list(frames), marks)


def test_viewer_features_see_teeth_and_blur():
    names = analysis.VIEWER_FEATURES
    sharp_teeth = dict(zip(names, analysis.viewer_features(*_mouth_clip(True, False, 0))))
    blurred_dark = dict(zip(names, analysis.viewer_features(*_mouth_clip(False, True, 0))))
    assert sharp_teeth["teeth_frames"] == 1 and blurred_dark["teeth_frames"] == 0
    assert sharp_teeth["teeth_share"] > 0.2 > blurred_dark["teeth_share"]
    assert sharp_teeth["lip_sharpness"] > 3 * blurred_dark["lip_sharpness"]
    assert sharp_teeth["fine_noise"] > blurred_dark["fine_noise"] and sharp_teeth["opening_std"] > 0


def test_the_observer_of_viewer_features_tells_teeth_from_none():
    pairs = {f"u{i}": (analysis.viewer_features(*_mouth_clip(True, False, i)),
                       analysis.viewer_features(*_mouth_clip(False, False, 100 + i))) for i in range(6)}
    seen = analysis.observe_features(pairs, analysis.VIEWER_FEATURES, folds=3, seed=0)
    assert seen["accuracy"] == 1.0 and seen["feature_means"]["real"]["teeth_frames"] == 1
