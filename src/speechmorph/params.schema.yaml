$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  speechmorph parameters (params.yaml). Every key is documented here with its
  thesis default; unknown keys are errors, so a typo fails before any job runs.
type: object
additionalProperties: false
required: [seed, corpus]
properties:
  seed:
    type: integer
    minimum: 0
    default: 20020606
    description: Seeds every random choice of the pipeline; same seed, same numbers.

  results:
    type: [string, "null"]
    default: null
    description: "The folder outputs land in, relative to the repository; null: results/<corpus.name>. The sweeps set it for their points (results/<corpus>/sweeps/<sweep>/<value>)."

  corpus:
    description: "The talker's recordings: where they are, their layout and what counts as bad input."
    type: object
    additionalProperties: false
    required: [name, kind]
    properties:
      name:
        type: string
        pattern: "^[A-Za-z0-9_.-]+$"
        description: Results land in results/<name>/.
      kind:
        enum: [synthetic, grid, folder]
        description: >
          synthetic: the built-in generator with ground truth; grid: GRID layout
          (video/<id>.mpg, align/<id>.align); folder: <id>.{mp4,mov,mkv,avi,mpg} with
          <id>.txt and optionally <id>.TextGrid.
      path:
        type: [string, "null"]
        default: null
        description: Corpus folder for grid and folder kinds, relative to the repository.
      ids:
        type: [array, string, "null"]
        items: {type: string}
        default: null
        description: >
          Ingest only these ids: a list, or a file with one id per line (a sha256sum
          listing such as GRID's SHA256SUMS also works). null: every utterance found.
      fps:
        type: number
        exclusiveMinimum: 0
        default: 25
        description: Frame rate of the corpus; a clip at another rate is bad input.
      min_frames:
        type: integer
        minimum: 1
        default: 10
        description: >
          A clip with fewer video frames is bad input (too short to model a mouth movement:
          10 frames are 0.4 s at 25 fps).
      shard_size:
        type: integer
        minimum: 1
        default: 12
        description: >
          Utterances per job of the per-utterance steps (ingest, alignment, head motion,
          stabilization, synthetic generation); a changed utterance redoes its shard.
      on_error:
        enum: [fail, skip]
        default: fail
        description: >
          fail: the first bad utterance stops the run with its file and reason;
          skip: bad utterances are left out and listed in the validation report.
      fetch:
        description: "Download the corpus before the run (off by default: GRID s1 is read from ../shared)."
        type: object
        additionalProperties: false
        default: {}
        properties:
          enabled: {type: boolean, default: false, description: Fetch the corpus into corpus.path first.}
          source:
            type: [string, "null"]
            default: null
            description: A folder in the corpus layout, a file:// URL, or an http(s) base URL of archives.
          archives:
            type: array
            items: {type: string}
            default: []
            description: Archive names (zip, tar, tar.gz) under source to download and unpack; empty for a folder source.
          checksums:
            type: [string, "null"]
            default: null
            description: sha256sum listing (paths relative to the corpus folder) every fetched file must match.
      synthetic:
        description: "The built-in synthetic talker (a face with ground-truth motion and articulation)."
        type: object
        additionalProperties: false
        default: {}
        properties:
          n_utterances: {type: integer, minimum: 1, default: 24, description: Number of utterances generated.}
          height: {type: integer, minimum: 96, default: 240, description: Frame height (px).}
          width: {type: integer, minimum: 80, default: 200, description: Frame width (px).}
          audio_rate: {type: integer, minimum: 8000, default: 16000, description: Audio sample rate (Hz).}
          noise_sigma: {type: number, minimum: 0, default: 0.008, description: Sensor noise standard deviation on the 0-1 intensity scale.}
          head_motion_px: {type: number, minimum: 0, default: 1.5, description: Typical head translation (px); rotation and scale scale with it.}
          blink_rate_hz: {type: number, minimum: 0, default: 0.3, description: Mean rate of eye blinks (1/s).}
          mix:
            type: object
            additionalProperties: false
            default: {}
            description: Relative frequencies of 1-syllable words, 2-syllable words and sentences (thesis ch. 4).
            properties:
              one_syllable: {type: number, minimum: 0, default: 0.35, description: Share of 1-syllable words.}
              two_syllable: {type: number, minimum: 0, default: 0.35, description: Share of 2-syllable words.}
              sentence: {type: number, minimum: 0, default: 0.30, description: Share of sentences.}

  align:
    type: object
    additionalProperties: false
    default: {}
    description: Phone alignment (5.1).
    properties:
      dictionary_extra: {type: [string, "null"], default: null, description: "Pronunciation file for words the CMU dictionary lacks: 'word PH ON ES' per line."}

  masks:
    type: object
    additionalProperties: false
    default: {}
    description: Head, mouth, eye and background masks (figure 5-1).
    properties:
      source:
        enum: [auto, files]
        default: auto
        description: auto derives the masks from the corpus; files reads them from masks.files.
      files:
        type: [object, "null"]
        default: null
        additionalProperties: false
        required: [head, mouth, eyes, background]
        properties:
          head: {type: string, description: The head mask image (white inside).}
          mouth: {type: string, description: The mouth mask image.}
          eyes: {type: string, description: The eyes mask image.}
          background: {type: string, description: The background mask image.}
        description: Image files (non-zero inside) of the four masks on the reference frame, when masks.source is files.
      feather_px: {type: number, minimum: 0, default: 4, description: Width (px) over which mask edges are blurred.}
      utterances: {type: integer, minimum: 1, default: 40, description: Utterances (evenly spread) whose motion locates the mouth and eyes.}

  stabilize:
    type: object
    additionalProperties: false
    default: {}
    description: Head-movement normalisation (5.2).
    properties:
      flow_backend: {enum: [dis, ilk], default: dis, description: "dis: OpenCV DIS (fast); ilk: scikit-image iterative Lucas-Kanade (coarse to fine, slower)."}
      crop_margin_px: {type: [integer, "null"], minimum: 0, default: null, description: Pixels cropped on every side after warping; null chooses it from the largest measured corner motion.}
      metric_every: {type: integer, minimum: 1, default: 5, description: Residual head motion is measured on every n-th frame of the corpus.}
      metric_phases: {type: integer, minimum: 1, default: 3, description: "Each utterance measures one share in k of those frames: every (n k)-th frame, from a phase in [0, k) set by the CRC-32 of its id (1: every n-th frame of every utterance)."}
      correspondences: {enum: [dense, sparse], default: dense, description: "How the tracker finds its grid points in a frame. dense: the dense optical flow (flow_backend) of the window around them (the thesis' way); sparse: pyramidal Lucas-Kanade at the points alone (about 2x faster tracking, a little less accurate)."}
      tracking_flow_scale: {type: integer, minimum: 0, maximum: 3, default: 1, description: "With flow_backend dis, the finest pyramid level of the tracking flow (correspondences dense): 0 full resolution, 1 half (about 2x faster head tracking on GRID; residual within an utterance 0.27 px against 0.26). The registration to the reference and the residual measure use full-resolution flow."}
      track_every: {type: integer, minimum: 1, default: 2, description: "The head is tracked on frames 0, n, 2n, ... and the last; the poses of the frames between two tracked ones are interpolated (the homographies' entries, linearly) unless the head moved more than retrack_above_px between them (1: every frame tracked). On GRID 2 halves the tracking's flows, the residual within an utterance 0.2753 px against 0.2709 (docs/preprocessing.md)."}
      retrack_above_px: {type: number, minimum: 0, default: 2.0, description: "With track_every above 1: when the two tracked poses move a corner of the rigid region's window more than this (px) apart, the frames between them are tracked too instead of interpolated."}
      refine_iterations: {type: integer, minimum: 1, default: 1, description: "Flow + residual homography passes per frame, each starting from the last pose (the first from the previous frame's)."}
      max_jump_share: {type: number, exclusiveMinimum: 0, default: 0.05, description: "A fit moving the head box by more than this share of the smaller frame side from the previous frame is implausible: the tracker retries from the identity, then keeps the previous pose."}

  mmm:
    type: object
    additionalProperties: false
    default: {}
    description: The image region the MMM models, and the utterances held out of it (chapter 6).
    properties:
      region: {enum: [mouth, face], default: mouth, description: "mouth: the box around the mouth mask (the thesis: the MMM 'need only be performed on the region around the mouth'); face: around the head mask."}
      region_grow: {type: number, minimum: 0, default: 0.25, description: The box grows by this share of its size on every side.}
      holdout_every: {type: integer, minimum: 1, default: 10, description: "Every n-th utterance (sorted ids) is kept out of PCA, prototype selection and trajectory training, and used to measure reconstruction and rendering (at least one must be held out)."}
      training_utterances: {type: [integer, "null"], minimum: 1, default: null, description: "null: every training utterance (those not held out) trains the MMM, the trajectory models and the texture; n: only a seeded subset of n of them (nested: with the same seed a smaller subset lies inside every larger one; the held-out set does not change; it always holds the reference frame's utterance and a given render.background). The corpus-size sweep sets it."}

  pca:
    type: object
    additionalProperties: false
    default: {}
    description: EM-PCA (6.2.1).
    properties:
      components: {type: integer, minimum: 1, default: 15, description: D, the number of principal components.}
      em_iterations: {type: integer, minimum: 1, default: 10, description: Iterations of the EM algorithm.}
      validation_frames: {type: integer, minimum: 2, default: 1500, description: EM-PCA is compared with exact PCA (SVD) on this many training frames.}

  prototypes:
    type: object
    additionalProperties: false
    default: {}
    description: k-means prototypes (6.2.2).
    properties:
      count: {type: integer, minimum: 2, default: 46, description: N, the number of prototypes.}

  flows:
    type: object
    additionalProperties: false
    default: {}
    description: Corpus graph and Dijkstra flows (6.2.3).
    properties:
      neighbours: {type: integer, minimum: 1, default: 20, description: k nearest neighbours of the corpus graph.}
      flow_backend: {enum: [dis, ilk], default: dis, description: "Optical flow between neighbouring region images (see stabilize.flow_backend)."}

  analysis:
    type: object
    additionalProperties: false
    default: {}
    description: Analysis of every corpus frame (6.4) and its evaluation.
    properties:
      shards: {type: integer, minimum: 1, default: 4, description: The corpus frames are analysed in this many parallel jobs.}
      beta_solver: {enum: [active_set, cvxpy], default: active_set, description: "QP 6.11: active_set (exact, fast) or cvxpy with CLARABEL (the reference)."}
      candidates: {type: [integer, "null"], minimum: 1, default: null, description: "null: every corpus frame's QP 6.11 runs over all N prototypes warped to its shape (the thesis); k: over the previous frame's β support (same utterance) and the k prototypes of largest α only, the other β 0: fewer warps per frame (speechmorph/mmm/candidates.py)."}
      evaluate_every: {type: integer, minimum: 1, default: 3, description: Reconstruction is measured on every n-th frame of the held-out utterances.}
      solver_check_frames: {type: integer, minimum: 0, default: 50, description: Frames on which the default QP solver is compared with cvxpy.}

  synthesis:
    type: object
    additionalProperties: false
    default: {}
    description: MMM synthesis (6.3, chapter 9).
    properties:
      top_k_beta: {type: integer, minimum: 1, default: 10, description: "Prototypes warped per synthesized frame: the K largest β, renormalised (chapter 9)."}

  trajectory:
    type: object
    additionalProperties: false
    default: {}
    description: Trajectory synthesis and training (chapter 7).
    properties:
      lambda: {type: [number, "null"], exclusiveMinimum: 0, default: null, description: "The regulariser of 7.6 used by the final models and rendering; null: the sweep's optimum."}
      order: {type: [integer, "null"], minimum: 1, default: null, description: "The smoothness order n of 7.5; null: the sweep's optimum."}
      learning_rate: {type: number, exclusiveMinimum: 0, default: 1.0e-5, description: "eta of 7.13-7.14."}
      iterations: {type: integer, minimum: 0, default: 10, description: Passes of online gradient descent over the training utterances.}
      sweep:
        type: object
        additionalProperties: false
        default: {}
        description: "The cross-validated lambda x order grid (one Snakemake job per point)."
        properties:
          lambdas: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 1, default: [1, 10, 100, 1000, 10000], description: The regularization weights λ of the grid.}
          orders: {type: array, items: {type: integer, minimum: 1}, minItems: 1, default: [1, 2, 3, 4], description: The smoothness orders of the grid (the derivative penalised).}
          folds: {type: integer, minimum: 2, default: 5, description: K folds over the training utterances.}

  articulation:
    type: object
    additionalProperties: false
    default: {}
    description: "How phones drive the mouth. thesis: the thesis-exact path; default: phone models in the flow-shape space (see src/speechmorph/trajectory/articulator.py)."
    properties:
      method: {enum: [thesis, default], default: default, description: "The method of on-request renders and the Turing stimuli; held-out renders and the tables use both."}
      shape_dims: {type: integer, minimum: 1, default: 6, description: "Principal components of the flow field (whitened) that the default's phone models live in."}
      appearance_dims: {type: integer, minimum: 0, default: 6, description: "The region's first EM-PCA coefficients that join the shape in the default's space (at most pca.components)."}
      session_normalise: {type: boolean, default: true, description: "Model each utterance relative to its own mean (its recording session) and render relative to the background's session; false: relative to the mean of all training utterances."}
      states: {type: integer, minimum: 1, default: 3, description: "Sub-phone states per phone segment in the context-dependent labels."}
      model: {enum: [context, window], default: window, description: "The default's trajectory model over its context-dependent labels (states, min_frames): Gaussians with 7.6, or a ridge regression from the labels of the frames around each frame (window_frames, window_ridge; src/speechmorph/trajectory/window.py)."}
      window_frames: {type: integer, minimum: 0, default: 3, description: "Half-width w (frames) of the window regression's phone window t - w .. t + w."}
      window_ridge: {type: number, exclusiveMinimum: 0, default: 1.0, description: "Ridge penalty of the window regression."}
      min_frames: {type: integer, minimum: 1, default: 30, description: "Training frames a context-dependent label needs; rarer labels back off to less specific ones."}
      global_variance: {type: number, minimum: 0, default: 0.0, description: "Strength s of the global-variance compensation (Toda & Tokuda 2007): deviations scaled by 1 + s (g - 1), g the ratio of analysed to synthesised standard deviations; 0: none, 1: the plain compensation, 2: also the MMM's own under-articulation (configs/grid_s1.yaml). Larger s opens the mouth wider and raises the articulation error."}
      beta_neighbours: {type: integer, minimum: 1, default: 8, description: "beta is the mean beta of this many training frames nearest to the synthesised shape."}
      beta_smooth_frames: {type: number, minimum: 0, default: 0.0, description: "Gaussian smoothing of beta over time (frames)."}

  render:
    type: object
    additionalProperties: false
    default: {}
    description: Noise, compositing and rendering (chapter 8).
    properties:
      noise_images: {type: integer, minimum: 1, default: 200, description: "Frames whose original minus synthetic difference gives the noise model (8.1)."}
      noise_clips: {type: integer, minimum: 1, default: 6, description: "Training utterances whose real frames, against their reconstructions, give the temporal noise model's level and frame-to-frame correlation."}
      noise_level: {type: number, exclusiveMinimum: 0, default: 1.0, description: "articulation.method default, its temporal camera noise: the level, fitted on the cheeks, times this for the whole region (configs/grid_s1.yaml 0.6)."}
      temporal_contrast: {type: number, minimum: 0, default: 0.0, description: "articulation.method default, the rendered clip before the noise: each pixel's deviation from its mean over the clip scaled by 1 + c (the blend of prototypes averages part of the mouth's motion away; configs/grid_s1.yaml 0.2)."}
      synthesis: {enum: [mmm, selection, samples], default: samples, description: "articulation.method default, its mouths: MMM synthesis (6.7) with the camera noise; trajectory-guided sample selection (Wang et al. 2010: real training frames chosen along the trajectory by a Viterbi search and warped to its shape; render/selection.py); or samples: the texture of the training frames nearest the trajectory, from the texture bank (the frames resampled once with Lanczos-4), warped to its shape and combined by a weighted per-pixel median (render/texture.py). The thesis-exact path is always MMM synthesis."}
      samples:
        type: object
        additionalProperties: false
        default: {}
        description: "render.synthesis samples: which training frames texture each output frame (chosen on a validation split of the training utterances, benchmarks/mouth.py)."
        properties:
          candidates: {type: integer, minimum: 1, default: 1, description: "Training frames nearest the trajectory taken per frame."}
          window: {type: integer, minimum: 0, default: 2, description: "Frame t also takes the candidates of frames t - window .. t + window (weighted 1 / (1 + offset)): the median does not jump from frame to frame."}
          query_gain: {type: number, exclusiveMinimum: 0, default: 2.0, description: "The trajectory's deviations from the space's mean are scaled by this to find the candidates (a predicted trajectory is smoother than a real one: its nearest frames open less and show fewer teeth)."}
          session_weight: {type: number, minimum: 0, default: 1.0, description: "Weight of the squared distance between a frame's session mean and the footage's."}
          warp_smoothing: {type: number, minimum: 0, default: 2.0, description: "Standard deviation (px) of a Gaussian that smooths each candidate's displacement to the target shape before it is resampled, so that what the flows cannot follow (the teeth inside the opening lips) moves as a whole instead of being torn; 0: none."}
          rigid_below: {type: number, minimum: 0, default: 0.5, description: "Where the map from the target shape to the reference squeezes areas below this factor (inside the opening lips: the reference's nearly closed lips give them a thin strip, and the flows say nothing there), each candidate's displacement fades to zero, so its pixels keep their place (the upper teeth sit still in stabilized coordinates); 0: off."}
      compositing: {enum: [linear, lanczos], default: lanczos, description: "articulation.method default, the kernel of the compositing warp (bilinear keeps 0.62 of the lips' detail at a sub-pixel shift, Lanczos-4 0.98: FACTS). The thesis-exact path is always bilinear."}
      jaw_gain: {type: number, minimum: 0, default: 1.5, description: "articulation.method default: each background frame's chin is moved with the synthetic mouth by this times the difference of the MMM flows (the synthetic shape's and the background frame's own analysed one) on a band below the mouth mask, fading out down the chin (render/jaw.py); the mouth mask ends below the lower lip, so without it the chin keeps the background's own motion. 0: the chin is kept. The thesis-exact path: 0."}
      selection:
        type: object
        additionalProperties: false
        default: {}
        description: "render.synthesis selection: the search's costs, in the whitened units of the default method's space."
        properties:
          candidates: {type: integer, minimum: 1, default: 40, description: "Nearest training frames considered for each frame."}
          jump_cost: {type: number, minimum: 0, default: 2.0, description: "Cost of not continuing with the next frame of the same training utterance."}
          join_weight: {type: number, minimum: 0, default: 1.0, description: "Weight of the squared distance between the frame that would have followed and the frame taken."}
          session_weight: {type: number, minimum: 0, default: 1.0, description: "Weight of the squared distance between a frame's session mean and the footage's."}
      side_by_side: {type: integer, minimum: 0, default: 3, description: "Held-out utterances written as report/side_by_side_<id>.mp4 (real | thesis-exact | default, with audio)."}
      heldout_utterances: {type: integer, minimum: 1, default: 10, description: "Held-out utterances (the first, sorted) re-synthesised from their alignment onto their own frames and compared with the real video; at least turing.utterances (the Turing test's clips are among them)."}
      background: {type: [string, "null"], default: null, description: "The utterance whose real frames (played forwards then backwards as long as needed) new renders are composited onto; null: the first training utterance."}
      inputs: {type: [string, "null"], default: null, description: "A folder of inputs to render: <name>.TextGrid with a phones tier (and <name>.wav for sound), or <name>.wav with <name>.txt (aligned by pocketsphinx)."}
      say:
        type: array
        default: []
        description: "Sentences to say: render/say/<name>.mp4 of each (targets, not part of `all`; `speechmorph say` writes one)."
        items:
          type: object
          additionalProperties: false
          required: [name, text]
          properties:
            name: {type: string, pattern: "^[A-Za-z0-9_.-]+$", description: "The output's name."}
            text: {type: string, description: "What the talker says (English; words outside the CMU dictionary are pronounced as eSpeak NG says them)."}
            audio: {type: [string, "null"], default: null, description: "The user's own recording of the text (any format FFmpeg reads) instead of eSpeak NG's voice."}
      voice: {type: string, default: en-us, description: "eSpeak NG voice of render.say (espeak-ng --voices)."}
      speech_rate: {type: integer, minimum: 80, maximum: 450, default: 160, description: "eSpeak NG's speaking rate for render.say, words per minute."}

  turing:
    type: object
    additionalProperties: false
    default: {}
    description: Visual Turing tests (chapter 10).
    properties:
      utterances: {type: integer, minimum: 1, default: 16, description: "M: held-out utterances (the first, sorted) whose real and synthetic clips are the stimuli."}
      subjects: {type: integer, minimum: 1, default: 24, description: Per-subject trial lists written for each paradigm.}
      simulated_subjects: {type: integer, minimum: 2, default: 22, description: "Subjects of the simulated run (chance-level answers) whose Table 10.1 the pipeline reports."}
      observer_fold_seeds: {type: integer, minimum: 1, default: 8, description: "The objective observer's accuracy is also given as the mean, min and max over this many assignments of the utterances to its folds (seeds from the params' seed on): one assignment's accuracy on 32 clips moves by a few clips."}
      responses: {type: [string, "null"], default: null, description: "A folder of jsPsych CSV files from a real experiment (server.py saves them in results/<corpus>/turing/answers/); null analyses the simulated run."}
      node_modules: {type: string, default: node_modules, description: "Where `make node_modules` installed jsPsych (relative to the repository)."}
      lipreading:
        description: "The lipreading paradigm: what participants type and how it is scored."
        type: object
        additionalProperties: false
        default: {}
        properties:
          response: {enum: [auto, grid, text], default: auto, description: "The lipreading answer: grid (one word per slot of GRID's grammar), text (typed words, scored by words recognised), auto (grid when every test transcript is a GRID sentence)."}
      experiment:
        type: object
        additionalProperties: false
        default: {}
        description: What the participants of the exported experiment see (its config.json).
        properties:
          title: {type: string, default: A video study, description: Title of the information page.}
          information: {type: string, default: "<p>You will watch short videos of a talker and answer a question about each.</p>", description: "Information for participants (HTML) on the first page, above the consent box."}
          consent: {type: string, default: I have read the information above and agree to take part., description: "The consent statement the participant ticks to go on."}
          instructions:
            description: "What each paradigm's instructions page says."
            type: object
            additionalProperties: false
            default: {}
            properties:
              single: {type: string, default: "After each video press R if you think it is real, S if you think it is synthetic.", description: The single-presentation paradigm's instructions.}
              fast: {type: string, default: "While each video plays press R (real) or S (synthetic) as fast as you can.", description: The fast paradigm's instructions.}
              double: {type: string, default: "After the second video press 1 if the first was real, 2 if the second was real.", description: The double-presentation paradigm's instructions.}
              lipreading: {type: string, default: "After each silent video, report the words you think the talker said.", description: The lipreading paradigm's instructions.}
          practice: {type: integer, minimum: 0, default: 2, description: "Practice utterances: held-out utterances rendered (render.heldout_utterances) beyond the M of the test; fewer if fewer are left."}
          attention_checks: {type: integer, minimum: 0, default: 2, description: "Instructed key presses inserted at seeded places of every trial list."}
          max_attention_failures: {type: integer, minimum: 0, default: 0, description: "The exclusion rule: subjects who fail more attention checks than this are left out of every table."}
          completion_code: {type: [string, "null"], default: null, description: "Shown on the last page (e.g. a Prolific completion code)."}
          completion_url: {type: [string, "null"], default: null, description: "Where the last page leads after saving (e.g. Prolific's https://app.prolific.com/submissions/complete?cc=CODE)."}
      power:
        type: object
        additionalProperties: false
        default: {}
        description: "Sample size: the subjects each paradigm needs (two-sided t-tests over subjects), and a real run's achieved power."
        properties:
          accuracy: {type: number, exclusiveMinimum: 0.5, exclusiveMaximum: 1, default: 0.6, description: "Turing tests: a true % correct (as a share) to detect against 50 %."}
          difference: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.15, description: "Lipreading: a word-accuracy difference (a share), real minus synthetic, to detect."}
          power: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, default: 0.8, description: The power wanted.}
          alpha: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, default: 0.05, description: The tests' significance level.}

  report:
    description: "Report figures."
    type: object
    additionalProperties: false
    default: {}
    properties:
      contact_sheet:
        description: "The corpus contact sheet (one frame of each of the first utterances)."
        type: object
        additionalProperties: false
        default: {}
        properties:
          utterances: {type: integer, minimum: 1, default: 8, description: Utterances (rows) on the contact sheet.}
          frames_per_utterance: {type: integer, minimum: 1, default: 5, description: Frames per row.}

  sweeps:
    description: "`snakemake sweeps`: the thesis' two open questions (chapter 10) as runs of the MMM stage onward, one per value, each in results/<corpus>/sweeps/<sweep>/<value>/ reusing the run's corpus, alignment, masks and stabilization (docs/sweeps.md)."
    type: object
    additionalProperties: false
    default: {}
    properties:
      prototypes: {type: array, items: {type: integer, minimum: 2}, default: [16, 30, 46, 64, 96], description: "Values of prototypes.count (N): does videorealism keep rising beyond the thesis' 46?"}
      corpus_size: {type: array, items: {type: integer, minimum: 1}, default: [5, 10, 22], description: "Values of mmm.training_utterances: how does performance change with the size of the corpus? Every size is evaluated on the same held-out utterances."}
      profile: {type: [string, "null"], default: null, description: "The Snakemake workflow profile of the points' nested runs: null: this machine's cores (the points one after another); e.g. profiles/slurm: every point's jobs go to the cluster. It changes where the points run, not what they compute: no point reruns for it."}
