# Lip-sync evaluation by facial landmarks (dlib 68 points): the real held-out clips (and the
# same clips through the renders' encoder: the ceiling), the re-synthesised and the
# from-audio renders of both articulation methods; the lip sync and mouth appearance (teeth,
# sharpness, lip colour, frame-to-frame change) in one table, metrics and figures.

LIPSYNC_DIR = f"{RESULTS}/lipsync"
#: Clip set name -> a function of no argument giving its videos.
LIPSYNC_SETS = {
    **{f"heldout_{m}": (lambda m=m: [heldout_renders(m)]) for m in METHODS},
    **{f"from_audio_{m}": (lambda m=m: expand(rules.render_from_audio.output.renders, method=[m])) for m in METHODS},
}


rule lipsync_real_landmarks:
    input:
        videos=lambda wc: expand(IngestedUtterance.pattern(RESULTS), uid=real_clip_ids()),
        reencoded=lambda wc: expand(rules.encode_real_clip.output.video, uid=real_clip_ids()),
    output:
        landmarks=f"{LIPSYNC_DIR}/landmarks/real.npz",
        reencoded=f"{LIPSYNC_DIR}/landmarks/reencoded.npz",
        appearance=f"{LIPSYNC_DIR}/appearance/real.npz",
        reencoded_appearance=f"{LIPSYNC_DIR}/appearance/reencoded.npz",
    log:
        f"{RESULTS}/logs/lipsync/landmarks_real.log",
    benchmark:
        benchmark_of("lipsync_real_landmarks")
    priority: 5  # above the renders': the landmarks lead to the run's last jobs (evaluate_lipsync)
    conda:
        ENV
    threads: 1
    resources:
        mem_mb=1000,
    params:
        code=code_digest("lipsync_real_landmarks.py"),
    script:
        "../scripts/lipsync_real_landmarks.py"


rule lipsync_landmarks:
    input:
        videos=lambda wc: LIPSYNC_SETS[wc.clips](),
    output:
        landmarks=f"{LIPSYNC_DIR}/landmarks/{{clips}}.npz",
        appearance=f"{LIPSYNC_DIR}/appearance/{{clips}}.npz",
    log:
        f"{RESULTS}/logs/lipsync/landmarks_{{clips}}.log",
    benchmark:
        benchmark_of("lipsync_landmarks", "clips")
    wildcard_constraints:
        clips="|".join(LIPSYNC_SETS),
    priority: 5  # above the renders': the landmarks lead to the run's last jobs (evaluate_lipsync)
    conda:
        ENV
    threads: 1
    resources:
        mem_mb=1000,
    params:
        code=code_digest("lipsync_landmarks.py"),
    script:
        "../scripts/lipsync_landmarks.py"


rule evaluate_lipsync:
    input:
        **{name: f"{LIPSYNC_DIR}/landmarks/{name}.npz" for name in LIPSYNC_SETS},
        **{f"{name}_appearance": f"{LIPSYNC_DIR}/appearance/{name}.npz" for name in LIPSYNC_SETS},
        real=rules.lipsync_real_landmarks.output.landmarks,
        reencoded=rules.lipsync_real_landmarks.output.reencoded,
        real_appearance=rules.lipsync_real_landmarks.output.appearance,
        reencoded_appearance=rules.lipsync_real_landmarks.output.reencoded_appearance,
        background=rules.choose_background.output.background,
    output:
        table=f"{RENDER_DIR}/lipsync_table.md",
        metrics=f"{RESULTS}/metrics/lipsync.json",
        figure=report(f"{RESULTS}/report/lipsync_openings.png", caption="../report/lipsync.rst", category="Rendering"),
    log:
        f"{RESULTS}/logs/lipsync/evaluate_lipsync.log",
    conda:
        ENV
    params:
        max_lag=5,
        sets=["real", "reencoded", *LIPSYNC_SETS],
        corpus_name=CORPUS["name"],
        code=code_digest("evaluate_lipsync.py"),
    script:
        "../scripts/evaluate_lipsync.py"


rule plot_mouth_detail:
    input:
        landmarks=rules.lipsync_real_landmarks.output.landmarks,
        appearance=rules.lipsync_real_landmarks.output.appearance,
        utterances=lambda wc: expand(IngestedUtterance.pattern(RESULTS), uid=rendered_ids()),
        thesis=heldout_renders("thesis"),
        default=heldout_renders("default"),
    output:
        figure=report(f"{RESULTS}/report/mouth_detail.png", caption="../report/mouth_detail.rst", category="Rendering"),
    log:
        f"{RESULTS}/logs/lipsync/plot_mouth_detail.log",
    conda:
        ENV
    params:
        corpus_name=CORPUS["name"],
        code=code_digest("plot_mouth_detail.py"),
    script:
        "../scripts/plot_mouth_detail.py"


rule lipsync:
    input:
        rules.evaluate_lipsync.output,
        rules.plot_mouth_detail.output,


dvc_stage(
    "lipsync",
    rules=["lipsync_real_landmarks", "lipsync_landmarks", "evaluate_lipsync", "plot_mouth_detail"],
    params=["seed", "articulation"],
    after=["render"],
)
