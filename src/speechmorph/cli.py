"""The ``speechmorph`` command: ``speechmorph say "place blue at f two now" -o out.mp4``,
``speechmorph check results/grid_s1``.

``say`` runs the workflow's ``render/say/<name>.mp4`` target of a trained corpus (only the
speech and render jobs: the models are reused, never retrained) and copies the video to
``--output`` (through a temporary file beside it, renamed into place: a failed copy leaves
nothing under that name). ``--output`` is checked before any work. Calls on one corpus take
turns (a lock file in its ``render/say/``): a second call waits for the first instead of failing.
Run it from the repository (or give ``--repo``).

``check`` compares a finished run's headline figures (``metrics/summary.json``) with the committed
reference (``docs/reference/<corpus>.json``): each figure, the reference, the difference and
whether it is within the figure's tolerance; exit 1 when one moved or is missing. When the run's
renders from audio went onto another background utterance than the reference's, it says so and
how to rerun them onto that one.
"""

from __future__ import annotations

import argparse
import contextlib
import fcntl
import hashlib
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import yaml

from . import config
from .artifacts import Analysis, Articulator, Flows, NoiseModel, PhoneModels, SaidSentence
from .errors import InputError, ParamsError
from .report import reference
from .words import dropped_symbols, normalise
from . import espeak

#: The outputs of the training run that rendering needs (relative to results/<corpus>).
TRAINED = [PhoneModels.PATTERN, Articulator.PATTERN, NoiseModel.PATTERN, Flows.PATTERN, Analysis.PATTERN]
#: The jobs `say` may run.
SAY_RULES = ["say_speech", "render_say", "choose_background", "extract_texture_bank"]


class CliError(Exception):
    """A request the command refuses, with the reason for the user."""


def _parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="speechmorph", description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="command", required=True)
    say = sub.add_parser("say", help="render a sentence as the corpus' talker saying it",
                         description="Render TEXT as the talker of a trained corpus saying it: eSpeak NG's voice "
                                     "(or your recording, --audio) force-aligned, trajectories synthesised by the "
                                     "trained models, the mouth rendered onto the corpus' background sequence; an "
                                     "H.264 + AAC mp4.")
    say.add_argument("text", help="what to say (English; words outside the CMU dictionary are pronounced by eSpeak NG)")
    say.add_argument("-o", "--output", type=Path, required=True, help="the mp4 to write")
    say.add_argument("--corpus", default="synthetic",
                     help="the trained corpus: synthetic (built in, `make all`) or NAME of configs/NAME.yaml")
    say.add_argument("--voice", default="en-us", help="eSpeak NG voice (espeak-ng --voices); default en-us")
    say.add_argument("--rate", type=int, default=espeak.DEFAULT_RATE, help="words per minute; default %(default)s")
    say.add_argument("--audio", type=Path, help="your own recording of TEXT, spoken instead of eSpeak NG's voice")
    say.add_argument("--repo", type=Path, default=Path.cwd(), help="the speechmorph checkout; default: here")
    say.add_argument("--cores", default="all", help="cores for Snakemake; default all")
    chk = sub.add_parser("check", help="compare a run's headline figures with the committed reference",
                         description="Compare RESULTS/metrics/summary.json with docs/reference/<corpus>.json within "
                                     "each figure's tolerance; exit 1 when a figure moved or is missing.")
    chk.add_argument("results", type=Path, help="the run's results folder, e.g. results/grid_s1")
    chk.add_argument("--reference", type=Path,
                     help="the reference file; default docs/reference/<name of RESULTS>.json")
    return ap


def _results(repo: Path, configfiles: list[Path]) -> Path:
    cfg = yaml.safe_load((repo / "params.yaml").read_text())
    for f in configfiles:
        cfg = _merged(cfg, yaml.safe_load(f.read_text()) or {})
    try:
        config.validate(cfg, root=repo)
    except ParamsError as err:
        raise CliError(str(err)) from None
    return repo / "results" / cfg["corpus"]["name"]


def _merged(base: dict, overlay: dict) -> dict:
    return {**base, **{k: _merged(base[k], v) if isinstance(v, dict) and isinstance(base.get(k), dict) else v
                       for k, v in overlay.items()}}


def check_output(path: Path) -> None:
    """Refuse an ``--output`` the video cannot be written to, before any work: a folder, a folder
    that cannot be made, or one that cannot be written in."""
    if path.is_dir():
        raise CliError(f"{path}: is a folder; give the path of the .mp4 to write")
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        with tempfile.NamedTemporaryFile(dir=path.parent, prefix=f".{path.name}.", suffix=".part"):
            pass
    except OSError as err:
        raise CliError(f"{path}: cannot write there ({err.strerror or err})") from None


def deliver(video: Path, path: Path) -> None:
    """Copy ``video`` to ``path`` through a temporary file beside it, renamed into place; on any
    failure (a full disk) the temporary file is removed and ``path`` left as it was."""
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".part")
    try:
        with os.fdopen(fd, "wb") as out, open(video, "rb") as src:
            shutil.copyfileobj(src, out)
            out.flush()
            os.fsync(out.fileno())
        os.replace(tmp, path)
    except OSError as err:
        Path(tmp).unlink(missing_ok=True)
        raise CliError(f"{path}: could not write the video ({err.strerror or err}); nothing was left there") from None


@contextlib.contextmanager
def one_at_a_time(folder: Path):
    """Hold the lock of ``folder`` (a ``.lock`` file in it), waiting for another holder to finish:
    Snakemake refuses two runs in one working folder at once."""
    folder.mkdir(parents=True, exist_ok=True)
    with open(folder / ".lock", "w") as fh:
        try:
            fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            print("speechmorph say: another `speechmorph say` is rendering on this corpus; waiting for it",
                  file=sys.stderr, flush=True)
            fcntl.flock(fh, fcntl.LOCK_EX)
        yield


def say(args) -> Path:
    """Check the request, run the target, copy the video; returns the written path."""
    if not args.text.strip():
        raise CliError("empty text: nothing to say")
    if not normalise(args.text):
        raise CliError(f"no pronounceable word in {args.text!r}")
    check_output(args.output)
    dropped = dropped_symbols(args.text)
    if dropped:
        print(f"speechmorph say: warning: left out {' '.join(dropped)} (not words)", file=sys.stderr)
    if args.audio is not None and not args.audio.is_file():
        raise CliError(f"{args.audio}: no such recording")
    if args.audio is None:
        espeak.check_voice(args.voice)
    repo = args.repo.resolve()
    if not (repo / "Snakefile").is_file():
        raise CliError(f"{repo}: not a speechmorph checkout (no Snakefile); run from it or give --repo")
    configfiles = [] if args.corpus == "synthetic" else [repo / "configs" / f"{args.corpus}.yaml"]
    if configfiles and not configfiles[0].is_file():
        raise CliError(f"--corpus {args.corpus}: no {configfiles[0]}")
    results = _results(repo, configfiles)
    missing = [p for p in TRAINED if not (results / p).exists()]
    if missing:
        train = "make all" if not configfiles else (f".venv/bin/snakemake all --cores all --configfile "
                                                    f"configs/{args.corpus}.yaml --workflow-profile profiles/default")
        raise CliError(f"corpus {args.corpus}: the models are not trained yet ({results / missing[0]} is missing); "
                       f"train them first with `{train}`")
    key = f"{args.text}\0{args.voice}\0{args.rate}\0{args.audio}".encode()
    name = "say_" + hashlib.sha256(key).hexdigest()[:10]
    target = SaidSentence.of(results, name=name).video
    with tempfile.TemporaryDirectory() as tmp:
        request = Path(tmp) / "say.yaml"
        entry = {"name": name, "text": args.text, "audio": str(args.audio.resolve()) if args.audio else None}
        request.write_text(yaml.safe_dump({"render": {"say": [entry], "voice": args.voice,
                                                      "speech_rate": args.rate}}))
        cmd = [sys.executable, "-m", "snakemake", str(target.relative_to(repo)), "--cores", str(args.cores),
               "--workflow-profile", "profiles/default", "--configfile",
               *[str(f) for f in configfiles], str(request), "--allowed-rules", *SAY_RULES, "--quiet", "rules"]
        with one_at_a_time(target.parent):
            proc = subprocess.run(cmd, cwd=repo)
            if proc.returncode == 0:
                deliver(target, args.output)
    if proc.returncode != 0:
        raise CliError(f"the render failed (Snakemake exit {proc.returncode}); its log is under "
                       f"{results / 'logs' / 'render' / 'say'}")
    log = results / "logs" / "render" / "say" / f"{name}.log"
    if log.is_file() and log.read_text().strip():
        print(log.read_text().strip().splitlines()[-1].split(": ", 2)[-1])         # frames and speed
    return args.output


def check(args) -> bool:
    """Print the comparison of a run with its reference; True when every figure is within tolerance."""
    results = args.results
    path = args.reference or reference.REFERENCES / f"{results.resolve().name}.json"
    if not path.is_file():
        raise CliError(f"{path}: no reference to compare {results} with (give --reference)")
    ref = reference.read(path)
    rows = reference.check(reference.run_figures(results), ref)
    print(f"{results} against {path} (commit {ref['commit']}, {ref['machine']})\n")
    print(reference.check_table(rows), end="")
    note = reference.background_note(results, ref)
    if note:
        print(f"\n{note}")
    return all(r["verdict"] == "ok" for r in rows)


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    try:
        if args.command == "check":
            return 0 if check(args) else 1
        out = say(args)
    except (CliError, InputError, espeak.SpeechError) as err:
        print(f"speechmorph {args.command}: {err}", file=sys.stderr)
        return 2
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
