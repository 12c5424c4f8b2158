"""Rule plot_mouth_detail: real | thesis-exact | default mouth crops of held-out frames that show teeth."""

from speechmorph.lipsync.stage import clip_paths, load, load_appearance, real_clip_paths
from speechmorph.logs import start_job
from speechmorph.report.mouth_detail import plot_mouth_detail

sm = snakemake  # noqa: F821 (injected by Snakemake)
start_job(sm)
i = sm.input
videos = {"real": real_clip_paths(i.utterances), "thesis-exact": clip_paths(i.thesis), "default": clip_paths(i.default)}
teeth = {uid: m["teeth"] for uid, m in load_appearance(i.appearance).items() if uid in videos["default"]}
plot_mouth_detail(videos, load(i.landmarks), teeth, out=sm.output.figure, corpus_name=sm.params.corpus_name)
