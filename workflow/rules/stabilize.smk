# Stabilize stage (thesis 5.2): optical flow from the reference frame inside the rigid
# part of the head, a robust least-squares perspective warp per frame, warp and crop,
# reference eyes pasted through the feathered eye mask.

STABILIZE_CODE = [*SHARED_CODE, "src/speechmorph/stabilize", "src/speechmorph/report/stabilization_figure.py"]
STAB = config["stabilize"]


rule estimate_head_motion:
    input:
        utterance=rules.ingest_utterance.output.utterance,
        masks=rules.derive_masks.output.masks,
    output:
        motion=directory(f"{RESULTS}/stabilize/motion/{{uid}}"),
    params:
        stabilize=STAB,
        code=code_digest("estimate_head_motion.py"),
    log:
        f"{RESULTS}/logs/stabilize/motion/{{uid}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/stabilize/motion/{{uid}}.tsv"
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
        stable=directory(f"{RESULTS}/stabilize/utterances/{{uid}}"),
    params:
        stabilize=STAB,
        code=code_digest("stabilize_utterance.py"),
    log:
        f"{RESULTS}/logs/stabilize/utterances/{{uid}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/stabilize/utterances/{{uid}}.tsv"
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
    output:
        metrics=f"{RESULTS}/metrics/stabilize.json",
        figure=report(
            f"{RESULTS}/report/stabilization.png",
            caption="../report/stabilization.rst",
            category="Preprocessing",
        ),
    params:
        stabilize=STAB,
        truth_dir=(f"{RESULTS}/corpus/truth" if is_synthetic() else None),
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
    code=STABILIZE_CODE,
    after=["corpus", "masks"],
)
