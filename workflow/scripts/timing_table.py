"""Rule timing_table: the chapter-9 timing table of the run (rules' time and memory, per-frame speeds)."""

import json
from pathlib import Path

from speechmorph.atomic import write_text
from speechmorph.report.timing import markdown, rule_costs
from speechmorph.workflow_tools.logs import log_to

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = log_to(sm.log[0])
stab = json.loads(Path(sm.input.stabilize).read_text())["frames_per_second_one_core"]
mmm = json.loads(Path(sm.input.mmm).read_text())
render = json.loads(Path(sm.input.render).read_text())
speeds = {"stabilisation: head tracking": stab["motion"], "stabilisation: warping": stab["warp"],
          "MMM analysis (alpha, one warp per prototype, beta QP)": mmm["analysis"]["frames_per_second_one_core"],
          "concatenated flows": mmm["graph"]["flows_per_second"],
          "rendering (trajectory, synthesis, noise, compositing, encoding)":
              render["render_frames_per_second_one_core"]}
text = markdown(rule_costs(Path(sm.input.stabilize).parents[1]), speeds)          # results/<corpus>
write_text(sm.output.table, f"Timing of the run on {sm.params.corpus_name} (thesis chapter 9)\n\n" + text)
log.info("\n%s", text)
