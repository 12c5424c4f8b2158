"""Rule summarize_sweep: the cross-validation table (CSV, Markdown) and the chosen optimum."""

from speechmorph.logs import start_job
from speechmorph.trajectory.stage import summarize_sweep

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
best = summarize_sweep(sm.input.points, sm.input.baseline, table=sm.output.table, markdown=sm.output.markdown,
                       optimum=sm.output.optimum)
log.info("sweep optimum: %s", best)
