"""Rule stabilize_utterance_<shard>: warp, eye paste, crop and region cut of the shard's utterances' frames."""

from speechmorph.artifacts import CorpusMasks
from speechmorph.atomic import read_json
from speechmorph.logs import start_job
from speechmorph.region_box import box_for
from speechmorph.stabilize.stage import each_utterance, stabilize_utterance

sm = snakemake  # noqa: F821 (injected by Snakemake)
start_job(sm)
masks, margin = CorpusMasks(sm.input.masks).arrays(), read_json(sm.input.crop)["margin_px"]
box = box_for(masks, sm.params.region, margin)                  # the MMM region: the stabilized pixels kept
each_utterance(lambda u, m, o: stabilize_utterance(u, m, masks, cfg=sm.params.stabilize, out_dir=o, box=box),
               sm.params.ids, sm.input.utterances, sm.input.motion, sm.output.stable, timing_out=sm.output.timing)
