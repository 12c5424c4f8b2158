# Render stage (thesis chapter 8): the camera-noise model; held-out utterances
# re-synthesised from their own alignment onto their own real frames (the error table),
# with figures 8-1 and 8-2; and new utterances rendered onto the background sequence:
#   snakemake results/<corpus>/render/utterances/<id>.mp4     any corpus utterance's alignment
#   snakemake render   (with render.inputs: a folder of <name>.TextGrid, or <name>.wav + <name>.txt)
# Held-out utterances are rendered by both articulation methods (thesis-exact and the new
# default) so that every table shows both; on-request renders use articulation.method.

import re

RENDER = config["render"]
RENDER_DIR = f"{RESULTS}/render"
METHODS = list(ARTICULATION_METHODS)
METHOD = config["articulation"]["method"]
ARTICULATORS = {
    "thesis": rules.train_trajectory_models.output.models,
    "default": rules.train_trajectory_models.output.articulator,
}

if RENDER["background"] is not None and RENDER["background"] not in UTTERANCES:
    raise WorkflowError(f"params: render.background: {RENDER['background']} is not an utterance of the corpus")
#: render.say: name -> entry (text, optional recording).
SAY = {s["name"]: s for s in RENDER["say"]}
SAY_NAMES = "|".join(re.escape(n) for n in SAY) or "$^"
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
        noise=NoiseModel.pattern(RESULTS),
        figure=report(
            f"{RESULTS}/report/figure_8-1_noise.png", caption="../report/figure_8-1.rst", category="Rendering"
        ),
    log:
        f"{RESULTS}/logs/render/fit_noise.log",
    conda:
        ENV
    threads: 1
    resources:
        mem_mb=1000,
    params:
        noise_images=RENDER["noise_images"],
        noise_clips=RENDER["noise_clips"],
        top_k=config["synthesis"]["top_k_beta"],
        seed=config["seed"],
        corpus_name=CORPUS["name"],
        code=code_digest("fit_noise.py"),
    script:
        "../scripts/fit_noise.py"


# The default method's texture bank (render.synthesis samples): every training frame's region
# resampled once from its camera frame with Lanczos-4.
rule extract_texture_bank:
    input:
        region=rules.extract_region.output.region,
        utterances=utterance_dirs,
        motion=expand(Motion.pattern(RESULTS), uid=UTTERANCES),
        masks=rules.derive_masks.output.masks,
    output:
        bank=directory(TextureBank.pattern(RESULTS)),
    log:
        f"{RESULTS}/logs/render/extract_texture_bank.log",
    benchmark:
        benchmark_of("extract_texture_bank")
    priority: 5  # beside fit_pca, so that it does not hold a core when compute_flows (2 threads) is ready
    conda:
        ENV
    threads: 1
    resources:
        mem_mb=800,
    params:
        code=code_digest("extract_texture_bank.py"),
    script:
        "../scripts/extract_texture_bank.py"


# One job per method renders every held-out utterance of the error table (a job's start-up, its
# imports and models, costs about what one utterance's render does).
rule render_heldout:
    input:
        utterances=lambda wc: expand(IngestedUtterance.pattern(RESULTS), uid=rendered_ids()),
        motion=lambda wc: expand(Motion.pattern(RESULTS), uid=rendered_ids()),
        aligned=lambda wc: expand(Alignment.pattern(RESULTS), uid=rendered_ids()),
        region=rules.extract_region.output.region,
        flows=rules.compute_flows.output.flows,
        articulator=lambda wc: ARTICULATORS[wc.method],
        noise=rules.fit_noise.output.noise,
        analysis=rules.merge_analysis.output.analysis,
        texture=texture_of(None),
    output:
        renders=directory(f"{RENDER_DIR}/heldout/{{method}}"),
        timing=timing_of("render_heldout", "method"),
    log:
        f"{RESULTS}/logs/render/heldout_{{method}}.log",
    benchmark:
        benchmark_of("render_heldout", "method")
    wildcard_constraints:
        method="|".join(METHODS),
    priority: render_priority
    conda:
        ENV
    threads: 1
    resources:
        mem_mb=800,
    params:
        **synthesis_of(None),
        ids=rendered_ids,
        top_k=config["synthesis"]["top_k_beta"],
        seed=config["seed"],
        code=code_digest("render_heldout.py"),
    script:
        "../scripts/render_heldout.py"


rule evaluate_renders:
    input:
        renders=expand(rules.render_heldout.output.renders, method=METHODS),
        timings=expand(rules.render_heldout.output.timing, method=METHODS),
    output:
        metrics=f"{RESULTS}/metrics/render.json",
        table=f"{RENDER_DIR}/heldout_table.md",
        frames=report(
            f"{RESULTS}/report/render_heldout_frames.png", caption="../report/render_heldout.rst", category="Rendering"
        ),
        compositing=report(
            f"{RESULTS}/report/figure_8-2_compositing.png", caption="../report/figure_8-2.rst", category="Rendering"
        ),
        timing=timing_of("evaluate_renders"),
    log:
        f"{RESULTS}/logs/render/evaluate_renders.log",
    conda:
        ENV
    params:
        corpus_name=CORPUS["name"],
        method=METHOD,
        code=code_digest("evaluate_renders.py"),
    script:
        "../scripts/evaluate_renders.py"


checkpoint choose_background:
    input:
        articulator=rules.train_trajectory_models.output.articulator,
    output:
        background=Background.pattern(RESULTS),
    log:
        f"{RESULTS}/logs/render/choose_background.log",
    priority: 10  # one second, and the renders from audio wait for it
    conda:
        ENV
    params:
        background=RENDER["background"],
        code=code_digest("choose_background.py"),
    script:
        "../scripts/choose_background.py"


RENDER_COMMON = dict(
    background=lambda wc: expand(IngestedUtterance.pattern(RESULTS), uid=background_uid()),
    background_motion=lambda wc: expand(Motion.pattern(RESULTS), uid=background_uid()),
    region=rules.extract_region.output.region,
    flows=rules.compute_flows.output.flows,
    noise=rules.fit_noise.output.noise,
    analysis=rules.merge_analysis.output.analysis,
)
#: The on-request renders' inputs: those of RENDER_COMMON and the texture bank of articulation.method.
RENDER_ON_REQUEST = dict(**RENDER_COMMON, texture=texture_of(METHOD))


rule render_utterance:
    input:
        **RENDER_ON_REQUEST,
        articulator=ARTICULATORS[METHOD],
        utterance=IngestedUtterance.pattern(RESULTS),
        aligned=Alignment.pattern(RESULTS),
    output:
        video=f"{RENDER_DIR}/utterances/{{uid}}.mp4",
    log:
        f"{RESULTS}/logs/render/utterances/{{uid}}.log",
    conda:
        ENV
    params:
        **synthesis_of(METHOD),
        method=METHOD,
        top_k=config["synthesis"]["top_k_beta"],
        seed=config["seed"],
        fps=CORPUS["fps"],
        code=code_digest("render_utterance.py"),
    script:
        "../scripts/render_utterance.py"


rule render_novel:
    input:
        **RENDER_ON_REQUEST,
        articulator=ARTICULATORS[METHOD],
        sources=lambda wc: sorted(str(p) for p in Path(RENDER["inputs"]).glob(f"{wc.name}.*")),
    output:
        video=f"{RENDER_DIR}/novel/{{name}}.mp4",
    log:
        f"{RESULTS}/logs/render/novel/{{name}}.log",
    conda:
        ENV
    params:
        **synthesis_of(METHOD),
        method=METHOD,
        top_k=config["synthesis"]["top_k_beta"],
        seed=config["seed"],
        fps=CORPUS["fps"],
        dictionary_extra=config["align"]["dictionary_extra"],
        code=code_digest("render_novel.py"),
    script:
        "../scripts/render_novel.py"


rule say_speech:
    input:
        extra=([EXTRA_PRONUNCIATIONS] if EXTRA_PRONUNCIATIONS else []),
    output:
        wav=SaidSentence.file_pattern(RESULTS, ".wav"),
        text=SaidSentence.file_pattern(RESULTS, ".txt"),
        dictionary=SaidSentence.file_pattern(RESULTS, ".dict"),
    log:
        f"{RESULTS}/logs/render/say/{{name}}_speech.log",
    wildcard_constraints:
        name=SAY_NAMES,
    conda:
        ENV
    params:
        entry=lambda wc: SAY[wc.name],
        voice=RENDER["voice"],
        rate=RENDER["speech_rate"],
        code=code_digest("say_speech.py"),
    script:
        "../scripts/say_speech.py"


rule render_say:
    input:
        **RENDER_ON_REQUEST,
        articulator=ARTICULATORS[METHOD],
        wav=rules.say_speech.output.wav,
        text=rules.say_speech.output.text,
        dictionary=rules.say_speech.output.dictionary,
    output:
        video=SaidSentence.file_pattern(RESULTS, ".mp4"),
    log:
        f"{RESULTS}/logs/render/say/{{name}}.log",
    wildcard_constraints:
        name=SAY_NAMES,
    conda:
        ENV
    params:
        **synthesis_of(METHOD),
        method=METHOD,
        top_k=config["synthesis"]["top_k_beta"],
        seed=config["seed"],
        fps=CORPUS["fps"],
        code=code_digest("render_say.py"),
    script:
        "../scripts/render_say.py"


rule say:
    input:
        expand(rules.render_say.output.video, name=list(SAY)),


rule render_from_audio:
    input:
        **RENDER_COMMON,
        texture=texture_of(None),
        articulator=lambda wc: ARTICULATORS[wc.method],
        utterances=lambda wc: expand(IngestedUtterance.pattern(RESULTS), uid=heldout_ids()),
    output:
        renders=directory(f"{RENDER_DIR}/from_audio/{{method}}"),
    log:
        f"{RESULTS}/logs/render/from_audio_{{method}}.log",
    benchmark:
        benchmark_of("render_from_audio", "method")
    wildcard_constraints:
        method="|".join(METHODS),
    priority: render_priority
    conda:
        ENV
    threads: 1
    resources:
        mem_mb=1000,
    params:
        **synthesis_of(None),
        top_k=config["synthesis"]["top_k_beta"],
        seed=config["seed"],
        fps=CORPUS["fps"],
        dictionary_extra=config["align"]["dictionary_extra"],
        code=code_digest("render_from_audio.py"),
    script:
        "../scripts/render_from_audio.py"


rule side_by_side:
    input:
        utterance=IngestedUtterance.pattern(RESULTS),
        thesis=heldout_renders("thesis"),
        default=heldout_renders("default"),
    output:
        video=f"{RESULTS}/report/side_by_side_{{uid}}.mp4",
    log:
        f"{RESULTS}/logs/report/side_by_side_{{uid}}.log",
    conda:
        ENV
    params:
        fps=CORPUS["fps"],
        code=code_digest("side_by_side.py"),
    script:
        "../scripts/side_by_side.py"


rule render:
    input:
        rules.evaluate_renders.output,
        expand(rules.render_from_audio.output.renders, method=METHODS),
        lambda wc: expand(rules.side_by_side.output.video, uid=side_by_side_ids()),
        expand(rules.render_novel.output.video, name=NOVEL),


dvc_stage(
    "render",
    # render_utterance, render_novel and the say rules are on-request targets: their videos are not stage outputs;
    # the side-by-side videos are made by the stage's command but live in report/, another stage's folder
    rules=[
        "fit_noise",
        "extract_texture_bank",
        "render_heldout",
        "evaluate_renders",
        "choose_background",
        "render_from_audio",
    ],
    params=["seed", "render", "synthesis"],
    after=["mmm", "trajectory", "stabilize"],
)
