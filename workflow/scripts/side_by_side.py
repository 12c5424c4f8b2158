"""Rule side_by_side: a held-out utterance real | thesis-exact | default, with its audio."""

from speechmorph.artifacts import IngestedUtterance
from speechmorph.logs import start_job
from speechmorph.render.renderer import audio_of
from speechmorph.report.side_by_side import side_by_side

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
real = IngestedUtterance(sm.input.utterance)
n = side_by_side([("real", real.frames), ("thesis-exact", sm.input.thesis), ("default", sm.input.default)],
                 out=sm.output.video, fps=sm.params.fps, audio=audio_of(real.path))
log.info("%s: %d frames side by side", sm.wildcards.uid, n)
