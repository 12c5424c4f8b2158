# Report figures of the corpus stage (the contact sheet); later stages add theirs.


rule plot_contact_sheet:
    input:
        manifest=rules.write_manifest.output.manifest,
        utterances=utterance_dirs,
        truth=truth_files(),
    output:
        figure=report(
            f"{RESULTS}/report/corpus_contact_sheet.png",
            caption="../report/contact_sheet.rst",
            category="Corpus",
        ),
    log:
        f"{RESULTS}/logs/report/plot_contact_sheet.log",
    conda:
        ENV
    params:
        sheet=canonical(config["report"]["contact_sheet"]),
        corpus_name=CORPUS["name"],
        code=code_digest("plot_contact_sheet.py"),
    script:
        "../scripts/plot_contact_sheet.py"


# Every benchmark file of the run: the rules with a ``benchmark:``, for their jobs' wildcard values.
BENCHMARK_FILES = [
    benchmark_of(r)
    for r in (
        "derive_masks",
        "extract_region",
        "fit_pca",
        "choose_prototypes",
        "compute_flows",
        "evaluate_mmm",
        "train_trajectory_models",
        "lipsync_real_landmarks",
    )
]
BENCHMARK_FILES += [f for step in SHARDED_STEPS for f in expand(benchmark_of(step, "shard"), shard=UTTERANCE_SHARDS)]
BENCHMARK_FILES += expand(benchmark_of("analyze_shard", "shard"), shard=SHARDS)
BENCHMARK_FILES += expand(benchmark_of("trajectory_sweep_order", "order"), order=TRAJ["sweep"]["orders"])
BENCHMARK_FILES += expand(benchmark_of("render_from_audio", "method"), method=METHODS)
BENCHMARK_FILES += expand(benchmark_of("lipsync_landmarks", "clips"), clips=list(LIPSYNC_SETS))


# The timing files the table reads (speechmorph.timing): the per-utterance steps' shards and the
# corpus-wide jobs that time their own loops.
TIMING_FILES = [
    timing_of(step, "shard").format(shard=s)
    for step in ("align_utterance", "estimate_head_motion", "stabilize_utterance")
    for s in UTTERANCE_SHARDS
]
TIMING_FILES += [timing_of(r) for r in ("compute_flows", "merge_analysis", "evaluate_renders")]


# Its output lies in timing/, which DVC does not track: every run's times differ.
rule timing_table:
    input:
        timings=TIMING_FILES,
        metrics=[f"{RESULTS}/metrics/{stage}.json" for stage in ("stabilize", "mmm", "render", "trajectory", "turing")],
        benchmarks=BENCHMARK_FILES + expand(benchmark_of("render_heldout", "method"), method=METHODS),
    output:
        table=report(f"{RESULTS}/timing/table_timing.md", caption="../report/table_timing.rst", category="Timing"),
    log:
        f"{RESULTS}/logs/report/timing_table.log",
    conda:
        ENV
    params:
        corpus_name=CORPUS["name"],
        code=code_digest("timing_table.py"),
    script:
        "../scripts/timing_table.py"


# The headline figures of every stage, with ceilings and floors (speechmorph.report.summary);
# `speechmorph check results/<corpus>` compares them with docs/reference/<corpus>.json.
rule summarize_run:
    input:
        metrics=[
            f"{RESULTS}/metrics/{stage}.json"
            for stage in ("corpus", "align", "stabilize", "mmm", "trajectory", "render", "lipsync", "turing")
        ],
    output:
        summary=f"{RESULTS}/metrics/summary.json",
        table=report(f"{RESULTS}/report/summary.md", caption="../report/summary.rst", category="Summary"),
    log:
        f"{RESULTS}/logs/report/summarize_run.log",
    conda:
        ENV
    params:
        corpus_name=CORPUS["name"],
        code=code_digest("summarize_run.py"),
    script:
        "../scripts/summarize_run.py"


rule report:
    input:
        rules.plot_contact_sheet.output,
        rules.timing_table.output,
        rules.summarize_run.output,


dvc_stage(
    "report",
    rules=["plot_contact_sheet", "timing_table", "summarize_run"],
    params=["report"],
    after=["corpus", "stabilize", "mmm", "trajectory", "render", "turing"],
)
