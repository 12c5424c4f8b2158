"""New render inputs: every bad one gets an error naming its file and the reason."""

import re

import numpy as np
import pytest

from speechmorph import media
from speechmorph.alignment import Segment, write_textgrid
from speechmorph.errors import InputError
from speechmorph.render.novel import phones_from_audio, phones_of


def speech_like(seconds: float, rate: int = 16000) -> np.ndarray:
    t = np.arange(int(seconds * rate)) / rate
    return (0.3 * np.sin(2 * np.pi * 150 * t) * (1 + np.sin(2 * np.pi * 3 * t))).astype(np.float32)[None]


@pytest.fixture
def inputs(tmp_path):
    media.write_wav(tmp_path / "ok.wav", speech_like(2.0), 16000)
    media.write_wav(tmp_path / "silent.wav", np.zeros((1, 32000), np.float32), 16000)
    media.write_wav(tmp_path / "short.wav", speech_like(0.2), 16000)
    data = (tmp_path / "ok.wav").read_bytes()
    (tmp_path / "truncated.wav").write_bytes(data[: len(data) // 2])
    (tmp_path / "broken.TextGrid").write_text("File type = \"ooTextFile\"\nnot a text grid\n")
    write_textgrid(tmp_path / "words.TextGrid", {"words": [Segment(0.0, 0.5, "hi")]}, 0.5)
    return tmp_path


@pytest.mark.parametrize("wav, text, message", [
    ("ok.wav", "place blue at xyzzyq seven soon", "no pronunciation for 'xyzzyq': add them to the file named by "
                                                  "align.dictionary_extra ('word PH ON ES' per line), or say the text "
                                                  "with `speechmorph say` / render.say, which pronounce such words with "
                                                  "eSpeak NG"),
    ("silent.wav", "place blue at f two now", "silent.wav: the audio is silent"),
    ("short.wav", "place blue at f two now", "short.wav: 0.20 s of audio for 6 words: too short for its transcript"),
    ("ok.wav", "  ", "empty transcript"),
])
def test_bad_audio_inputs_are_named(inputs, wav, text, message):
    with pytest.raises((InputError, ValueError), match=re.escape(message)):
        phones_from_audio(inputs / wav, transcript=text, fps=25)


def test_a_truncated_wav_is_named(inputs):
    (inputs / "truncated.txt").write_text("place blue at f two now\n")
    with pytest.raises(InputError, match=r"truncated.wav: truncated: the header says 32000 samples, the file holds 15989"):
        phones_of(inputs, name="truncated", fps=25)


@pytest.mark.parametrize("name, message", [("broken", "broken.TextGrid"), ("words", "no 'phones' tier (tiers: words)")])
def test_bad_textgrids_are_named(inputs, name, message):
    with pytest.raises((InputError, ValueError), match=re.escape(message)):
        phones_of(inputs, name=name, fps=25)
