"""Rule analyze_turing: Table 10.1 (a simulated chance-level run, or a real experiment's CSVs)
and the objective observer's cross-validated accuracy."""

from speechmorph.logs import start_job
from speechmorph.trajectory import METHODS
from speechmorph.turing.stage import analyze

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
i, o, p = sm.input, sm.output, sm.params
metrics = analyze(i.export, i.comparisons, i.region, i.responses, uids=list(p.uids), methods=METHODS, method=p.method,
                  simulated_subjects=p.turing["simulated_subjects"], seed=p.seed, simulated_out=o.simulated,
                  table_out=o.table, metrics_out=o.metrics, fold_seeds=p.turing["observer_fold_seeds"])
log.info("Table 10.1 (%s); objective observer: %s", metrics["source"], metrics["objective_observer"])
