# Turing stage (thesis chapter 10): real and synthetic clips of M held-out utterances,
# per-subject trial lists for the three Turing paradigms and the lipreading test, a jsPsych
# experiment folder (consent, media check, practice, attention checks, completion code) and its
# JATOS archive with the answer key kept apart, Table 10.1 and the intelligibility table (from a
# simulated run, or a real experiment's CSVs), and an objective observer of the encoded clips of
# every held-out utterance rendered.

TURING = config["turing"]
TURING_DIR = f"{RESULTS}/turing"
#: What the export does not read of turing.experiment: the practice utterances arrive as ids, and the
#: exclusion rule is the analysis'.
ANALYSIS_ONLY = ("practice", "max_attention_failures")

#: A real experiment's response CSVs (turing.responses), analysed instead of the simulated run.
TURING_RESPONSES = sorted(str(p) for p in Path(TURING["responses"]).glob("*.csv")) if TURING["responses"] else []
if TURING["responses"] and not TURING_RESPONSES:
    raise WorkflowError(f"params: turing.responses: no CSV files in {TURING['responses']}")


rule encode_real_clip:
    input:
        utterance=IngestedUtterance.pattern(RESULTS),
    output:
        video=f"{TURING_DIR}/real/{{uid}}.mp4",
    log:
        f"{RESULTS}/logs/turing/real/{{uid}}.log",
    conda:
        ENV
    params:
        code=code_digest("encode_real_clip.py"),
    script:
        "../scripts/encode_real_clip.py"


rule export_turing:
    input:
        real=lambda wc: expand(rules.encode_real_clip.output.video, uid=turing_ids()),
        synthetic=heldout_renders(METHOD),
        thesis=heldout_renders("thesis"),
        practice_real=lambda wc: expand(rules.encode_real_clip.output.video, uid=practice_ids()),
        media_check=lambda wc: expand(rules.encode_real_clip.output.video, uid=background_uid()),
        utterances=lambda wc: expand(
            IngestedUtterance.pattern(RESULTS), uid=[*turing_ids(), *practice_ids(), background_uid()]
        ),
        region=rules.extract_region.output.region,  # the checkpoint the utterances come from
        node_modules=f"{TURING['node_modules']}/.installed",
    output:
        export=directory(f"{TURING_DIR}/export"),
    log:
        f"{RESULTS}/logs/turing/export_turing.log",
    conda:
        ENV
    params:
        uids=turing_ids,
        practice_uids=practice_ids,
        media_check_uid=lambda wc: background_uid(),
        subjects=TURING["subjects"],
        experiment=pick(TURING["experiment"], *(k for k in TURING["experiment"] if k not in ANALYSIS_ONLY)),
        lipreading=canonical(TURING["lipreading"]),
        seed=config["seed"],
        code=code_digest("export_turing.py"),
    script:
        "../scripts/export_turing.py"


# Table 10.1, and the objective observer on the encoded clips of every held-out utterance rendered
# (rendered_ids()), with the landmarks and mouth appearance of the lip-sync stage.
rule analyze_turing:
    input:
        **{m: heldout_renders(m) for m in METHODS},
        **{f"{m}_landmarks": f"{LIPSYNC_DIR}/landmarks/heldout_{m}.npz" for m in METHODS},
        **{f"{m}_appearance": f"{LIPSYNC_DIR}/appearance/heldout_{m}.npz" for m in METHODS},
        export=rules.export_turing.output.export,
        region=rules.extract_region.output.region,
        responses=TURING_RESPONSES,
        real=lambda wc: expand(rules.encode_real_clip.output.video, uid=rendered_ids()),
        real_landmarks=rules.lipsync_real_landmarks.output.reencoded,
        real_appearance=rules.lipsync_real_landmarks.output.reencoded_appearance,
    output:
        metrics=f"{RESULTS}/metrics/turing.json",
        table=report(f"{RESULTS}/report/table_10-1.md", caption="../report/table_10-1.rst", category="Turing tests"),
        intelligibility=report(
            f"{RESULTS}/report/table_intelligibility.md",
            caption="../report/table_intelligibility.rst",
            category="Turing tests",
        ),
        simulated=directory(f"{TURING_DIR}/simulated"),
    log:
        f"{RESULTS}/logs/turing/analyze_turing.log",
    conda:
        ENV
    threads: 1
    resources:
        mem_mb=1000,
    params:
        uids=turing_ids,
        turing=pick(
            TURING, "simulated_subjects", "power", "experiment.attention_checks", "experiment.max_attention_failures"
        ),
        methods=METHODS,
        method=METHOD,
        fold_seeds=TURING["observer_fold_seeds"],
        seed=config["seed"],
        code=code_digest("analyze_turing.py"),
    script:
        "../scripts/analyze_turing.py"


rule turing:
    input:
        rules.export_turing.output,
        rules.analyze_turing.output,


dvc_stage(
    "turing",
    rules=["encode_real_clip", "export_turing", "analyze_turing"],
    params=["seed", "turing"],
    after=["render", "lipsync"],
    extra=["package.json", "package-lock.json"],
)
