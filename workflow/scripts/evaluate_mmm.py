"""Rule evaluate_mmm: held-out reconstruction against baselines, flow error, the beta solver (metrics/mmm.json)."""

from speechmorph.artifacts import SyntheticTruth
from speechmorph.atomic import read_json
from speechmorph.logs import start_job
from speechmorph.mmm import evaluation

sm = snakemake  # noqa: F821 (injected by Snakemake)
start_job(sm)
i, out = sm.input, sm.output
result = evaluation.evaluate_outputs(i.region, i.pca, i.prototypes, i.flows, i.analysis, reference=read_json(i.reference),
                                     truth=SyntheticTruth.among(i.truth), correspondences=i.get("correspondences"),
                                     flow_backend=sm.params.flow_backend, cfg=sm.params.analysis, top_k=sm.params.top_k)
evaluation.save_evaluation(result, table=out.table, markdown_path=out.markdown, examples=out.examples, metrics=out.metrics,
                           timing_out=out.timing)
