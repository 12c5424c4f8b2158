# MMM stages (thesis chapter 6, appendices A-C): the modelled region of every stabilized
# frame, EM-PCA, k-means prototypes, the corpus graph with Dijkstra-concatenated flows,
# analysis (alpha, beta) of every frame, evaluation and the figures 6-1, 6-3, 6-4.

MMM_DIR = f"{RESULTS}/mmm"
SHARDS = list(range(config["analysis"]["shards"]))


# A checkpoint: the held-out set of the later stages is the region's (heldout_ids in common.smk),
# which leaves out every utterance skipped at ingest, alignment or stabilization.
checkpoint extract_region:
    input:
        stable=expand(StabilizedUtterance.pattern(RESULTS), uid=UTTERANCES),
        aligned=expand(Alignment.pattern(RESULTS), uid=UTTERANCES),
        limits=corpus_limits,
        masks=rules.derive_masks.output.masks,
        crop=rules.choose_crop.output.crop,
        # a training subset keeps the reference frame's utterance (its frame is the first prototype)
        reference=[rules.choose_reference.output.reference] if config["mmm"]["training_utterances"] else [],
    output:
        region=directory(Region.pattern(RESULTS)),
    log:
        f"{RESULTS}/logs/mmm/extract_region.log",
    benchmark:
        benchmark_of("extract_region")
    conda:
        ENV
    threads: 1
    resources:
        mem_mb=1000,
    params:
        mmm=canonical(config["mmm"]),
        ids=UTTERANCES,
        seed=config["seed"],
        # a training subset also keeps the given background of the from-audio renders (its session)
        background=config["render"]["background"] if config["mmm"]["training_utterances"] else None,
        code=code_digest("extract_region.py"),
    script:
        "../scripts/extract_region.py"


# priority 10 (here and in trajectory.smk): the jobs on the run's critical path start before
# those that can wait (the real clips' encodings, the texture bank, the figures).
rule fit_pca:
    input:
        region=rules.extract_region.output.region,
    output:
        pca=directory(Pca.pattern(RESULTS)),
        timing=timing_of("fit_pca"),
    log:
        f"{RESULTS}/logs/mmm/fit_pca.log",
    benchmark:
        benchmark_of("fit_pca")
    priority: 10
    conda:
        ENV
    threads: 1
    resources:
        mem_mb=1200,
    params:
        pca=canonical(config["pca"]),
        seed=config["seed"],
        code=code_digest("fit_pca.py"),
    script:
        "../scripts/fit_pca.py"


rule choose_prototypes:
    input:
        region=rules.extract_region.output.region,
        pca=rules.fit_pca.output.pca,
        reference=rules.choose_reference.output.reference,
    output:
        prototypes=directory(Prototypes.pattern(RESULTS)),
    log:
        f"{RESULTS}/logs/mmm/choose_prototypes.log",
    benchmark:
        benchmark_of("choose_prototypes")
    priority: 10
    conda:
        ENV
    params:
        prototype_count=config["prototypes"]["count"],
        seed=config["seed"],
        code=code_digest("choose_prototypes.py"),
    script:
        "../scripts/choose_prototypes.py"


rule compute_flows:
    input:
        region=rules.extract_region.output.region,
        pca=rules.fit_pca.output.pca,
        prototypes=rules.choose_prototypes.output.prototypes,
    output:
        flows=directory(Flows.pattern(RESULTS)),
        correspondences=temp(Correspondences.pattern(RESULTS)),
        timing=timing_of("compute_flows"),
    log:
        f"{RESULTS}/logs/mmm/compute_flows.log",
    benchmark:
        benchmark_of("compute_flows")
    priority: 10
    conda:
        ENV
    threads: 2  # edge flows in two threads (speechmorph/parallel.py)
    resources:
        mem_mb=2500,
    params:
        flows=canonical(config["flows"]),
        code=code_digest("compute_flows.py"),
    script:
        "../scripts/compute_flows.py"


rule analyze_shard:
    input:
        region=rules.extract_region.output.region,
        flows=rules.compute_flows.output.flows,
        correspondences=rules.compute_flows.output.correspondences,
    output:
        shard=temp(f"{MMM_DIR}/analysis_shards/{{shard}}.npz"),
    log:
        f"{RESULTS}/logs/mmm/analyze_shard_{{shard}}.log",
    benchmark:
        benchmark_of("analyze_shard", "shard")
    wildcard_constraints:
        shard=r"\d+",
    conda:
        ENV
    threads: 1
    resources:
        mem_mb=1000,
    params:
        shards=config["analysis"]["shards"],
        solver=config["analysis"]["beta_solver"],
        candidates=config["analysis"]["candidates"],
        code=code_digest("analyze_shard.py"),
    script:
        "../scripts/analyze_shard.py"


rule merge_analysis:
    input:
        shards=expand(rules.analyze_shard.output.shard, shard=SHARDS),
        region=rules.extract_region.output.region,
    output:
        analysis=directory(Analysis.pattern(RESULTS)),
        timing=timing_of("merge_analysis"),
    log:
        f"{RESULTS}/logs/mmm/merge_analysis.log",
    conda:
        ENV
    params:
        code=code_digest("merge_analysis.py"),
    script:
        "../scripts/merge_analysis.py"


rule evaluate_mmm:
    input:
        **({"correspondences": rules.compute_flows.output.correspondences} if truth_files() else {}),
        region=rules.extract_region.output.region,
        pca=rules.fit_pca.output.pca,
        prototypes=rules.choose_prototypes.output.prototypes,
        flows=rules.compute_flows.output.flows,
        analysis=rules.merge_analysis.output.analysis,
        reference=rules.choose_reference.output.reference,
        # measured against the true flows only: without a truth the evaluation leaves them alone
        truth=truth_files(),
    output:
        metrics=f"{RESULTS}/metrics/mmm.json",
        table=f"{MMM_DIR}/evaluation/reconstruction.csv",
        markdown=f"{MMM_DIR}/evaluation/reconstruction.md",
        examples=f"{MMM_DIR}/evaluation/examples.npz",
        timing=timing_of("evaluate_mmm"),
    log:
        f"{RESULTS}/logs/mmm/evaluate_mmm.log",
    benchmark:
        benchmark_of("evaluate_mmm")
    conda:
        ENV
    threads: 1
    resources:
        mem_mb=1200,
    params:
        analysis=pick(config["analysis"], "evaluate_every", "solver_check_frames"),
        flow_backend=config["flows"]["flow_backend"],
        top_k=config["synthesis"]["top_k_beta"],
        code=code_digest("evaluate_mmm.py"),
    script:
        "../scripts/evaluate_mmm.py"


rule plot_mmm_figures:
    input:
        flows=rules.compute_flows.output.flows,
        prototypes=rules.choose_prototypes.output.prototypes,
        examples=rules.evaluate_mmm.output.examples,
        metrics=rules.evaluate_mmm.output.metrics,
    output:
        prototypes=report(
            f"{RESULTS}/report/figure_6-1_prototypes.png", caption="../report/figure_6-1.rst", category="MMM"
        ),
        reconstructions=report(
            f"{RESULTS}/report/figure_6-3_reconstructions.png", caption="../report/figure_6-3.rst", category="MMM"
        ),
        parameters=report(
            f"{RESULTS}/report/figure_6-4_parameters.png", caption="../report/figure_6-4.rst", category="MMM"
        ),
    log:
        f"{RESULTS}/logs/report/plot_mmm_figures.log",
    conda:
        ENV
    params:
        corpus_name=CORPUS["name"],
        code=code_digest("plot_mmm_figures.py"),
    script:
        "../scripts/plot_mmm_figures.py"


rule mmm:
    input:
        rules.evaluate_mmm.output,
        rules.plot_mmm_figures.output,


dvc_stage(
    "mmm",
    rules=[
        "extract_region",
        "fit_pca",
        "choose_prototypes",
        "compute_flows",
        "analyze_shard",
        "merge_analysis",
        "evaluate_mmm",
        "plot_mmm_figures",
    ],
    params=["seed", "mmm", "pca", "prototypes", "flows", "analysis", "synthesis"],
    after=["stabilize", "masks"],
)
