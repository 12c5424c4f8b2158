"""Rule evaluate_lipsync: the landmark lip-sync table (render/lipsync_table.md), metrics/lipsync.json
and the figure of real against synthetic lip openings."""

from speechmorph.atomic import write_json, write_text
from speechmorph.lipsync import evaluation, stage
from speechmorph.trajectory.articulator import METHODS
from speechmorph.report.lipsync_figures import plot_openings
from speechmorph.workflow_tools.logs import log_to

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = log_to(sm.log[0])
real, reencoded = stage.load(sm.input.real), stage.load(sm.input.reencoded)
sets = {}
for setting in ("heldout", "from_audio"):
    renders = {m: stage.load(sm.input[f"{setting}_{m}"]) for m in METHODS}
    sets[setting] = {"reencoded": {u: reencoded[u] for u in renders["default"]}, **renders}
rows, summaries = stage.table(real, sets, sm.params.max_lag)
order = ["reencoded", "thesis", "default", "frozen", "shuffled"]
text = ("Lip sync by dlib 68-point landmarks (faces normalised to an inter-ocular distance of 1 by a similarity "
        "on the eyes and nose). heldout: re-synthesis on the utterance's own frames; from_audio: rendered from "
        "its audio + transcript onto the background sequence.\n\n"
        + evaluation.markdown(summaries, order, stage.NOTES))
write_text(sm.output.table, text)
write_json(sm.output.metrics, {"max_lag": sm.params.max_lag, "summary": summaries, "per_utterance": rows})
shown = "from_audio" if sets["from_audio"]["default"] else "heldout"
uids = sorted(sets[shown]["default"])[:4]
plot_openings(real, {"thesis-exact": sets[shown]["thesis"], "default": sets[shown]["default"]}, uids, sm.output.figure,
              f"{sm.params.corpus_name}: inner-lip opening, real and rendered ({shown.replace('_', ' ')})")
log.info("lip sync:\n%s", text)
