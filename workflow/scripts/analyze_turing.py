"""Rule analyze_turing: Table 10.1 (a simulated chance-level run, or a real experiment's CSVs)
and the objective observer's cross-validated accuracy."""

from pathlib import Path

import numpy as np

from speechmorph.atomic import write_json, write_text
from speechmorph.mmm import region
from speechmorph.trajectory.articulator import METHODS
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
mouth = np.load(region_dir / "masks.npz")["mouth"]
real = {uid: np.asarray(frames[np.flatnonzero(index["utterance"] == uid)], np.float32) / 255 for uid in uids}
observers = {}
for method in METHODS:
    synthetic = {uid: np.load(p)["synthetic_regions"].astype(np.float32) / 255
                 for uid, p in zip(uids, [c for c in sm.input.comparisons if Path(c).parent.name == method])}
    observers[method] = analysis.observe(real, synthetic, mouth, min(5, len(uids)), sm.params.seed)
observer = observers[sm.params.method]
write_json(sm.output.metrics, {"table_10_1": rows, "source": source, "objective_observer": observer,
                               "objective_observer_by_method": observers, "method": sm.params.method,
                               "utterances": len(uids)})
log.info("Table 10.1 (%s):\n%s\nobjective observer: %s", source, analysis.markdown(rows), observer)
