"""Benchmark of the text front end on a trained corpus; prints the figures.

    .venv/bin/python benchmarks/say.py [--corpus grid_s1] [--real 10]

Renders 10 new GRID-grammar sentences and 5 free sentences with words outside GRID's
vocabulary (eSpeak NG's voice, `snakemake say` with those sentences as render.say), then
measures each video with the lip-sync stage's dlib landmarks: the inner-lip opening per frame
against the audio's energy envelope (RMS over the frame's 40 ms, in dB), as the correlation at
zero lag and the lag (±5 frames) of best correlation; and the opening's standard deviation. The
same figures for real held-out clips of the corpus (their frames and audio) stand beside them.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
import yaml

from speechmorph import media
from speechmorph.artifacts import IngestedUtterance, SaidSentence
from speechmorph.lipsync import measures
from speechmorph.lipsync.landmarks import LandmarkDetector
from speechmorph.split import holdout_ids

REPO = Path(__file__).resolve().parents[1]
GRID_SENTENCES = ["place red by k nine again", "lay white with q one now", "bin green in u eight please",
                  "set blue at z zero soon", "place green with d five again", "lay red at v six please",
                  "set white in j four now", "bin blue by c seven soon", "place white at y three again",
                  "lay green by e two please"]
FREE_SENTENCES = ["the quick brown fox jumps over the lazy dog", "hello world, this is a test",
                  "speechmorph animates a videorealistic talking head", "grindelwald has zany xylophones",
                  "please pass the marmalade before breakfast"]


def energy_db(audio: np.ndarray, rate: int, frames: int, fps: float) -> np.ndarray:
    """RMS (dB) of mono ``audio`` over each video frame's 1 / fps seconds."""
    step = rate / fps
    out = []
    for t in range(frames):
        seg = audio[int(t * step): int((t + 1) * step)]
        out.append(10 * np.log10(np.mean(seg ** 2) + 1e-10) if seg.size else -100.0)
    return np.array(out)


def measure(frames, audio: np.ndarray, rate: int, fps: float, detector: LandmarkDetector) -> dict:
    lm = detector.clip(frames)
    opening = measures.opening(measures.normalise(lm, measures.canonical_rigid(lm)))
    energy = energy_db(audio, rate, len(opening), fps)
    ok = ~np.isnan(opening)
    r0, lag, r_best = measures.lagged_correlation(energy[ok], opening[ok], 5)
    return {"r0": r0, "lag": lag, "r_best": r_best, "opening_std": float(np.nanstd(opening)), "frames": len(opening)}


def render(corpus: str, names: dict[str, str]) -> Path:
    cfg = yaml.safe_load((REPO / "params.yaml").read_text())
    cfg = {**cfg, **yaml.safe_load((REPO / "configs" / f"{corpus}.yaml").read_text())}
    results = REPO / "results" / cfg["corpus"]["name"]
    with tempfile.TemporaryDirectory() as tmp:
        request = Path(tmp) / "say.yaml"
        request.write_text(yaml.safe_dump({"render": {"say": [{"name": n, "text": t} for n, t in names.items()]}}))
        subprocess.run([sys.executable, "-m", "snakemake", "say", "--cores", "all", "--workflow-profile",
                        "profiles/default", "--configfile", f"configs/{corpus}.yaml", str(request),
                        "--allowed-rules", "say_speech", "render_say", "choose_background", "say", "--quiet", "rules"],
                       cwd=REPO, check=True)
    return results


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--corpus", default="grid_s1")
    ap.add_argument("--real", type=int, default=10, help="real held-out clips measured beside the renders")
    args = ap.parse_args()
    names = {f"bench_grid_{i}": t for i, t in enumerate(GRID_SENTENCES)}
    names |= {f"bench_free_{i}": t for i, t in enumerate(FREE_SENTENCES)}
    results = render(args.corpus, names)
    detector = LandmarkDetector()
    rows = {}
    for name, text in names.items():
        said = SaidSentence.of(results, name=name)
        audio, rate = media.read_wav(said.speech)
        rows[name] = measure(media.iter_frames(said.video), audio[0], rate, 25, detector) | {"text": text}
    ids = sorted(holdout_ids([d.name for d in IngestedUtterance.every(results)], 10))[: args.real]
    real = {}
    for uid in ids:
        ingest = IngestedUtterance.of(results, uid=uid)
        audio, rate = media.read_wav(ingest.audio_16k)
        real[uid] = measure(media.iter_frames(ingest.frames), audio[0], rate, ingest.record["fps"], detector)
    real_std = np.mean([r["opening_std"] for r in real.values()])
    print(f"{'clip':16s} {'frames':>6s} {'r(0)':>6s} {'lag':>4s} {'r(best)':>7s} {'ampl.':>6s}  text")
    for name, r in {**rows, **{f"real {u}": r for u, r in real.items()}}.items():
        print(f"{name:16s} {r['frames']:6d} {r['r0']:6.3f} {r['lag']:4d} {r['r_best']:7.3f} "
              f"{r['opening_std'] / real_std:6.2f}  {r.get('text', '')}")
    for label, group in (("GRID grammar", [r for n, r in rows.items() if "grid" in n]),
                         ("free", [r for n, r in rows.items() if "free" in n]), ("real", list(real.values()))):
        print(f"mean {label:13s} r(0) {np.mean([r['r0'] for r in group]):.3f}  median lag "
              f"{np.median([r['lag'] for r in group]):+.0f}  r(best) {np.mean([r['r_best'] for r in group]):.3f}  "
              f"amplitude {np.mean([r['opening_std'] for r in group]) / real_std:.2f} of the real clips'")


if __name__ == "__main__":
    main()
