# speechmorph parameters: every tunable value of the pipeline, with the thesis'
# defaults (section and equation numbers refer to Ezzat 2002). Validated against
# src/speechmorph/params.schema.yaml before any job runs; the schema documents
# every key. Overlays in configs/ change a few keys (e.g. configs/grid_s1.yaml).

seed: 20020606              # seeds every random choice of the pipeline
results: null               # the outputs' folder; null: results/<corpus.name> (the sweeps set their points')

corpus:
  name: synthetic           # outputs land in results/<name>/
  kind: synthetic           # synthetic | grid | folder
  path: null                # grid/folder: the corpus folder (relative to the repository)
  ids: null                 # optional subset: a list of ids, or a file (one id per line, or a SHA256SUMS)
  fps: 25                   # frame rate every clip must have
  min_frames: 10            # a clip with fewer frames is bad input (too short)
  on_error: fail            # fail: stop at the first bad utterance; skip: report it and go on
  shard_size: 12            # utterances per job of the per-utterance steps (a changed one redoes its shard)
  fetch:                    # grid: get the corpus before ingesting it
    enabled: false
    source: null            # a folder, a file:// URL, or http(s) URLs of archives
    archives: []            # archive file names under source (zip or tar), e.g. [s1.zip, alignments.zip]
    checksums: null         # sha256sum listing that the fetched files must match
  synthetic:
    n_utterances: 24
    height: 240
    width: 200
    audio_rate: 16000
    noise_sigma: 0.008      # sensor noise, standard deviation on the [0, 1] scale
    head_motion_px: 1.5     # typical head translation (px); rotation and scale follow
    blink_rate_hz: 0.3
    mix:                    # relative frequencies of the kinds of utterance (chapter 4)
      one_syllable: 0.35
      two_syllable: 0.35
      sentence: 0.30

align:                      # 5.1
  dictionary_extra: null    # pronunciation file ('word PH ON ES' per line) for words the CMU dictionary lacks

masks:                      # figure 5-1
  source: auto              # auto: derived from the corpus | files: masks.files
  files: null               # {head, mouth, eyes, background}: image files on the reference frame
  feather_px: 4             # edge blur (px)
  utterances: 40            # utterances whose motion locates the mouth and the eyes

stabilize:                  # 5.2
  flow_backend: dis         # dis (OpenCV DIS, fast) | ilk (scikit-image iterative Lucas-Kanade)
  correspondences: dense    # tracking: dense (flow_backend's flow of the window, read at the grid points: the
                            # thesis' dense flow) | sparse (Lucas-Kanade at the points alone: 2x faster, a little
                            # worse on GRID; README "Preprocessing")
  tracking_flow_scale: 1    # dense tracking, dis: the flow's finest pyramid level (0: full resolution; 1: half, the
                            # head motion jobs 2x faster, residual 0.27 px against 0.26 on GRID: docs/preprocessing.md)
  crop_margin_px: null      # null: chosen from the largest measured corner motion
  metric_every: 5           # residual motion measured on every n-th frame of the corpus,
  metric_phases: 3          # each utterance measuring a 1/k share of them (every (n k)-th frame from a phase set
                            # by its id): k times fewer flows, the same sample proportions (README "Preprocessing")
  track_every: 2            # frames 0, n, 2n, ... and the last tracked, the poses between interpolated (1: every frame;
                            # 2: half the tracking flows, residual 0.2753 px against 0.2709 on GRID: docs/preprocessing.md)
  retrack_above_px: 2.0     # unless the head moved more than this between two tracked frames: then those between are tracked
  refine_iterations: 1      # flow + residual-homography passes per frame (tracking from the previous frame)
  max_jump_share: 0.05      # larger head-box jumps between frames (share of the smaller side) are rejected

mmm:                        # chapter 6: the modelled region
  region: mouth             # mouth | face
  region_grow: 0.25         # the box around the mask grows by this share on every side
  holdout_every: 10         # every n-th utterance is kept out of PCA/prototypes and measures reconstruction
  training_utterances: null # null: all training utterances; n: a seeded, nested subset of n (the corpus-size sweep)

pca:                        # 6.2.1
  components: 15            # D
  em_iterations: 10
  validation_frames: 1500   # EM-PCA against exact PCA on this many frames

prototypes:                 # 6.2.2
  count: 46                 # N

flows:                      # 6.2.3
  neighbours: 20            # k of the corpus graph
  flow_backend: dis         # dis | ilk

analysis:                   # 6.4
  shards: 4                 # parallel analysis jobs
  beta_solver: active_set   # active_set | cvxpy (CLARABEL, the reference)
  candidates: null          # null: the QP over all N prototypes (thesis); k: over the previous frame's support
                            # and the k of largest alpha (fewer warps per frame; mmm/candidates.py)
  evaluate_every: 3         # reconstruction measured on every n-th held-out frame
  solver_check_frames: 50   # frames where the default QP solver is compared with cvxpy

synthesis:                  # 6.3, chapter 9
  top_k_beta: 10

trajectory:                 # chapter 7
  lambda: null              # null: the cross-validated optimum of the sweep; a number pins it (thesis: 1000)
  order: null               # null: the cross-validated optimum; a number pins it (thesis: 4)
  learning_rate: 1.0e-5     # eta
  iterations: 10
  sweep:
    lambdas: [1, 10, 100, 1000, 10000]
    orders: [1, 2, 3, 4]
    folds: 5

articulation:               # how phones drive the mouth (beyond the thesis: README "Articulation")
  method: default           # thesis: the thesis-exact path (Gaussians of plain phones on alpha and beta, 7.6,
                            # independent noise) | default: the shape space below, temporal noise.
                            # Held-out renders and every table measure both; on-request renders use this one.
  shape_dims: 6             # principal components of the mouth's flow field the phone models live in
  appearance_dims: 6        # and the first EM-PCA coefficients of the region (0: shape only)
  session_normalise: true   # each utterance relative to its own mean (GRID's recording sessions differ)
  model: window             # context: Gaussians of the context-dependent labels (states, min_frames) with 7.6 |
                            # window: a ridge regression from the labels of frames t - w .. t + w (trajectory/window.py)
  window_frames: 3          # w of model: window
  window_ridge: 1.0         # ridge of model: window
  states: 3                 # sub-phone states per phone segment of the context-dependent labels
  min_frames: 30            # a context-dependent label needs this many training frames (else it backs off)
  global_variance: 0.0      # strength s: deviations scaled by 1 + s (g - 1), g = analysed / synthesised std
                            # (0: none; 1: Toda & Tokuda's compensation; 2: also makes up for the MMM's
                            # own under-articulation). It trades articulation error (least at 0) for
                            # amplitude (nearest the real at 2): configs/grid_s1.yaml sets 2; README "Articulation"
  beta_neighbours: 8        # beta: the mean of this many training frames nearest to the synthesised shape
  beta_smooth_frames: 0.0   # beta: Gaussian smoothing over time (frames; 0: none)

render:                     # chapter 8
  noise_images: 200         # frames whose original - synthetic difference makes the noise model (8.1)
  noise_clips: 6            # training utterances whose real frames give the temporal noise's level and correlation
  noise_level: 1.0          # articulation.method default: that level (fitted on the cheeks) times this for the region
  temporal_contrast: 0.0    # and c: each pixel's deviation from its mean over the clip scaled by 1 + c before the
                            # noise (the blend averages motion away); GRID: 0.6 and 0.2 (README "Articulation")
  synthesis: samples        # articulation.method default, its mouths: mmm (MMM synthesis 6.7 and the camera noise),
                            # selection (real training frames chosen along the trajectory and warped to its shape,
                            # Wang et al. 2010; render/selection.py) or samples (the training frames nearest the
                            # trajectory from the Lanczos texture bank, warped to its shape, weighted per-pixel
                            # median; render/texture.py); the thesis-exact path is always mmm
  samples:                  # render.synthesis samples (chosen on a validation split of GRID's training utterances)
    candidates: 1           # training frames nearest the trajectory per frame
    window: 2               # frame t also takes those of frames t-2 .. t+2: no jumps from frame to frame
    query_gain: 2.0         # the trajectory's deviations scaled by this to find them (a predicted one is too smooth)
    session_weight: 1.0     # times the squared distance between a frame's session mean and the footage's
    warp_smoothing: 2.0     # px: each frame's displacement to the trajectory's shape smoothed (keeps the teeth whole)
    rigid_below: 0.5        # inside the opening lips (area squeezed below 0.5 onto the reference) the pixels stay put
  compositing: lanczos      # articulation.method default: the compositing warp's kernel (linear | lanczos); thesis: linear
  jaw_gain: 1.5             # articulation.method default: the background's chin moved with the synthetic mouth by this times
                            # the MMM flows' difference below the mouth mask (0: kept; render/jaw.py); thesis: 0
  selection:                # render.synthesis selection: the Viterbi search's costs (whitened units of the space)
    candidates: 40          # nearest training frames considered per frame
    jump_cost: 2.0          # for not continuing with the next frame of the same utterance
    join_weight: 1.0        # times the squared distance between the frame that would have followed and the one taken
    session_weight: 1.0     # times the squared distance between a frame's session mean and the footage's
  heldout_utterances: 10    # held-out utterances re-synthesised onto their own frames and compared (at least turing.utterances)
  background: null          # utterance whose frames (played back and forth) new renders are composited onto; null: the first training utterance
  side_by_side: 3           # held-out utterances shown as report/side_by_side_<id>.mp4 (real | thesis | default)
  inputs: null              # folder of <name>.TextGrid (phones tier) [+ <name>.wav], or <name>.wav + <name>.txt, to render
  say: []                   # sentences to say, [{name, text}] (render/say/<name>.mp4; or `speechmorph say "..."`)
  voice: en-us              # eSpeak NG voice of render.say
  speech_rate: 160          # eSpeak NG words per minute

turing:                     # chapter 10
  utterances: 16            # M: held-out utterances whose real and synthetic clips are the stimuli
  subjects: 24              # trial lists written per paradigm
  simulated_subjects: 22    # the simulated (chance-level) run analysed by the pipeline
  observer_fold_seeds: 8    # the objective observer's accuracy also averaged over this many assignments of utterances to folds
  responses: null           # folder of jsPsych CSVs of a real experiment (server.py saves them in turing/answers/) to analyse instead
  lipreading:
    response: auto          # auto: GRID's six-slot choices when every transcript is a GRID sentence, else typed words; grid | text
  experiment:               # what participants see (the export's config.json)
    title: A video study
    information: "<p>You will watch short videos of a talker and answer a question about each. It takes about 10 minutes. Taking part is voluntary: you may stop at any time by closing this page. Your answers are stored without your name.</p>"
    consent: I have read the information above and agree to take part.
    instructions:
      single: "You will see short videos of a talker, one at a time. Some are real recordings, some are synthetic. After each video press R if you think it is real, S if you think it is synthetic."
      fast: "You will see short videos of a talker, one after another without pauses. Some are real, some are synthetic. While each video plays press R (real) or S (synthetic) as fast as you can."
      double: "You will see pairs of videos of the same sentence: one is a real recording, one is synthetic. After the second video press 1 if the first was real, 2 if the second was real."
      lipreading: "You will see short silent videos of a talker saying a sentence. After each video, report the words you think the talker said."
    practice: 2             # practice utterances (held-out ones rendered beyond the test's; fewer if fewer are left)
    attention_checks: 2     # instructed key presses per trial list
    max_attention_failures: 0  # the exclusion rule: a subject who fails more checks is left out of the analysis
    completion_code: null   # shown on the last page (e.g. the study's Prolific completion code)
    completion_url: null    # where the last page leads (e.g. https://app.prolific.com/submissions/complete?cc=CODE)
  power:                    # sample size: subjects needed per paradigm (two-sided t-tests over subjects)
    accuracy: 0.6           # Turing tests: a true % correct to detect against 50 %
    difference: 0.15        # lipreading: a word-accuracy difference, real minus synthetic, to detect
    power: 0.8
    alpha: 0.05
  node_modules: node_modules

report:
  contact_sheet:
    utterances: 8           # rows of the contact sheet
    frames_per_utterance: 5

sweeps:                     # snakemake sweeps: the thesis' open questions (chapter 10); docs/sweeps.md
  prototypes: [16, 30, 46, 64, 96]   # values of prototypes.count
  corpus_size: [5, 10, 22]  # values of mmm.training_utterances (GRID: 40, 75, 150, 270), the same held out at each
  profile: null             # the points' nested runs: null: this machine; profiles/slurm: the cluster
