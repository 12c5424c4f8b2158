# Stabilize stage (thesis 5.2): optical flow from the reference frame inside the rigid
# part of the head, a robust least-squares perspective warp per frame, warp and crop,
# reference eyes pasted through the feathered eye mask.

STAB = config["stabilize"]


rule estimate_head_motion:
    input:
        utterance=rules.ingest_utterance.output.utterance,
        masks=rules.derive_masks.output.masks,
    output:
        motion=directory(Motion.pattern(RESULTS)),
    params:
        stabilize=STAB,
        code=code_digest("estimate_head_motion.py"),
    threads: 1
    resources:
        mem_mb=600,
    log:
        f"{RESULTS}/logs/stabilize/motion/{{uid}}.log",
    benchmark:
        benchmark_of("estimate_head_motion", "uid")
    conda:
        ENV
    script:
        "../scripts/estimate_head_motion.py"


rule choose_crop:
    input:
        motion=expand(rules.estimate_head_motion.output.motion, uid=UTTERANCES),
        masks=rules.derive_masks.output.masks,
    output:
        crop=f"{RESULTS}/stabilize/crop.json",
    params:
        margin=STAB["crop_margin_px"],
        code=code_digest("choose_crop.py"),
    log:
        f"{RESULTS}/logs/stabilize/choose_crop.log",
    conda:
        ENV
    script:
        "../scripts/choose_crop.py"


rule stabilize_utterance:
    input:
        utterance=rules.ingest_utterance.output.utterance,
        motion=rules.estimate_head_motion.output.motion,
        masks=rules.derive_masks.output.masks,
        crop=rules.choose_crop.output.crop,
    output:
        stable=directory(StabilisedUtterance.pattern(RESULTS)),
    params:
        stabilize=STAB,
        code=code_digest("stabilize_utterance.py"),
    threads: 1
    resources:
        mem_mb=600,
    log:
        f"{RESULTS}/logs/stabilize/utterances/{{uid}}.log",
    benchmark:
        benchmark_of("stabilize_utterance", "uid")
    conda:
        ENV
    script:
        "../scripts/stabilize_utterance.py"


rule summarize_stabilization:
    input:
        motion=expand(rules.estimate_head_motion.output.motion, uid=UTTERANCES),
        stable=expand(rules.stabilize_utterance.output.stable, uid=UTTERANCES),
        utterances=utterance_dirs,
        crop=rules.choose_crop.output.crop,
        reference=rules.choose_reference.output.reference,
        truth=truth_files(),
    output:
        metrics=f"{RESULTS}/metrics/stabilize.json",
        figure=report(
            f"{RESULTS}/report/stabilization.png",
            caption="../report/stabilization.rst",
            category="Preprocessing",
        ),
    params:
        stabilize=STAB,
        corpus_name=CORPUS["name"],
        code=code_digest("summarize_stabilization.py"),
    log:
        f"{RESULTS}/logs/stabilize/summarize_stabilization.log",
    conda:
        ENV
    script:
        "../scripts/summarize_stabilization.py"


rule stabilize:
    input:
        rules.summarize_stabilization.output,


dvc_stage(
    "stabilize",
    rules=["estimate_head_motion", "choose_crop", "stabilize_utterance", "summarize_stabilization"],
    params=["stabilize"],
    after=["corpus", "masks"],
)
