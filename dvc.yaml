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
    - src/speechmorph/workflow_tools/code_digest.py
    - src/speechmorph/corpus
    - src/speechmorph/workflow_tools/corpus_ids.py
    - src/speechmorph/synthetic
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
  align:
    cmd: .venv/bin/snakemake align --cores all --rerun-triggers code input params software-env
    deps:
    - Snakefile
    - workflow/rules/common.smk
    - workflow/schemas/params.schema.yaml
    - workflow/rules/align.smk
    - workflow/scripts/align_utterance.py
    - workflow/scripts/check_vocabulary.py
    - workflow/scripts/summarize_alignment.py
    - src/speechmorph/atomic.py
    - src/speechmorph/errors.py
    - src/speechmorph/media.py
    - src/speechmorph/alignment.py
    - src/speechmorph/workflow_tools/logs.py
    - src/speechmorph/workflow_tools/code_digest.py
    - src/speechmorph/phonetic
    - src/speechmorph/report/alignment_errors.py
    - results/synthetic/corpus/source
    - results/synthetic/corpus/truth
    - results/synthetic/corpus/utterances
    - results/synthetic/corpus/manifest.tsv
    - results/synthetic/corpus/validation.json
    - results/synthetic/corpus/validation.md
    - results/synthetic/metrics/corpus.json
    params:
    - align
    - corpus.on_error
    outs:
    - results/synthetic/align/vocabulary.json:
        persist: true
    - results/synthetic/align/utterances:
        persist: true
    - results/synthetic/report/align_boundary_errors.png:
        persist: true
    metrics:
    - results/synthetic/metrics/align.json:
        cache: false
  masks:
    cmd: .venv/bin/snakemake masks --cores all --rerun-triggers code input params software-env
    deps:
    - Snakefile
    - workflow/rules/common.smk
    - workflow/schemas/params.schema.yaml
    - workflow/rules/masks.smk
    - workflow/scripts/choose_reference.py
    - workflow/scripts/derive_masks.py
    - src/speechmorph/atomic.py
    - src/speechmorph/errors.py
    - src/speechmorph/media.py
    - src/speechmorph/alignment.py
    - src/speechmorph/workflow_tools/logs.py
    - src/speechmorph/workflow_tools/code_digest.py
    - src/speechmorph/masks
    - src/speechmorph/report/masks_figure.py
    - results/synthetic/corpus/source
    - results/synthetic/corpus/truth
    - results/synthetic/corpus/utterances
    - results/synthetic/corpus/manifest.tsv
    - results/synthetic/corpus/validation.json
    - results/synthetic/corpus/validation.md
    - results/synthetic/metrics/corpus.json
    - results/synthetic/align/vocabulary.json
    - results/synthetic/align/utterances
    - results/synthetic/report/align_boundary_errors.png
    - results/synthetic/metrics/align.json
    params:
    - masks
    outs:
    - results/synthetic/masks/reference.json:
        persist: true
    - results/synthetic/masks/masks.npz:
        persist: true
    - results/synthetic/report/figure_5-1_masks.png:
        persist: true
    metrics:
    - results/synthetic/metrics/masks.json:
        cache: false
  stabilize:
    cmd: .venv/bin/snakemake stabilize --cores all --rerun-triggers code input params software-env
    deps:
    - Snakefile
    - workflow/rules/common.smk
    - workflow/schemas/params.schema.yaml
    - workflow/rules/stabilize.smk
    - workflow/scripts/choose_crop.py
    - workflow/scripts/estimate_head_motion.py
    - workflow/scripts/stabilize_utterance.py
    - workflow/scripts/summarize_stabilization.py
    - src/speechmorph/atomic.py
    - src/speechmorph/errors.py
    - src/speechmorph/media.py
    - src/speechmorph/alignment.py
    - src/speechmorph/workflow_tools/logs.py
    - src/speechmorph/workflow_tools/code_digest.py
    - src/speechmorph/stabilize
    - src/speechmorph/report/stabilization_figure.py
    - results/synthetic/corpus/source
    - results/synthetic/corpus/truth
    - results/synthetic/corpus/utterances
    - results/synthetic/corpus/manifest.tsv
    - results/synthetic/corpus/validation.json
    - results/synthetic/corpus/validation.md
    - results/synthetic/metrics/corpus.json
    - results/synthetic/masks/reference.json
    - results/synthetic/masks/masks.npz
    - results/synthetic/report/figure_5-1_masks.png
    - results/synthetic/metrics/masks.json
    params:
    - stabilize
    outs:
    - results/synthetic/stabilize/motion:
        persist: true
    - results/synthetic/stabilize/crop.json:
        persist: true
    - results/synthetic/stabilize/utterances:
        persist: true
    - results/synthetic/report/stabilization.png:
        persist: true
    metrics:
    - results/synthetic/metrics/stabilize.json:
        cache: false
  mmm:
    cmd: .venv/bin/snakemake mmm --cores all --rerun-triggers code input params software-env
    deps:
    - Snakefile
    - workflow/rules/common.smk
    - workflow/schemas/params.schema.yaml
    - workflow/rules/mmm.smk
    - workflow/scripts/analyze_shard.py
    - workflow/scripts/choose_prototypes.py
    - workflow/scripts/compute_flows.py
    - workflow/scripts/evaluate_mmm.py
    - workflow/scripts/extract_region.py
    - workflow/scripts/fit_pca.py
    - workflow/scripts/merge_analysis.py
    - workflow/scripts/plot_mmm_figures.py
    - src/speechmorph/atomic.py
    - src/speechmorph/errors.py
    - src/speechmorph/media.py
    - src/speechmorph/alignment.py
    - src/speechmorph/workflow_tools/logs.py
    - src/speechmorph/workflow_tools/code_digest.py
    - src/speechmorph/mmm
    - src/speechmorph/stabilize/flow.py
    - src/speechmorph/report/mmm_figures.py
    - results/synthetic/stabilize/motion
    - results/synthetic/stabilize/crop.json
    - results/synthetic/stabilize/utterances
    - results/synthetic/report/stabilization.png
    - results/synthetic/metrics/stabilize.json
    - results/synthetic/masks/reference.json
    - results/synthetic/masks/masks.npz
    - results/synthetic/report/figure_5-1_masks.png
    - results/synthetic/metrics/masks.json
    params:
    - seed
    - mmm
    - pca
    - prototypes
    - flows
    - analysis
    - synthesis
    outs:
    - results/synthetic/mmm/region:
        persist: true
    - results/synthetic/mmm/pca:
        persist: true
    - results/synthetic/mmm/prototypes:
        persist: true
    - results/synthetic/mmm/flows:
        persist: true
    - results/synthetic/mmm/analysis_shards:
        persist: true
    - results/synthetic/mmm/analysis:
        persist: true
    - results/synthetic/mmm/evaluation/reconstruction.csv:
        persist: true
    - results/synthetic/mmm/evaluation/reconstruction.md:
        persist: true
    - results/synthetic/mmm/evaluation/examples.npz:
        persist: true
    - results/synthetic/report/figure_6-1_prototypes.png:
        persist: true
    - results/synthetic/report/figure_6-3_reconstructions.png:
        persist: true
    - results/synthetic/report/figure_6-4_parameters.png:
        persist: true
    metrics:
    - results/synthetic/metrics/mmm.json:
        cache: false
  trajectory:
    cmd: .venv/bin/snakemake trajectory --cores all --rerun-triggers code input params software-env
    deps:
    - Snakefile
    - workflow/rules/common.smk
    - workflow/schemas/params.schema.yaml
    - workflow/rules/trajectory.smk
    - workflow/scripts/plot_trajectory_figures.py
    - workflow/scripts/summarize_sweep.py
    - workflow/scripts/train_trajectory_models.py
    - workflow/scripts/trajectory_baselines.py
    - workflow/scripts/trajectory_sweep_point.py
    - src/speechmorph/atomic.py
    - src/speechmorph/errors.py
    - src/speechmorph/media.py
    - src/speechmorph/alignment.py
    - src/speechmorph/workflow_tools/logs.py
    - src/speechmorph/workflow_tools/code_digest.py
    - src/speechmorph/trajectory
    - src/speechmorph/mmm/region.py
    - src/speechmorph/report/trajectory_figures.py
    - results/synthetic/mmm/region
    - results/synthetic/mmm/pca
    - results/synthetic/mmm/prototypes
    - results/synthetic/mmm/flows
    - results/synthetic/mmm/analysis_shards
    - results/synthetic/mmm/analysis
    - results/synthetic/mmm/evaluation/reconstruction.csv
    - results/synthetic/mmm/evaluation/reconstruction.md
    - results/synthetic/mmm/evaluation/examples.npz
    - results/synthetic/report/figure_6-1_prototypes.png
    - results/synthetic/report/figure_6-3_reconstructions.png
    - results/synthetic/report/figure_6-4_parameters.png
    - results/synthetic/metrics/mmm.json
    - results/synthetic/align/vocabulary.json
    - results/synthetic/align/utterances
    - results/synthetic/report/align_boundary_errors.png
    - results/synthetic/metrics/align.json
    params:
    - seed
    - trajectory
    - articulation
    outs:
    - results/synthetic/trajectory/sweep:
        persist: true
    - results/synthetic/trajectory/sweep_table.md:
        persist: true
    - results/synthetic/trajectory/optimum.json:
        persist: true
    - results/synthetic/trajectory/models.npz:
        persist: true
    - results/synthetic/trajectory/articulator.npz:
        persist: true
    - results/synthetic/trajectory/articulation_table.md:
        persist: true
    - results/synthetic/trajectory/examples.npz:
        persist: true
    - results/synthetic/report/figure_7-1_histograms.png:
        persist: true
    - results/synthetic/report/figure_7-2_trajectories.png:
        persist: true
    metrics:
    - results/synthetic/metrics/trajectory.json:
        cache: false
    plots:
    - results/synthetic/metrics/trajectory_sweep.csv:
        cache: false
        x: lambda
        y: alpha_trained
  render:
    cmd: .venv/bin/snakemake render --cores all --rerun-triggers code input params software-env
    deps:
    - Snakefile
    - workflow/rules/common.smk
    - workflow/schemas/params.schema.yaml
    - workflow/rules/render.smk
    - workflow/scripts/choose_background.py
    - workflow/scripts/evaluate_renders.py
    - workflow/scripts/fit_noise.py
    - workflow/scripts/render_from_audio.py
    - workflow/scripts/render_heldout.py
    - src/speechmorph/atomic.py
    - src/speechmorph/errors.py
    - src/speechmorph/media.py
    - src/speechmorph/alignment.py
    - src/speechmorph/workflow_tools/logs.py
    - src/speechmorph/workflow_tools/code_digest.py
    - src/speechmorph/render
    - src/speechmorph/mmm
    - src/speechmorph/trajectory
    - src/speechmorph/report/render_figures.py
    - src/speechmorph/report/side_by_side.py
    - results/synthetic/mmm/region
    - results/synthetic/mmm/pca
    - results/synthetic/mmm/prototypes
    - results/synthetic/mmm/flows
    - results/synthetic/mmm/analysis_shards
    - results/synthetic/mmm/analysis
    - results/synthetic/mmm/evaluation/reconstruction.csv
    - results/synthetic/mmm/evaluation/reconstruction.md
    - results/synthetic/mmm/evaluation/examples.npz
    - results/synthetic/report/figure_6-1_prototypes.png
    - results/synthetic/report/figure_6-3_reconstructions.png
    - results/synthetic/report/figure_6-4_parameters.png
    - results/synthetic/metrics/mmm.json
    - results/synthetic/trajectory/sweep
    - results/synthetic/trajectory/sweep_table.md
    - results/synthetic/trajectory/optimum.json
    - results/synthetic/trajectory/models.npz
    - results/synthetic/trajectory/articulator.npz
    - results/synthetic/trajectory/articulation_table.md
    - results/synthetic/trajectory/examples.npz
    - results/synthetic/report/figure_7-1_histograms.png
    - results/synthetic/report/figure_7-2_trajectories.png
    - results/synthetic/metrics/trajectory.json
    - results/synthetic/metrics/trajectory_sweep.csv
    - results/synthetic/stabilize/motion
    - results/synthetic/stabilize/crop.json
    - results/synthetic/stabilize/utterances
    - results/synthetic/report/stabilization.png
    - results/synthetic/metrics/stabilize.json
    params:
    - seed
    - render
    - synthesis
    outs:
    - results/synthetic/render/noise.npz:
        persist: true
    - results/synthetic/report/figure_8-1_noise.png:
        persist: true
    - results/synthetic/render/heldout:
        persist: true
    - results/synthetic/render/heldout_table.md:
        persist: true
    - results/synthetic/report/render_heldout_frames.png:
        persist: true
    - results/synthetic/report/figure_8-2_compositing.png:
        persist: true
    - results/synthetic/render/background.json:
        persist: true
    - results/synthetic/render/from_audio:
        persist: true
    metrics:
    - results/synthetic/metrics/render.json:
        cache: false
  lipsync:
    cmd: .venv/bin/snakemake lipsync --cores all --rerun-triggers code input params software-env
    deps:
    - Snakefile
    - workflow/rules/common.smk
    - workflow/schemas/params.schema.yaml
    - workflow/rules/lipsync.smk
    - workflow/scripts/evaluate_lipsync.py
    - workflow/scripts/lipsync_landmarks.py
    - workflow/scripts/lipsync_real_landmarks.py
    - src/speechmorph/atomic.py
    - src/speechmorph/errors.py
    - src/speechmorph/media.py
    - src/speechmorph/alignment.py
    - src/speechmorph/workflow_tools/logs.py
    - src/speechmorph/workflow_tools/code_digest.py
    - src/speechmorph/lipsync
    - src/speechmorph/render/encode.py
    - src/speechmorph/report/lipsync_figures.py
    - results/synthetic/render/noise.npz
    - results/synthetic/report/figure_8-1_noise.png
    - results/synthetic/render/heldout
    - results/synthetic/render/heldout_table.md
    - results/synthetic/report/render_heldout_frames.png
    - results/synthetic/report/figure_8-2_compositing.png
    - results/synthetic/render/background.json
    - results/synthetic/render/from_audio
    - results/synthetic/metrics/render.json
    params:
    - seed
    - articulation
    outs:
    - results/synthetic/lipsync/landmarks:
        persist: true
    - results/synthetic/render/lipsync_table.md:
        persist: true
    - results/synthetic/report/lipsync_openings.png:
        persist: true
    metrics:
    - results/synthetic/metrics/lipsync.json:
        cache: false
  turing:
    cmd: .venv/bin/snakemake turing --cores all --rerun-triggers code input params software-env
    deps:
    - Snakefile
    - workflow/rules/common.smk
    - workflow/schemas/params.schema.yaml
    - workflow/rules/turing.smk
    - workflow/scripts/analyze_turing.py
    - workflow/scripts/encode_real_clip.py
    - workflow/scripts/export_turing.py
    - src/speechmorph/atomic.py
    - src/speechmorph/errors.py
    - src/speechmorph/media.py
    - src/speechmorph/alignment.py
    - src/speechmorph/workflow_tools/logs.py
    - src/speechmorph/workflow_tools/code_digest.py
    - src/speechmorph/turing
    - src/speechmorph/render
    - src/speechmorph/mmm
    - src/speechmorph/trajectory
    - package.json
    - package-lock.json
    - results/synthetic/render/noise.npz
    - results/synthetic/report/figure_8-1_noise.png
    - results/synthetic/render/heldout
    - results/synthetic/render/heldout_table.md
    - results/synthetic/report/render_heldout_frames.png
    - results/synthetic/report/figure_8-2_compositing.png
    - results/synthetic/render/background.json
    - results/synthetic/render/from_audio
    - results/synthetic/metrics/render.json
    params:
    - seed
    - turing
    outs:
    - results/synthetic/turing/real:
        persist: true
    - results/synthetic/turing/export:
        persist: true
    - results/synthetic/report/table_10-1.md:
        persist: true
    - results/synthetic/turing/simulated:
        persist: true
    metrics:
    - results/synthetic/metrics/turing.json:
        cache: false
  report:
    cmd: .venv/bin/snakemake report --cores all --rerun-triggers code input params software-env
    deps:
    - Snakefile
    - workflow/rules/common.smk
    - workflow/schemas/params.schema.yaml
    - workflow/rules/report.smk
    - workflow/scripts/plot_contact_sheet.py
    - workflow/scripts/timing_table.py
    - src/speechmorph/atomic.py
    - src/speechmorph/errors.py
    - src/speechmorph/media.py
    - src/speechmorph/alignment.py
    - src/speechmorph/workflow_tools/logs.py
    - src/speechmorph/workflow_tools/code_digest.py
    - src/speechmorph/report
    - src/speechmorph/corpus/manifest.py
    - results/synthetic/corpus/source
    - results/synthetic/corpus/truth
    - results/synthetic/corpus/utterances
    - results/synthetic/corpus/manifest.tsv
    - results/synthetic/corpus/validation.json
    - results/synthetic/corpus/validation.md
    - results/synthetic/metrics/corpus.json
    - results/synthetic/stabilize/motion
    - results/synthetic/stabilize/crop.json
    - results/synthetic/stabilize/utterances
    - results/synthetic/report/stabilization.png
    - results/synthetic/metrics/stabilize.json
    - results/synthetic/mmm/region
    - results/synthetic/mmm/pca
    - results/synthetic/mmm/prototypes
    - results/synthetic/mmm/flows
    - results/synthetic/mmm/analysis_shards
    - results/synthetic/mmm/analysis
    - results/synthetic/mmm/evaluation/reconstruction.csv
    - results/synthetic/mmm/evaluation/reconstruction.md
    - results/synthetic/mmm/evaluation/examples.npz
    - results/synthetic/report/figure_6-1_prototypes.png
    - results/synthetic/report/figure_6-3_reconstructions.png
    - results/synthetic/report/figure_6-4_parameters.png
    - results/synthetic/metrics/mmm.json
    - results/synthetic/trajectory/sweep
    - results/synthetic/trajectory/sweep_table.md
    - results/synthetic/trajectory/optimum.json
    - results/synthetic/trajectory/models.npz
    - results/synthetic/trajectory/articulator.npz
    - results/synthetic/trajectory/articulation_table.md
    - results/synthetic/trajectory/examples.npz
    - results/synthetic/report/figure_7-1_histograms.png
    - results/synthetic/report/figure_7-2_trajectories.png
    - results/synthetic/metrics/trajectory.json
    - results/synthetic/metrics/trajectory_sweep.csv
    - results/synthetic/render/noise.npz
    - results/synthetic/report/figure_8-1_noise.png
    - results/synthetic/render/heldout
    - results/synthetic/render/heldout_table.md
    - results/synthetic/report/render_heldout_frames.png
    - results/synthetic/report/figure_8-2_compositing.png
    - results/synthetic/render/background.json
    - results/synthetic/render/from_audio
    - results/synthetic/metrics/render.json
    - results/synthetic/turing/real
    - results/synthetic/turing/export
    - results/synthetic/report/table_10-1.md
    - results/synthetic/turing/simulated
    - results/synthetic/metrics/turing.json
    params:
    - report
    outs:
    - results/synthetic/report/corpus_contact_sheet.png:
        persist: true
    - results/synthetic/report/table_timing.md:
        persist: true
