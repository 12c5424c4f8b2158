# Report figures of the corpus stage (the contact sheet); later stages add theirs.

REPORT_CODE = [*SHARED_CODE, "src/speechmorph/report", "src/speechmorph/corpus/manifest.py"]


rule plot_contact_sheet:
    input:
        manifest=rules.write_manifest.output.manifest,
        utterances=utterance_dirs,
    output:
        figure=report(
            f"{RESULTS}/report/corpus_contact_sheet.png",
            caption="../report/contact_sheet.rst",
            category="Corpus",
        ),
    params:
        sheet=config["report"]["contact_sheet"],
        truth_dir=(f"{RESULTS}/corpus/truth" if is_synthetic() else None),
        corpus_name=CORPUS["name"],
        code=code_digest("plot_contact_sheet.py"),
    log:
        f"{RESULTS}/logs/report/plot_contact_sheet.log",
    conda:
        ENV
    script:
        "../scripts/plot_contact_sheet.py"


rule report:
    input:
        rules.plot_contact_sheet.output,


dvc_stage(
    "report",
    rules=["plot_contact_sheet"],
    params=["report"],
    code=REPORT_CODE,
    after=["corpus"],
)
