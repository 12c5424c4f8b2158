"""Rule analyze_turing: Table 10.1 (a simulated chance-level run, or a real experiment's CSVs)
and the objective observer's cross-validated accuracy."""

from pathlib import Path

import numpy as np

from speechmorph.atomic import write_json, write_text
from speechmorph.mmm import region
from speechmorph.turing import analysis
from speechmorph.turing.simulate import simulate
from speechmorph.turing.trials import clip_names
from speechmorph.workflow_tools.logs import log_to

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = log_to(sm.log[0])
cfg = sm.params.turing
export_dir = Path(sm.input.export)
key = analysis.read_key(export_dir / "answer_key.csv")
uids = list(sm.params.uids)
simulated = simulate(uids, clip_names(uids, sm.params.seed), cfg["simulated_subjects"], sm.params.seed,
                     Path(sm.output.simulated))
if cfg["responses"]:
    paths = sorted(Path(cfg["responses"]).glob("*.csv"))
    if not paths:
        raise FileNotFoundError(f"turing.responses: no CSV files in {cfg['responses']}")
    source = f"responses in {cfg['responses']}"
else:
    paths, source = simulated, "simulated subjects answering at chance"
rows = analysis.table(analysis.read_responses(paths), key)
write_text(sm.output.table, f"Table 10.1 ({source})\n\n" + analysis.markdown(rows))

region_dir = Path(sm.input.region)
index = region.read_index(region_dir / "index.tsv")
frames = np.load(region_dir / "frames.npy", mmap_mode="r")
features, labels, groups = [], [], []
for uid, comparison in zip(uids, sm.input.comparisons):
    real = np.asarray(frames[np.flatnonzero(index["utterance"] == uid)], np.float32) / 255
    synthetic = np.load(comparison)["synthetic_regions"].astype(np.float32) / 255
    for clip, label in ((real, 1), (synthetic, 0)):
        features.append(analysis.clip_features(clip))
        labels.append(label)
        groups.append(uid)
observer = (analysis.observer_accuracy(np.array(features), np.array(labels), np.array(groups),
                                       min(5, len(uids)), sm.params.seed) if len(uids) >= 2 else
            {"clips": len(labels), "accuracy": None, "note": "needs at least 2 utterances"})
write_json(sm.output.metrics, {"table_10_1": rows, "source": source, "objective_observer": observer,
                               "utterances": len(uids)})
log.info("Table 10.1 (%s):\n%s\nobjective observer: %s", source, analysis.markdown(rows), observer)
