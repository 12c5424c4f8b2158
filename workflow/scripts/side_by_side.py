"""Rule side_by_side: a held-out utterance real | thesis-exact | default, with its audio."""

from speechmorph.artifacts import IngestedUtterance
from speechmorph.logs import start_job
from speechmorph.render.real_clip import audio_of
from speechmorph.report.side_by_side import side_by_side

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
real = IngestedUtterance(sm.input.utterance)
uid = sm.wildcards.uid
n = side_by_side([("real", real.frames), ("thesis-exact", f"{sm.input.thesis}/{uid}.mp4"),
                  ("default", f"{sm.input.default}/{uid}.mp4")],
                 out=sm.output.video, fps=sm.params.fps, audio=audio_of(real.path))
log.info("%s: %d frames side by side", uid, n)
