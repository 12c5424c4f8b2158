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


rule timing_table:
    input:
        stabilize=f"{RESULTS}/metrics/stabilize.json",
        mmm=f"{RESULTS}/metrics/mmm.json",
        render=f"{RESULTS}/metrics/render.json",
        trajectory=f"{RESULTS}/metrics/trajectory.json",
        turing=f"{RESULTS}/metrics/turing.json",
    output:
        table=report(f"{RESULTS}/report/table_timing.md", caption="../report/table_timing.rst", category="Timing"),
    params:
        corpus_name=CORPUS["name"],
        code=code_digest("timing_table.py"),
    log:
        f"{RESULTS}/logs/report/timing_table.log",
    conda:
        ENV
    script:
        "../scripts/timing_table.py"


rule report:
    input:
        rules.plot_contact_sheet.output,
        rules.timing_table.output,


dvc_stage(
    "report",
    rules=["plot_contact_sheet", "timing_table"],
    params=["report"],
    code=REPORT_CODE,
    after=["corpus", "stabilize", "mmm", "trajectory", "render", "turing"],
)
