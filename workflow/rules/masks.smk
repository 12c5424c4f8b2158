# Masks stage (thesis figure 5-1): the reference frame, and head, mouth, eye and
# background masks on it, derived automatically (or read from image files).

MASK_FILES = list(config["masks"]["files"].values()) if config["masks"]["source"] == "files" else []


rule choose_reference:
    input:
        utterances=utterance_dirs,
        aligned=expand(Alignment.pattern(RESULTS), uid=UTTERANCES),
        vocabulary=rules.check_vocabulary.output.vocabulary,  # the corpus-wide checks come first
    output:
        reference=f"{RESULTS}/masks/reference.json",
    log:
        f"{RESULTS}/logs/masks/choose_reference.log",
    conda:
        ENV
    params:
        code=code_digest("choose_reference.py"),
    script:
        "../scripts/choose_reference.py"


# a checkpoint: the per-utterance stabilize shards rerun only when the masks' content changed
checkpoint derive_masks:
    input:
        reference=rules.choose_reference.output.reference,
        utterances=utterance_dirs,
        aligned=expand(Alignment.pattern(RESULTS), uid=UTTERANCES),
        files=MASK_FILES,
        truth=truth_files(),
    output:
        masks=CorpusMasks.pattern(RESULTS),
        metrics=f"{RESULTS}/metrics/masks.json",
        figure=report(
            f"{RESULTS}/report/figure_5-1_masks.png",
            caption="../report/masks.rst",
            category="Preprocessing",
        ),
    log:
        f"{RESULTS}/logs/masks/derive_masks.log",
    benchmark:
        benchmark_of("derive_masks")
    conda:
        ENV
    threads: 2
    resources:
        mem_mb=800,
    params:
        masks=pick(
            config["masks"],
            "feather_px",
            "source",
            "utterances",
            *(["files"] if config["masks"]["source"] == "files" else []),
        ),
        corpus_name=CORPUS["name"],
        code=code_digest("derive_masks.py"),
    script:
        "../scripts/derive_masks.py"


rule masks:
    input:
        rules.derive_masks.output,


dvc_stage(
    "masks",
    rules=["choose_reference", "derive_masks"],
    params=["masks"],
    after=["corpus", "align"],
)
