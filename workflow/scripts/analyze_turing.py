"""Rule analyze_turing: Table 10.1 (a simulated chance-level run, or a real experiment's CSVs) and the
objective observer of each method on the encoded clips of every held-out utterance rendered."""

from speechmorph.logs import start_job
from speechmorph.lipsync.stage import clip_paths
from speechmorph.turing import stage

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
i, p = sm.input, sm.params
rows, source = stage.analyze(i.export, i.responses, uids=list(p.uids), simulated_subjects=p.turing["simulated_subjects"],
                             seed=p.seed, simulated_out=sm.output.simulated, table_out=sm.output.table)
seen = {m: stage.viewed(clip_paths(i[m]), i[f"{m}_landmarks"], i[f"{m}_appearance"]) for m in ("real", *p.methods)}
observed = stage.observers(seen["real"], {m: seen[m] for m in p.methods}, seed=p.seed, fold_seeds=p.fold_seeds)
stage.write_metrics(sm.output.metrics, rows=rows, source=source, observed=observed, method=p.method, utterances=len(p.uids))
