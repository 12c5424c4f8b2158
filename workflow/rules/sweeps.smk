# Sweeps (docs/sweeps.md): the thesis' two open questions of chapter 10 (does videorealism keep
# rising with more prototypes than 46; how do the results change with the size of the corpus) as
# one run of the MMM stage onward per value, each in results/<corpus>/sweeps/<sweep>/<value>/,
# linking the run's corpus, alignment, masks, stabilization and real-clip landmarks
# (speechmorph.sweeps.points): no job of those stages runs inside a point.
#   snakemake sweeps --cores all --configfile configs/grid_s1.yaml


SWEEP_DIR = f"{RESULTS}/sweeps"
SWEEP_NAMES = list(SWEEP_KEYS)
SWEEP_POINTS = {
    sweep: expand(f"{SWEEP_DIR}/{sweep}/{{value}}/point.json", value=config["sweeps"][sweep]) for sweep in SWEEP_NAMES
}
#: The rules a point runs: all but those of the stages it links from the run (and the sweeps' own).
LINKED_RULES = {r for stage in ("corpus", "align", "masks", "stabilize") for r in DVC_STAGES[stage]["rules"]}
LINKED_RULES |= {"lipsync_real_landmarks", "encode_real_clip"}
SWEEP_RULES = {"sweep_point", "summarize_sweeps", "sweeps"}
POINT_RULES = sorted(r.name for r in workflow.rules if r.name not in LINKED_RULES | SWEEP_RULES)


# The point's nested run does the work: this job runs where Snakemake runs (a localrule), its
# nested run on this machine's cores or, with sweeps.profile, through that profile (a cluster's).
rule sweep_point:
    input:
        limits=point_limits,
        run=f"{RESULTS}/metrics/summary.json",
        region=rules.extract_region.output.region,
        background=rules.choose_background.output.background,
    output:
        point=f"{SWEEP_DIR}/{{sweep}}/{{value}}/point.json",
    log:
        f"{RESULTS}/logs/sweeps/{{sweep}}_{{value}}.log",
    wildcard_constraints:
        sweep="|".join(SWEEP_NAMES),
        value=r"\d+",
    conda:
        ENV
    threads: given_cores()
    params:
        config=canonical({k: v for k, v in config.items() if k != "sweeps"}),  # another value: no other point reruns
        rules=POINT_RULES,
        run=lambda wc, input: str(Path(input.run).parents[1]),
        profile=config["sweeps"]["profile"],
        code=workflow_code(),
    script:
        "../scripts/sweep_point.py"


rule summarize_sweeps:
    input:
        **SWEEP_POINTS,
        limits=sweep_limits,
    output:
        prototypes_md=report(
            f"{RESULTS}/report/sweep_prototypes.md", caption="../report/sweep_prototypes.rst", category="Sweeps"
        ),
        prototypes_png=report(
            f"{RESULTS}/report/sweep_prototypes.png", caption="../report/sweep_prototypes.rst", category="Sweeps"
        ),
        corpus_size_md=report(
            f"{RESULTS}/report/sweep_corpus_size.md", caption="../report/sweep_corpus_size.rst", category="Sweeps"
        ),
        corpus_size_png=report(
            f"{RESULTS}/report/sweep_corpus_size.png", caption="../report/sweep_corpus_size.rst", category="Sweeps"
        ),
        metrics=f"{RESULTS}/metrics/sweeps.json",
    log:
        f"{RESULTS}/logs/sweeps/summarize_sweeps.log",
    conda:
        ENV
    params:
        sweeps=SWEEP_NAMES,
        corpus_name=CORPUS["name"],
        code=code_digest("summarize_sweeps.py"),
    script:
        "../scripts/summarize_sweeps.py"


rule sweeps:
    input:
        rules.summarize_sweeps.output,
