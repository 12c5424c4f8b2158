"""The sweeps (``snakemake sweeps``): the thesis' two open questions of chapter 10, how the results
change with the number of prototypes N and with the size of the training corpus, as one run of the
MMM stage onward per value (:mod:`.points`), summarised in tables and figures (:mod:`.report`)."""
