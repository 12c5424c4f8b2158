"""Logging for rule scripts: to the rule's log file, with progress lines for long loops."""

from __future__ import annotations

import logging
import sys
import time


def log_to(path: str | None, level: int = logging.INFO) -> logging.Logger:
    """Send the package's log records (and warnings) to ``path`` (the rule's log); return the root logger."""
    handlers: list[logging.Handler] = [logging.FileHandler(path, mode="w")] if path else [logging.StreamHandler()]
    logging.basicConfig(level=level, handlers=handlers, force=True,
                        format="%(asctime)s %(levelname)s %(name)s: %(message)s")
    logging.captureWarnings(True)
    return logging.getLogger()


class Progress:
    """Log ``done / total`` and the rate at most every ``every_s`` seconds, and at the end."""

    def __init__(self, logger: logging.Logger, what: str, total: int, every_s: float = 10.0):
        self.logger, self.what, self.total, self.every_s = logger, what, total, every_s
        self.start = self.last = time.monotonic()
        self.done = 0

    def step(self, n: int = 1) -> None:
        self.done += n
        now = time.monotonic()
        if now - self.last >= self.every_s or self.done == self.total:
            rate = self.done / max(now - self.start, 1e-9)
            self.logger.info("%s: %d / %d (%.1f/s)", self.what, self.done, self.total, rate)
            self.last = now


def log_failures(logger: logging.Logger) -> None:
    """Make an uncaught exception end up in the log too: a one-line reason (``Type: message``) and
    the traceback, before Python prints it to the terminal as usual."""
    def hook(kind, value, tb):
        logger.error("failed: %s: %s", kind.__name__, value, exc_info=(kind, value, tb))
        sys.__excepthook__(kind, value, tb)

    sys.excepthook = hook


def start_job(job) -> logging.Logger:
    """What every rule script does first: log to the rule's log file (warnings and a failure's
    traceback included) and keep OpenCV single-threaded, so that per-core speeds in the metrics
    mean what they say. A rule with ``threads: n`` runs n worker threads of its own
    (:mod:`speechmorph.parallel`), each calling OpenCV serially.

    ``job``: the ``snakemake`` object Snakemake injects into a rule script.
    """
    import cv2

    from .workflow_tools import param_use

    cv2.setNumThreads(1)
    param_use.record(job)
    logger = log_to(job.log[0] if job.log else None)
    log_failures(logger)
    return logger
