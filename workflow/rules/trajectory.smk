# Trajectory stage (thesis chapter 7): per-phone Gaussians of the analysed alpha and beta,
# the regularised synthesis 7.6, gradient-descent training, a cross-validated
# lambda x smoothness-order sweep (one job per order, every lambda) with baselines, the final models
# and figures 7-1, 7-2.

TRAJ = config["trajectory"]
TRAJ_DIR = f"{RESULTS}/trajectory"
SWEEP_POINT = f"{TRAJ_DIR}/sweep/lambda_{{lam}}_order_{{order}}.json"
SWEEP_LAMBDAS = [f"{v:g}" for v in TRAJ["sweep"]["lambdas"]]
SWEEP_POINTS = expand(SWEEP_POINT, lam=SWEEP_LAMBDAS, order=TRAJ["sweep"]["orders"])

#: The gradient descent's settings (the sweep's points also read the folds; the final models the
#: pinned lambda and order, which the sweep does not).
TRAINING_KEYS = ("iterations", "learning_rate")
#: The default method's articulator settings: everything of articulation but which method renders.
ARTICULATOR = pick(config["articulation"], *(k for k in config["articulation"] if k != "method"))

TRAJ_INPUTS = dict(
    region=rules.extract_region.output.region,
    analysis=rules.merge_analysis.output.analysis,
    aligned=expand(Alignment.pattern(RESULTS), uid=UTTERANCES),
)


# One job per order: its lambdas share the job's start-up, the data read and (articulation.model
# window) the default articulator of each fold, which lambda and order do not change.
rule trajectory_sweep_order:
    input:
        **TRAJ_INPUTS,
        flows=rules.compute_flows.output.flows,
        pca=rules.fit_pca.output.pca,
    output:
        points=expand(SWEEP_POINT, lam=SWEEP_LAMBDAS, allow_missing=True),
        timing=timing_of("trajectory_sweep_order", "order"),
    log:
        f"{RESULTS}/logs/trajectory/sweep_order_{{order}}.log",
    benchmark:
        benchmark_of("trajectory_sweep_order", "order")
    wildcard_constraints:
        order=r"\d+",
    priority: 10
    conda:
        ENV
    threads: 1
    resources:
        mem_mb=800,
    params:
        lambdas=SWEEP_LAMBDAS,
        trajectory=pick(TRAJ, *TRAINING_KEYS, "sweep.folds"),
        articulation=ARTICULATOR,
        seed=config["seed"],
        code=code_digest("trajectory_sweep_order.py"),
    script:
        "../scripts/trajectory_sweep_order.py"


rule trajectory_baselines:
    input:
        **TRAJ_INPUTS,
    output:
        baseline=f"{TRAJ_DIR}/sweep/baselines.json",
    log:
        f"{RESULTS}/logs/trajectory/baselines.log",
    conda:
        ENV
    params:
        trajectory=pick(TRAJ, "sweep.folds"),
        seed=config["seed"],
        code=code_digest("trajectory_baselines.py"),
    script:
        "../scripts/trajectory_baselines.py"


rule summarize_sweep:
    input:
        points=SWEEP_POINTS,
        baseline=rules.trajectory_baselines.output.baseline,
    output:
        table=f"{RESULTS}/metrics/trajectory_sweep.csv",
        markdown=f"{TRAJ_DIR}/sweep_table.md",
        optimum=SweepOptimum.pattern(RESULTS),
    log:
        f"{RESULTS}/logs/trajectory/summarize_sweep.log",
    priority: 10
    conda:
        ENV
    params:
        code=code_digest("summarize_sweep.py"),
    script:
        "../scripts/summarize_sweep.py"


rule train_trajectory_models:
    input:
        **TRAJ_INPUTS,
        flows=rules.compute_flows.output.flows,
        pca=rules.fit_pca.output.pca,
        optimum=rules.summarize_sweep.output.optimum,
        table=rules.summarize_sweep.output.table,
        truth=truth_files(),
    output:
        models=PhoneModels.pattern(RESULTS),
        articulator=Articulator.pattern(RESULTS),
        metrics=f"{RESULTS}/metrics/trajectory.json",
        ablation=f"{TRAJ_DIR}/articulation_table.md",
        examples=f"{TRAJ_DIR}/examples.npz",
        timing=timing_of("train_trajectory_models"),
    log:
        f"{RESULTS}/logs/trajectory/train_trajectory_models.log",
    benchmark:
        benchmark_of("train_trajectory_models")
    priority: 10
    conda:
        ENV
    threads: 1
    resources:
        mem_mb=1000,
    params:
        trajectory=pick(TRAJ, *TRAINING_KEYS, "lambda", "order"),
        articulation=ARTICULATOR,
        code=code_digest("train_trajectory_models.py"),
    script:
        "../scripts/train_trajectory_models.py"


rule plot_trajectory_figures:
    input:
        **TRAJ_INPUTS,
        examples=rules.train_trajectory_models.output.examples,
    output:
        histograms=report(
            f"{RESULTS}/report/figure_7-1_histograms.png", caption="../report/figure_7-1.rst", category="Trajectory"
        ),
        trajectories=report(
            f"{RESULTS}/report/figure_7-2_trajectories.png", caption="../report/figure_7-2.rst", category="Trajectory"
        ),
    log:
        f"{RESULTS}/logs/report/plot_trajectory_figures.log",
    conda:
        ENV
    params:
        corpus_name=CORPUS["name"],
        code=code_digest("plot_trajectory_figures.py"),
    script:
        "../scripts/plot_trajectory_figures.py"


rule trajectory:
    input:
        rules.summarize_sweep.output,
        rules.train_trajectory_models.output,
        rules.plot_trajectory_figures.output,


dvc_stage(
    "trajectory",
    rules=[
        "trajectory_sweep_order",
        "trajectory_baselines",
        "summarize_sweep",
        "train_trajectory_models",
        "plot_trajectory_figures",
    ],
    params=["seed", "trajectory", "articulation"],
    after=["mmm", "align"],
)
