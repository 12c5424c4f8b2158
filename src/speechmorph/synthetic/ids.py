"""Utterance ids of the synthetic corpus (kept light: the workflow imports it when parsing)."""


def utterance_ids(n: int) -> list[str]:
    """Ids of a synthetic corpus of ``n`` utterances: ``syn0000``, ``syn0001``, ..."""
    return [f"syn{i:04d}" for i in range(n)]


def utterance_index(uid: str) -> int:
    """Inverse of :func:`utterance_ids` for one id."""
    if not (uid.startswith("syn") and uid[3:].isdigit()):
        raise ValueError(f"{uid!r} is not a synthetic utterance id (synNNNN)")
    return int(uid[3:])
