# speechmorph: Ezzat (2002), Trainable Videorealistic Speech Animation, as a workflow.
#   snakemake all --cores all                                      # built-in synthetic corpus
#   snakemake all --cores all --configfile configs/grid_s1.yaml    # real GRID speaker 1
# Parameters: params.yaml (validated against src/speechmorph/params.schema.yaml).

configfile: "params.yaml"


include: "workflow/rules/common.smk"
include: "workflow/rules/corpus.smk"
include: "workflow/rules/align.smk"
include: "workflow/rules/masks.smk"
include: "workflow/rules/stabilize.smk"
include: "workflow/rules/mmm.smk"
include: "workflow/rules/trajectory.smk"
include: "workflow/rules/render.smk"
include: "workflow/rules/lipsync.smk"
include: "workflow/rules/turing.smk"
include: "workflow/rules/report.smk"

# Bookkeeping jobs (summaries, manifests, figures) run where Snakemake runs, not as cluster jobs;
# on one machine this changes nothing.
localrules:
    write_manifest,
    check_vocabulary,
    validate_corpus,
    summarize_alignment,
    summarize_stabilization,
    merge_analysis,
    summarize_sweep,
    plot_contact_sheet,
    plot_mmm_figures,
    plot_trajectory_figures,
    timing_table,
    plot_mouth_detail,


rule all:
    default_target: True
    input:
        rules.corpus.input,
        rules.align.input,
        rules.masks.input,
        rules.stabilize.input,
        rules.mmm.input,
        rules.trajectory.input,
        rules.render.input,
        rules.lipsync.input,
        rules.turing.input,
        rules.report.input,
