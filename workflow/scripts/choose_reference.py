"""Rule choose_reference: the neutral, closed-mouth frame the corpus is stabilised to."""

import json
from pathlib import Path

from speechmorph.atomic import write_json
from speechmorph.masks.reference import choose_reference, silence_frames
from speechmorph.workflow_tools.logs import log_to

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = log_to(sm.log[0])
candidates = []
for ingest, aligned in zip(map(Path, sm.input.utterances), map(Path, sm.input.aligned)):
    if json.loads((aligned / "record.json").read_text())["status"] == "ok":
        candidates.append((ingest.name, ingest / "frames.mkv", silence_frames(aligned / "frame_phones.tsv")))
uid, frame, _ = choose_reference(candidates)
write_json(sm.output.reference, {"id": uid, "frame": frame, "rule": "silence frame closest to the median silence frame"})
log.info("reference frame: %s frame %d (of %d utterances)", uid, frame, len(candidates))
