"""Sample size and power of the chapter 10 analyses (two-sided t-tests over subjects).

Table 10.1 tests the subjects' % correct against 50 % with a one-sample t-test; the intelligibility
table compares real with synthetic word accuracy with a paired t-test, i.e. a one-sample t-test of
the per-subject differences. Both have the power of a one-sample t-test with standardised effect
d = (true mean - null) / sd over subjects: P(|T| > t_{1-α/2, n-1}) with T noncentral t, df n - 1,
noncentrality d √n.

Planning assumes subjects differ only by their trials' binomial noise: a subject's % correct over T
trials at accuracy p has sd √(p(1-p)/T), and the difference of two word accuracies over W words
each at p = 0.5 (the largest variance) has sd √(2 · 0.25 / W). Real subjects differ more, so these
numbers are lower bounds; the achieved power of a real run uses its own sd over subjects.
"""

from __future__ import annotations

import math

from scipy import stats


def t_test_power(d: float, n: int, alpha: float = 0.05) -> float:
    """Power of a two-sided one-sample t-test at level ``alpha`` with ``n`` subjects and effect ``d``."""
    if n < 2:
        return float("nan")
    crit = stats.t.ppf(1 - alpha / 2, n - 1)
    nc = d * math.sqrt(n)
    return float(stats.nct.sf(crit, n - 1, nc) + stats.nct.cdf(-crit, n - 1, nc))


def subjects_needed(d: float, power: float = 0.8, alpha: float = 0.05, most: int = 100_000) -> int | None:
    """The fewest subjects (≥ 2) whose t-test reaches ``power`` for effect ``d``; None beyond ``most``."""
    if d == 0:
        return None
    n = 2
    while t_test_power(d, n, alpha) < power:
        n = n + 1 if n < 64 else int(n * 1.1)
        if n > most:
            return None
    while n > 2 and t_test_power(d, n - 1, alpha) >= power:    # back from a coarse step
        n -= 1
    return n


def accuracy_effect(accuracy: float, trials: int) -> float:
    """d of a true accuracy against 50 % when subjects differ only by binomial noise over ``trials``."""
    return (accuracy - 0.5) / math.sqrt(accuracy * (1 - accuracy) / trials)


def difference_effect(difference: float, words: int) -> float:
    """d of a word-accuracy difference (a share, e.g. 0.15) between two conditions of ``words``
    words each, binomial noise at p = 0.5."""
    return difference / math.sqrt(2 * 0.25 / words)


def plan(*, effect: float, power: float, alpha: float) -> dict:
    """The subjects needed for ``effect`` (d) at ``power`` and ``alpha``."""
    return {"effect_size_d": round(effect, 4), "power": power, "alpha": alpha,
            "subjects_needed": subjects_needed(effect, power, alpha)}


def achieved(*, shift: float, sd: float | None, n: int, alpha: float) -> float | None:
    """The power a run of ``n`` subjects with sd ``sd`` over subjects had to detect ``shift``
    (the planned effect, in the units of sd)."""
    if sd is None or not sd > 0 or n < 2:
        return None
    return round(t_test_power(shift / sd, n, alpha), 4)
