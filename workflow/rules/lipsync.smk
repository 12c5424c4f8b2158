# Lip-sync evaluation by facial landmarks (dlib 68 points): the real held-out clips (and the
# same clips through the renders' encoder: the ceiling), the re-synthesised and the
# from-audio renders of both articulation methods; the table, metrics and figure.

LIPSYNC_DIR = f"{RESULTS}/lipsync"
#: Clip set name -> a function of no argument giving its videos.
LIPSYNC_SETS = {**{f"heldout_{m}": (lambda m=m: expand(rules.render_heldout.output.video, method=[m], uid=rendered_ids()))
                   for m in METHODS},
                **{f"from_audio_{m}": (lambda m=m: expand(rules.render_from_audio.output.renders, method=[m]))
                   for m in METHODS}}


rule lipsync_real_landmarks:
    input:
        videos=lambda wc: expand(IngestedUtterance.pattern(RESULTS), uid=heldout_ids()),
    output:
        landmarks=f"{LIPSYNC_DIR}/landmarks/real.npz",
        reencoded=f"{LIPSYNC_DIR}/landmarks/reencoded.npz",
    params:
        fps=CORPUS["fps"],
        code=code_digest("lipsync_real_landmarks.py"),
    threads: 1
    resources:
        mem_mb=1000,
    log:
        f"{RESULTS}/logs/lipsync/landmarks_real.log",
    benchmark:
        benchmark_of("lipsync_real_landmarks")
    conda:
        ENV
    script:
        "../scripts/lipsync_real_landmarks.py"


rule lipsync_landmarks:
    input:
        videos=lambda wc: LIPSYNC_SETS[wc.clips](),
    output:
        landmarks=f"{LIPSYNC_DIR}/landmarks/{{clips}}.npz",
    params:
        fps=CORPUS["fps"],
        code=code_digest("lipsync_landmarks.py"),
    wildcard_constraints:
        clips="|".join(LIPSYNC_SETS),
    threads: 1
    resources:
        mem_mb=1000,
    log:
        f"{RESULTS}/logs/lipsync/landmarks_{{clips}}.log",
    benchmark:
        benchmark_of("lipsync_landmarks", "clips")
    conda:
        ENV
    script:
        "../scripts/lipsync_landmarks.py"


rule evaluate_lipsync:
    input:
        real=rules.lipsync_real_landmarks.output.landmarks,
        reencoded=rules.lipsync_real_landmarks.output.reencoded,
        **{name: f"{LIPSYNC_DIR}/landmarks/{name}.npz" for name in LIPSYNC_SETS},
    output:
        table=f"{RENDER_DIR}/lipsync_table.md",
        metrics=f"{RESULTS}/metrics/lipsync.json",
        figure=report(f"{RESULTS}/report/lipsync_openings.png", caption="../report/lipsync.rst", category="Rendering"),
    params:
        max_lag=5,
        corpus_name=CORPUS["name"],
        code=code_digest("evaluate_lipsync.py"),
    log:
        f"{RESULTS}/logs/lipsync/evaluate_lipsync.log",
    conda:
        ENV
    script:
        "../scripts/evaluate_lipsync.py"


rule lipsync:
    input:
        rules.evaluate_lipsync.output,


dvc_stage(
    "lipsync",
    rules=["lipsync_real_landmarks", "lipsync_landmarks", "evaluate_lipsync"],
    params=["seed", "articulation"],
    after=["render"],
)
