# Render stage (thesis chapter 8): the camera-noise model; held-out utterances
# re-synthesised from their own alignment onto their own real frames (the error table),
# with figures 8-1 and 8-2; and new utterances rendered onto the background sequence:
#   snakemake results/<corpus>/render/utterances/<id>.mp4     any corpus utterance's alignment
#   snakemake render   (with render.inputs: a folder of <name>.TextGrid, or <name>.wav + <name>.txt)

RENDER = config["render"]
RENDER_DIR = f"{RESULTS}/render"
RENDER_CODE = [*SHARED_CODE, "src/speechmorph/render", "src/speechmorph/mmm", "src/speechmorph/trajectory",
               "src/speechmorph/report/render_figures.py"]
RENDERED = sorted(holdout_ids(UTTERANCES, config["mmm"]["holdout_every"]))[: RENDER["heldout_utterances"]]
_HELD = holdout_ids(UTTERANCES, config["mmm"]["holdout_every"])
BACKGROUND = RENDER["background"] or next((u for u in sorted(UTTERANCES) if u not in _HELD), UTTERANCES[0])
if BACKGROUND not in UTTERANCES:
    raise WorkflowError(f"params: render.background: {BACKGROUND} is not an utterance of the corpus")
try:
    NOVEL = input_names(RENDER["inputs"])
except FileNotFoundError as err:
    raise WorkflowError(f"params: {err}")


rule fit_noise:
    input:
        region=rules.extract_region.output.region,
        flows=rules.compute_flows.output.flows,
        analysis=rules.merge_analysis.output.analysis,
    output:
        noise=f"{RENDER_DIR}/noise.npz",
        figure=report(f"{RESULTS}/report/figure_8-1_noise.png", caption="../report/figure_8-1.rst",
                      category="Rendering"),
    params:
        noise_images=RENDER["noise_images"],
        top_k=config["synthesis"]["top_k_beta"],
        seed=config["seed"],
        corpus_name=CORPUS["name"],
        code=code_digest("fit_noise.py"),
    log:
        f"{RESULTS}/logs/render/fit_noise.log",
    conda:
        ENV
    script:
        "../scripts/fit_noise.py"


rule render_heldout:
    input:
        utterance=rules.ingest_utterance.output.utterance,
        motion=rules.estimate_head_motion.output.motion,
        aligned=rules.align_utterance.output.aligned,
        region=rules.extract_region.output.region,
        flows=rules.compute_flows.output.flows,
        models=rules.train_trajectory_models.output.models,
        noise=rules.fit_noise.output.noise,
    output:
        video=f"{RENDER_DIR}/heldout/{{uid}}.mp4",
        comparison=f"{RENDER_DIR}/heldout/{{uid}}.npz",
    params:
        top_k=config["synthesis"]["top_k_beta"],
        seed=config["seed"],
        code=code_digest("render_heldout.py"),
    log:
        f"{RESULTS}/logs/render/heldout/{{uid}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/render/heldout/{{uid}}.tsv"
    conda:
        ENV
    script:
        "../scripts/render_heldout.py"


rule evaluate_renders:
    input:
        comparisons=expand(rules.render_heldout.output.comparison, uid=RENDERED),
        videos=expand(rules.render_heldout.output.video, uid=RENDERED),
        region=rules.extract_region.output.region,
    output:
        metrics=f"{RESULTS}/metrics/render.json",
        table=f"{RENDER_DIR}/heldout_table.md",
        frames=report(f"{RESULTS}/report/render_heldout_frames.png", caption="../report/render_heldout.rst",
                      category="Rendering"),
        compositing=report(f"{RESULTS}/report/figure_8-2_compositing.png", caption="../report/figure_8-2.rst",
                           category="Rendering"),
    params:
        corpus_name=CORPUS["name"],
        utterance_dirs=f"{RESULTS}/corpus/utterances",
        code=code_digest("evaluate_renders.py"),
    log:
        f"{RESULTS}/logs/render/evaluate_renders.log",
    conda:
        ENV
    script:
        "../scripts/evaluate_renders.py"


RENDER_COMMON = dict(
    background=expand(rules.ingest_utterance.output.utterance, uid=BACKGROUND),
    background_motion=expand(rules.estimate_head_motion.output.motion, uid=BACKGROUND),
    region=rules.extract_region.output.region,
    flows=rules.compute_flows.output.flows,
    models=rules.train_trajectory_models.output.models,
    noise=rules.fit_noise.output.noise,
)


rule render_utterance:
    input:
        **RENDER_COMMON,
        utterance=rules.ingest_utterance.output.utterance,
        aligned=rules.align_utterance.output.aligned,
    output:
        video=f"{RENDER_DIR}/utterances/{{uid}}.mp4",
    params:
        top_k=config["synthesis"]["top_k_beta"],
        seed=config["seed"],
        fps=CORPUS["fps"],
        code=code_digest("render_new.py"),
    log:
        f"{RESULTS}/logs/render/utterances/{{uid}}.log",
    conda:
        ENV
    script:
        "../scripts/render_new.py"


rule render_novel:
    input:
        **RENDER_COMMON,
        sources=lambda wc: sorted(str(p) for p in Path(RENDER["inputs"]).glob(f"{wc.name}.*")),
    output:
        video=f"{RENDER_DIR}/novel/{{name}}.mp4",
    params:
        top_k=config["synthesis"]["top_k_beta"],
        seed=config["seed"],
        fps=CORPUS["fps"],
        inputs=RENDER["inputs"],
        dictionary_extra=config["align"]["dictionary_extra"],
        code=code_digest("render_new.py"),
    log:
        f"{RESULTS}/logs/render/novel/{{name}}.log",
    conda:
        ENV
    script:
        "../scripts/render_new.py"


rule render:
    input:
        rules.evaluate_renders.output,
        expand(rules.render_novel.output.video, name=NOVEL),


dvc_stage(
    "render",
    # render_utterance and render_novel are on-request targets: their videos are not stage outputs
    rules=["fit_noise", "render_heldout", "evaluate_renders"],
    params=["seed", "render", "synthesis"],
    code=RENDER_CODE,
    after=["mmm", "trajectory", "stabilize"],
)
