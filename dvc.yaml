# Generated from the Snakemake workflow by `make dvc-yaml`; do not edit by hand.
# A test fails while this file is stale.
stages:
  corpus:
    cmd: .venv/bin/snakemake corpus --cores all --rerun-triggers code input params software-env
    deps:
    - Snakefile
    - workflow/rules/common.smk
    - workflow/schemas/params.schema.yaml
    - workflow/rules/corpus.smk
    - workflow/scripts/generate_synthetic_face.py
    - workflow/scripts/generate_synthetic_utterance.py
    - workflow/scripts/ingest_utterance.py
    - workflow/scripts/write_manifest.py
    - src/speechmorph/atomic.py
    - src/speechmorph/errors.py
    - src/speechmorph/media.py
    - src/speechmorph/alignment.py
    - src/speechmorph/workflow_tools/logs.py
    - src/speechmorph/corpus
    - src/speechmorph/synthetic
    - src/speechmorph/workflow_tools/corpus_ids.py
    params:
    - seed
    - corpus
    outs:
    - results/synthetic/corpus/source:
        persist: true
    - results/synthetic/corpus/truth:
        persist: true
    - results/synthetic/corpus/utterances:
        persist: true
    - results/synthetic/corpus/manifest.tsv:
        persist: true
    - results/synthetic/corpus/validation.json:
        persist: true
    - results/synthetic/corpus/validation.md:
        persist: true
    metrics:
    - results/synthetic/metrics/corpus.json:
        cache: false
  report:
    cmd: .venv/bin/snakemake report --cores all --rerun-triggers code input params software-env
    deps:
    - Snakefile
    - workflow/rules/common.smk
    - workflow/schemas/params.schema.yaml
    - workflow/rules/report.smk
    - workflow/scripts/plot_contact_sheet.py
    - src/speechmorph/atomic.py
    - src/speechmorph/errors.py
    - src/speechmorph/media.py
    - src/speechmorph/alignment.py
    - src/speechmorph/workflow_tools/logs.py
    - src/speechmorph/report
    - src/speechmorph/corpus/manifest.py
    - results/synthetic/corpus/source
    - results/synthetic/corpus/truth
    - results/synthetic/corpus/utterances
    - results/synthetic/corpus/manifest.tsv
    - results/synthetic/corpus/validation.json
    - results/synthetic/corpus/validation.md
    - results/synthetic/metrics/corpus.json
    params:
    - report
    outs:
    - results/synthetic/report/corpus_contact_sheet.png:
        persist: true
