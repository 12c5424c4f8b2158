# Corpus stage (thesis ch. 4): generate or fetch the corpus, ingest every utterance
# into the frame cache, write the manifest and the validation report.



if is_synthetic():

    rule generate_synthetic_face:
        output:
            face=TRUTH_FACE,
        params:
            synthetic=CORPUS["synthetic"],
            seed=config["seed"],
            code=code_digest("generate_synthetic_face.py"),
        log:
            f"{RESULTS}/logs/corpus/generate_synthetic_face.log",
        conda:
            ENV
        script:
            "../scripts/generate_synthetic_face.py"

    rule generate_synthetic_utterance:
        output:
            video=f"{RESULTS}/corpus/source/{{uid}}.mkv",
            transcript=f"{RESULTS}/corpus/source/{{uid}}.txt",
            textgrid=f"{RESULTS}/corpus/source/{{uid}}.TextGrid",
            truth=SyntheticTruth.utterance_pattern(RESULTS),
        params:
            synthetic=CORPUS["synthetic"],
            fps=CORPUS["fps"],
            seed=config["seed"],
            code=code_digest("generate_synthetic_utterance.py"),
        log:
            f"{RESULTS}/logs/corpus/generate/{{uid}}.log",
        benchmark:
            benchmark_of("generate_synthetic_utterance", "uid")
        conda:
            ENV
        script:
            "../scripts/generate_synthetic_utterance.py"


if CORPUS["fetch"]["enabled"]:

    rule fetch_corpus:
        output:
            listing=f"{CORPUS['path']}/SHA256SUMS",
        params:
            fetch=CORPUS["fetch"],
            dest=CORPUS["path"],
            code=code_digest("fetch_corpus.py"),
        log:
            f"{RESULTS}/logs/corpus/fetch_corpus.log",
        conda:
            ENV
        script:
            "../scripts/fetch_corpus.py"


rule ingest_utterance:
    input:
        unpack(ingest_inputs),
    output:
        utterance=directory(IngestedUtterance.pattern(RESULTS)),
    params:
        corpus=CORPUS,
        source_root=(f"{RESULTS}/corpus/source" if is_synthetic() else CORPUS["path"]),
        code=code_digest("ingest_utterance.py"),
    log:
        f"{RESULTS}/logs/corpus/ingest/{{uid}}.log",
    benchmark:
        benchmark_of("ingest_utterance", "uid")
    conda:
        ENV
    script:
        "../scripts/ingest_utterance.py"


rule write_manifest:
    input:
        utterances=utterance_dirs,
    output:
        manifest=f"{RESULTS}/corpus/manifest.tsv",
        validation=f"{RESULTS}/corpus/validation.json",
        validation_md=report(
            f"{RESULTS}/corpus/validation.md",
            caption="../report/corpus_validation.rst",
            category="Corpus",
        ),
        metrics=f"{RESULTS}/metrics/corpus.json",
    params:
        corpus=CORPUS,
        code=code_digest("write_manifest.py"),
    log:
        f"{RESULTS}/logs/corpus/write_manifest.log",
    conda:
        ENV
    script:
        "../scripts/write_manifest.py"


rule corpus:
    input:
        rules.write_manifest.output,
        truth_files(),
    default_target: False


dvc_stage(
    "corpus",
    rules=["generate_synthetic_face", "generate_synthetic_utterance", "fetch_corpus",
           "ingest_utterance", "write_manifest"],
    params=["seed", "corpus"],
)
