# speechmorph: Ezzat (2002), Trainable Videorealistic Speech Animation, as a workflow.
# The repository's entry point; the workflow itself is workflow/Snakefile.
#   snakemake all --cores all                                      # built-in synthetic corpus
#   snakemake all --cores all --configfile configs/grid_s1.yaml    # real GRID speaker 1


include: "workflow/Snakefile"
