"""Rule side_by_side: a held-out utterance real | thesis-exact | default, with its audio."""

from pathlib import Path

from speechmorph.render.stage import audio_of
from speechmorph.report.side_by_side import side_by_side
from speechmorph.workflow_tools.logs import log_to

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = log_to(sm.log[0])
ingest = Path(sm.input.utterance)
n = side_by_side([("real", ingest / "frames.mkv"), ("thesis-exact", Path(sm.input.thesis)),
                  ("default", Path(sm.input.default))], Path(sm.output.video), sm.params.fps, audio_of(ingest))
log.info("%s: %d frames side by side", sm.wildcards.uid, n)
