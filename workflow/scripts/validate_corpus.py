"""Rule validate_corpus: the validation report, every utterance left out once (ingest, frame size,
alignment) with its file and reason, and the transcripts' warnings."""

from speechmorph.artifacts import Alignment
from speechmorph.atomic import read_json
from speechmorph.corpus import manifest, validation
from speechmorph.logs import start_job

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
doc = validation.write_report(sm.params.corpus_name, ingest_records=manifest.read_records(sm.input.utterances),
                              align_records=[Alignment(d).record for d in sm.input.aligned],
                              vocabulary=read_json(sm.input.vocabulary), on_error=sm.params.on_error,
                              report_json=sm.output.validation, report_md=sm.output.validation_md)
log.info("validation: %s; left out: %s", doc["summary"], ", ".join(r["id"] for r in doc["skipped"]) or "none")
