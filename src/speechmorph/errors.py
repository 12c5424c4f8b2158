"""Errors raised on bad input: each names the file and the reason."""

from __future__ import annotations

from pathlib import Path


class InputError(Exception):
    """Bad input data: ``str(err)`` reads ``<path>: <reason>``.

    Attributes
    ----------
    path : str
        The file or folder at fault.
    reason : str
        What is wrong with it, in words a user can act on.
    """

    def __init__(self, path: str | Path, reason: str):
        self.path = str(path)
        self.reason = reason
        super().__init__(f"{self.path}: {reason}")


class ParamsError(Exception):
    """An invalid value in params.yaml (or an overlay); names the key."""
