# Stabilize stage (thesis 5.2): optical flow from the reference frame inside the rigid
# part of the head, a robust least-squares perspective warp per frame, warp and crop,
# reference eyes pasted through the feathered eye mask; kept: the MMM region of every frame.

STAB = config["stabilize"]
#: The settings of the head tracking, and of the residual-motion measurement (tracking and warping jobs).
TRACKING_KEYS = (
    "correspondences",
    "flow_backend",
    "max_jump_share",
    "refine_iterations",
    "retrack_above_px",
    "track_every",
    "tracking_flow_scale",
)
RESIDUAL_KEYS = ("metric_every", "metric_phases")
MASKS_INPUT, MASKS_DIGEST = corpus_wide("derive_masks", "masks")
CROP_INPUT, CROP_DIGEST = corpus_wide("choose_crop", "crop")


for shard, rule_name in zip(UTTERANCE_SHARDS, sharded_step("estimate_head_motion", [Motion.pattern(RESULTS)])):

    rule:
        name:
            rule_name
        input:
            utterances=per_utterance(IngestedUtterance.pattern(RESULTS), UTTERANCE_SHARDS[shard]),
            masks=MASKS_INPUT,
        output:
            motion=[directory(d) for d in per_utterance(Motion.pattern(RESULTS), UTTERANCE_SHARDS[shard])],
            timing=timing_of("estimate_head_motion", "shard").format(shard=shard),
        log:
            f"{RESULTS}/logs/stabilize/motion/{shard}.log",
        benchmark:
            shard_benchmark("estimate_head_motion", shard)
        conda:
            ENV
        threads: 1
        resources:
            mem_mb=600,
        params:
            ids=UTTERANCE_SHARDS[shard],
            stabilize=pick(STAB, *TRACKING_KEYS, *RESIDUAL_KEYS),
            masks_digest=MASKS_DIGEST,
            code=code_digest("estimate_head_motion.py"),
        script:
            "../scripts/estimate_head_motion.py"


# a checkpoint: the per-utterance stabilize shards rerun only when the crop changed
checkpoint choose_crop:
    input:
        motion=expand(Motion.pattern(RESULTS), uid=UTTERANCES),
        masks=rules.derive_masks.output.masks,
    output:
        crop=f"{RESULTS}/stabilize/crop.json",
    log:
        f"{RESULTS}/logs/stabilize/choose_crop.log",
    conda:
        ENV
    params:
        margin=STAB["crop_margin_px"],
        code=code_digest("choose_crop.py"),
    script:
        "../scripts/choose_crop.py"


for shard, rule_name in zip(
    UTTERANCE_SHARDS, sharded_step("stabilize_utterance", [StabilizedUtterance.pattern(RESULTS)])
):

    rule:
        name:
            rule_name
        input:
            utterances=per_utterance(IngestedUtterance.pattern(RESULTS), UTTERANCE_SHARDS[shard]),
            motion=per_utterance(Motion.pattern(RESULTS), UTTERANCE_SHARDS[shard]),
            masks=MASKS_INPUT,
            crop=CROP_INPUT,
        output:
            stable=[directory(d) for d in per_utterance(StabilizedUtterance.pattern(RESULTS), UTTERANCE_SHARDS[shard])],
            timing=timing_of("stabilize_utterance", "shard").format(shard=shard),
        log:
            f"{RESULTS}/logs/stabilize/utterances/{shard}.log",
        benchmark:
            shard_benchmark("stabilize_utterance", shard)
        conda:
            ENV
        threads: 1
        resources:
            mem_mb=600,
        params:
            ids=UTTERANCE_SHARDS[shard],
            stabilize=pick(STAB, "flow_backend", *RESIDUAL_KEYS),
            masks_digest=MASKS_DIGEST,
            crop_digest=CROP_DIGEST,
            region=pick(config["mmm"], "region", "region_grow"),
            code=code_digest("stabilize_utterance.py"),
        script:
            "../scripts/stabilize_utterance.py"


rule summarize_stabilization:
    input:
        motion=expand(Motion.pattern(RESULTS), uid=UTTERANCES),
        stable=expand(StabilizedUtterance.pattern(RESULTS), uid=UTTERANCES),
        utterances=utterance_dirs,
        masks=rules.derive_masks.output.masks,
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
    log:
        f"{RESULTS}/logs/stabilize/summarize_stabilization.log",
    conda:
        ENV
    params:
        stabilize=pick(STAB, *RESIDUAL_KEYS),
        corpus_name=CORPUS["name"],
        code=code_digest("summarize_stabilization.py"),
    script:
        "../scripts/summarize_stabilization.py"


rule stabilize:
    input:
        rules.summarize_stabilization.output,


dvc_stage(
    "stabilize",
    rules=[
        *SHARDED_STEPS["estimate_head_motion"]["rules"],
        "choose_crop",
        *SHARDED_STEPS["stabilize_utterance"]["rules"],
        "summarize_stabilization",
    ],
    params=["stabilize", "mmm.region", "mmm.region_grow"],
    after=["corpus", "masks"],
)
