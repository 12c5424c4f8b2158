"""The say jobs: a sentence to speech (eSpeak NG, or the user's own recording) with the
pronunciations its words need, and that speech rendered as the talker saying it.

Per name (:class:`speechmorph.artifacts.SaidSentence`): the speech (16 kHz mono 16-bit), the
text, the pronunciation file the aligner loads (``align.dictionary_extra``'s lines, then
eSpeak's pronunciations of the words the CMU dictionary lacks), and the video.
"""

from __future__ import annotations

import logging
from pathlib import Path

from .. import media
from ..atomic import write_text
from ..errors import InputError
from ..align.aligner import AlignmentFailed, ForcedAligner
from ..align.pronunciations import read_pronunciations
from ..render.stage import Renderer
from ..render.novel import phones_from_audio
from .. import espeak
from . import pronounce

log = logging.getLogger(__name__)


def prepare_speech(entry: dict, *, voice: str, rate: int, extra: Path | None, wav: Path, text_out: Path,
                   dictionary: Path) -> dict:
    """Speech of one ``render.say`` entry (``name``, ``text``, optional ``audio``: the user's
    recording, any format FFmpeg reads), its text and pronunciation file; returns a summary."""
    text = str(entry.get("text") or "").strip()
    if not text:
        raise ValueError(f"render.say {entry.get('name')!r}: empty text: nothing to say")
    aligner = ForcedAligner(read_pronunciations(extra) if extra else None)
    oov = pronounce.missing_pronunciations(text, aligner.knows, voice=voice)
    if entry.get("audio"):
        audio = media.to_mono_16k(entry["audio"])
        if not audio.size or not abs(audio).max() > 0:
            raise ValueError(f"{entry['audio']}: no sound in the recording")
        media.write_wav(wav, audio[None], 16000)
        seconds, source = len(audio) / 16000, str(entry["audio"])
    else:
        seconds, source = espeak.speak(text, wav, voice=voice, rate=rate), f"eSpeak NG voice {voice}, {rate} wpm"
    write_text(text_out, text + "\n")
    pronounce.write_dictionary(dictionary, oov, extra)
    return {"text": text, "seconds": round(seconds, 3), "speech": source, "pronounced_by_espeak": oov}


#: Noise levels (standard deviation, full scale 1) tried in turn for the alignment of speech:
#: eSpeak's voice is noiseless, and pocketsphinx's phone pass failed on 3 of the 15 sentences of
#: benchmarks/say.py as they are; all 15 aligned with -50 dB of noise (0.003) added.
ALIGNMENT_DITHER = (0.0, 0.003, 0.01)


def render_speech(renderer: Renderer, wav: Path, text_file: Path, dictionary: Path, background_dir: Path,
                  background_motion: Path, *, video: Path) -> dict:
    """The prepared speech force-aligned (as a new input is; retried with a little seeded noise
    added for the aligner, :data:`ALIGNMENT_DITHER`) and rendered onto the background sequence."""
    for dither in ALIGNMENT_DITHER:
        try:
            phones = phones_from_audio(Path(wav), transcript=Path(text_file).read_text(), fps=renderer.fps,
                                       dictionary_extra=str(dictionary), transcript_file=Path(text_file),
                                       dither=dither)
            break
        except InputError as err:
            if dither == ALIGNMENT_DITHER[-1] or not isinstance(err.__cause__, AlignmentFailed):
                raise
            log.info("%s: no alignment with noise of std %g added; trying more", wav, dither)
    result = renderer.onto_utterance(phones, background_dir, background_motion, video, audio=media.read_wav(wav))
    return result | {"alignment_dither": dither}
