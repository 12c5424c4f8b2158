"""Rule summarize_sweep: the cross-validation table (CSV, Markdown) and the chosen optimum."""

import csv
import json
from pathlib import Path

from speechmorph.atomic import atomic_file, write_json, write_text
from speechmorph.trajectory import crossval
from speechmorph.workflow_tools.logs import log_to

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = log_to(sm.log[0])
points = [json.loads(Path(p).read_text()) for p in sm.input.points]
baseline = json.loads(Path(sm.input.baseline).read_text())
rows = crossval.table(points, baseline)
best = crossval.optimum(rows)
with atomic_file(sm.output.table) as tmp:
    with open(tmp, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]), lineterminator="\n")
        w.writeheader()
        w.writerows(rows)
write_text(sm.output.markdown, crossval.markdown(rows, best))
write_json(sm.output.optimum, best | {"folds": len(points[0]["folds"]), "utterances": points[0]["utterances"]})
log.info("sweep:\n%s", crossval.markdown(rows, best))
