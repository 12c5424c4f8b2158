# Corpus stage (thesis ch. 4): generate or fetch the corpus, ingest every utterance
# into the frame cache, write the manifest and the validation report.

#: What the synthetic generator reads of corpus.synthetic for one clip (n_utterances only sets the ids).
SYNTHETIC_CLIP_KEYS = ("audio_rate", "blink_rate_hz", "head_motion_px", "height", "width", "mix", "noise_sigma")


if is_synthetic():

    rule generate_synthetic_face:
        output:
            face=TRUTH_FACE,
        log:
            f"{RESULTS}/logs/corpus/generate_synthetic_face.log",
        conda:
            ENV
        params:
            synthetic=pick(CORPUS["synthetic"], "height", "width"),
            seed=config["seed"],
            code=code_digest("generate_synthetic_face.py"),
        script:
            "../scripts/generate_synthetic_face.py"

    for shard, rule_name in zip(
        UTTERANCE_SHARDS,
        sharded_step(
            "generate_synthetic_utterance", [*SYNTHETIC_SOURCES.values(), SyntheticTruth.utterance_pattern(RESULTS)]
        ),
    ):

        rule:
            name:
                rule_name
            output:
                **{kind: per_utterance(p, UTTERANCE_SHARDS[shard]) for kind, p in SYNTHETIC_SOURCES.items()},
                truth=per_utterance(SyntheticTruth.utterance_pattern(RESULTS), UTTERANCE_SHARDS[shard]),
            log:
                f"{RESULTS}/logs/corpus/generate/{shard}.log",
            benchmark:
                shard_benchmark("generate_synthetic_utterance", shard)
            conda:
                ENV
            params:
                ids=UTTERANCE_SHARDS[shard],
                synthetic=pick(CORPUS["synthetic"], *SYNTHETIC_CLIP_KEYS),
                fps=CORPUS["fps"],
                seed=config["seed"],
                code=code_digest("generate_synthetic_utterance.py"),
            script:
                "../scripts/generate_synthetic_utterance.py"


if CORPUS["fetch"]["enabled"]:

    rule fetch_corpus:
        output:
            listing=f"{CORPUS['path']}/SHA256SUMS",
        log:
            f"{RESULTS}/logs/corpus/fetch_corpus.log",
        conda:
            ENV
        params:
            fetch=CORPUS["fetch"],
            dest=CORPUS["path"],
            code=code_digest("fetch_corpus.py"),
        script:
            "../scripts/fetch_corpus.py"


for shard, rule_name in zip(UTTERANCE_SHARDS, sharded_step("ingest_utterance", [IngestedUtterance.pattern(RESULTS)])):

    rule:
        name:
            rule_name
        input:
            sources=list(dict.fromkeys(f for uid in UTTERANCE_SHARDS[shard] for f in ingest_sources(uid))),
        output:
            utterances=[
                directory(d) for d in per_utterance(IngestedUtterance.pattern(RESULTS), UTTERANCE_SHARDS[shard])
            ],
        log:
            f"{RESULTS}/logs/corpus/ingest/{shard}.log",
        benchmark:
            shard_benchmark("ingest_utterance", shard)
        conda:
            ENV
        params:
            ids=UTTERANCE_SHARDS[shard],
            corpus=pick(CORPUS, "fps", "kind", "min_frames", "on_error"),
            source_root=source_root,
            code=code_digest("ingest_utterance.py"),
        script:
            "../scripts/ingest_utterance.py"


rule write_manifest:
    input:
        utterances=utterance_dirs,
    output:
        manifest=f"{RESULTS}/corpus/manifest.tsv",
        metrics=f"{RESULTS}/metrics/corpus.json",
    log:
        f"{RESULTS}/logs/corpus/write_manifest.log",
    conda:
        ENV
    params:
        corpus=pick(CORPUS, "name", "on_error"),
        code=code_digest("write_manifest.py"),
    script:
        "../scripts/write_manifest.py"


rule corpus:
    default_target: False
    input:
        rules.write_manifest.output,
        truth_files(),


dvc_stage(
    "corpus",
    rules=[
        "generate_synthetic_face",
        *SHARDED_STEPS.get("generate_synthetic_utterance", {"rules": []})["rules"],
        "fetch_corpus",
        *SHARDED_STEPS["ingest_utterance"]["rules"],
        "write_manifest",
    ],
    params=["seed", "corpus"],
)
