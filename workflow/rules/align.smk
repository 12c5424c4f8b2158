# Align stage (thesis 5.1): forced phone alignment of every utterance with pocketsphinx,
# a per-frame phone stream, and the aligner's accuracy against the corpus' own alignment.

EXTRA_PRONUNCIATIONS = config["align"]["dictionary_extra"]


rule check_vocabulary:
    input:
        manifest=rules.write_manifest.output.manifest,
        extra=([EXTRA_PRONUNCIATIONS] if EXTRA_PRONUNCIATIONS else []),
    output:
        vocabulary=f"{RESULTS}/align/vocabulary.json",
    log:
        f"{RESULTS}/logs/align/check_vocabulary.log",
    conda:
        ENV
    params:
        extra=EXTRA_PRONUNCIATIONS,
        on_error=CORPUS["on_error"],
        code=code_digest("check_vocabulary.py"),
    script:
        "../scripts/check_vocabulary.py"


for shard, rule_name in zip(UTTERANCE_SHARDS, sharded_step("align_utterance", [Alignment.pattern(RESULTS)])):

    rule:
        name:
            rule_name
        input:
            # not the corpus-wide vocabulary.json: a change to one utterance then reruns only its
            # shard (each shard checks its own utterances' words before aligning any)
            utterances=per_utterance(IngestedUtterance.pattern(RESULTS), UTTERANCE_SHARDS[shard]),
            extra=([EXTRA_PRONUNCIATIONS] if EXTRA_PRONUNCIATIONS else []),
        output:
            aligned=[directory(d) for d in per_utterance(Alignment.pattern(RESULTS), UTTERANCE_SHARDS[shard])],
            timing=timing_of("align_utterance", "shard").format(shard=shard),
        log:
            f"{RESULTS}/logs/align/utterances/{shard}.log",
        benchmark:
            shard_benchmark("align_utterance", shard)
        conda:
            ENV
        params:
            ids=UTTERANCE_SHARDS[shard],
            extra=EXTRA_PRONUNCIATIONS,
            on_error=CORPUS["on_error"],
            code=code_digest("align_utterance.py"),
        script:
            "../scripts/align_utterance.py"


rule summarize_alignment:
    input:
        aligned=expand(Alignment.pattern(RESULTS), uid=UTTERANCES),
        utterances=utterance_dirs,
        vocabulary=rules.check_vocabulary.output.vocabulary,
    output:
        metrics=f"{RESULTS}/metrics/align.json",
        histogram=report(
            f"{RESULTS}/report/align_boundary_errors.png",
            caption="../report/align_boundary_errors.rst",
            category="Alignment",
        ),
    log:
        f"{RESULTS}/logs/align/summarize_alignment.log",
    conda:
        ENV
    params:
        fps=CORPUS["fps"],
        corpus_name=CORPUS["name"],
        code=code_digest("summarize_alignment.py"),
    script:
        "../scripts/summarize_alignment.py"


# The validation report comes after the alignment: it lists every utterance left out, whichever
# stage left it out, once.
rule validate_corpus:
    input:
        utterances=utterance_dirs,
        aligned=expand(Alignment.pattern(RESULTS), uid=UTTERANCES),
        vocabulary=rules.check_vocabulary.output.vocabulary,
    output:
        validation=f"{RESULTS}/corpus/validation.json",
        validation_md=report(
            f"{RESULTS}/corpus/validation.md",
            caption="../report/corpus_validation.rst",
            category="Corpus",
        ),
    log:
        f"{RESULTS}/logs/align/validate_corpus.log",
    conda:
        ENV
    params:
        corpus_name=CORPUS["name"],
        on_error=CORPUS["on_error"],
        code=code_digest("validate_corpus.py"),
    script:
        "../scripts/validate_corpus.py"


rule align:
    input:
        rules.summarize_alignment.output,
        rules.validate_corpus.output,


dvc_stage(
    "align",
    rules=["check_vocabulary", *SHARDED_STEPS["align_utterance"]["rules"], "summarize_alignment", "validate_corpus"],
    params=["align", "corpus.on_error"],
    after=["corpus"],
)
