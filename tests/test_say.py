"""The text front end: eSpeak NG speech, eSpeak-to-ARPAbet pronunciations, the `say` command's checks."""

import shutil
import wave

import pytest

from speechmorph import cli
from speechmorph.align.aligner import ForcedAligner
from speechmorph import espeak
from speechmorph.align import arpabet
from speechmorph.say import pronounce

from conftest import REPO

pytestmark = pytest.mark.skipif(shutil.which("espeak-ng") is None, reason="espeak-ng is not installed (make espeak)")

#: Common words: eSpeak's pronunciation mapped to ARPAbet against the CMU dictionary's.
COMMON = ("the of and to in is you that it he was for on are as with his they at be this have from or one had by "
          "word but not what all were we when your can said there use an each which she do how their if will up "
          "other about out many then them these so some her would make like him into time has look two more write "
          "go see number no way could people my than first water been call who oil its now find long down day did "
          "get come made may part over new sound take only little work know place year live me back give most very "
          "after thing our just name good sentence man think say great where help through much before line right "
          "too mean old any same tell boy follow came want show also around form three small set put end does "
          "another well large must big even such because turn here why ask went men read need land different home "
          "us move try kind hand picture again change off play spell air away animal house point page letter "
          "mother answer found study still learn should world high every near add food between own below country "
          "plant last school father keep tree never start city earth eye light thought head under story saw left "
          "few while along might close something seem next hard open example begin life always those both paper "
          "together got group often run important until children side feet car mile night walk white sea began "
          "grow took river four carry state once book hear stop without second later miss idea enough eat face "
          "watch far really almost let above girl sometimes mountain cut young talk soon list song being leave "
          "family bin blue green red lay seven eight nine please hello test").split()


def test_espeak_agrees_with_the_dictionary_on_common_words():
    aligner = ForcedAligner()
    words = list(dict.fromkeys(COMMON))
    got = espeak.phonemes(words, voice="en-us")
    same = sum(arpabet.to_arpabet(got[w]) == aligner.decoder.lookup_word(w).split() for w in words)
    assert same / len(words) >= 0.75, f"{same} of {len(words)}"
    assert arpabet.to_arpabet(got["thought"]) == ["TH", "AO", "T"]
    assert arpabet.to_arpabet(got["father"]) == ["F", "AA", "DH", "ER"]


def test_arpabet_mapping_rules():
    assert arpabet.to_arpabet(["t", "'E", "m", "p", "3", "r", "@L"]) == ["T", "EH", "M", "P", "ER", "AH", "L"]
    assert arpabet.to_arpabet(["k", "'A@", ";"]) == ["K", "AA", "R"]
    with pytest.raises(ValueError, match="'Q~' has no ARPAbet"):
        arpabet.to_arpabet(["Q~"])


def test_words_outside_the_dictionary_get_espeak_pronunciations(tmp_path):
    aligner = ForcedAligner()
    got = pronounce.missing_pronunciations("Place blue at xyzzyq seven, Grindelwald!", aligner.knows, voice="en-us")
    assert set(got) == {"xyzzyq", "grindelwald"}
    assert got["grindelwald"].split()[:3] == ["G", "R", "IH"] or got["grindelwald"].startswith("G R")
    pronounce.write_dictionary(tmp_path / "say.dict", got)
    assert ForcedAligner(dict(line.split(" ", 1) for line in (tmp_path / "say.dict").read_text().splitlines())
                         ).knows("xyzzyq")
    with pytest.raises(ValueError, match="no pronounceable word"):
        pronounce.missing_pronunciations("?! ...", aligner.knows, voice="en-us")


def test_speak_writes_16k_mono_speech(tmp_path):
    seconds = espeak.speak("place blue at f two now", tmp_path / "s.wav", voice="en-us", rate=160)
    with wave.open(str(tmp_path / "s.wav")) as w:
        assert (w.getframerate(), w.getnchannels(), w.getsampwidth()) == (16000, 1, 2)
        assert abs(w.getnframes() / 16000 - seconds) < 1e-6 and 1.0 < seconds < 3.0
    with pytest.raises(espeak.SpeechError, match="empty text"):
        espeak.speak("  ", tmp_path / "e.wav", voice="en-us")
    with pytest.raises(espeak.SpeechError, match="eSpeak NG has no voice 'xx-nosuch'; English voices: en-029, en-gb, .*en-us"):
        espeak.speak("hello", tmp_path / "k.wav", voice="xx-nosuch")


@pytest.mark.parametrize("args, message", [
    (["say", "?!", "-o", "x.mp4"], "no pronounceable word in '?!'"),
    (["say", " ", "-o", "x.mp4"], "empty text: nothing to say"),
    (["say", "hello", "-o", "x.mp4", "--voice", "xx-nosuch"], "no voice 'xx-nosuch'"),
    (["say", "hello", "-o", "x.mp4", "--audio", "nowhere.wav"], "nowhere.wav: no such recording"),
    (["say", "hello", "-o", "x.mp4", "--corpus", "nosuch", "--repo", str(REPO)], "--corpus nosuch: no " + str(REPO / "configs" / "nosuch.yaml")),
    (["say", "hello", "-o", "x.mp4"], ": not a speechmorph checkout (no Snakefile); run from it or give --repo"),
])
def test_say_refuses_bad_requests(args, message, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)                     # not a checkout either: nothing may be written
    assert cli.main(args) == 2
    assert message in capsys.readouterr().err


def test_say_names_the_training_command_for_an_untrained_corpus(tmp_path, capsys):
    for name in ("Snakefile", "params.yaml"):
        shutil.copy(REPO / name, tmp_path / name)
    (tmp_path / "configs").mkdir()
    (tmp_path / "configs" / "mini.yaml").write_text("corpus: {name: mini}\n")
    assert cli.main(["say", "hello", "-o", "x.mp4", "--repo", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert "corpus synthetic: the models are not trained yet" in err
    assert "trajectory/models.npz is missing); train them first with `make all`" in err
    assert cli.main(["say", "hello", "-o", "x.mp4", "--repo", str(tmp_path), "--corpus", "mini"]) == 2
    assert "--configfile configs/mini.yaml" in capsys.readouterr().err


@pytest.mark.parametrize("output, message", [
    ("folder", "folder: is a folder; give the path of the .mp4 to write"),
    ("file.txt/x.mp4", "file.txt/x.mp4: cannot write there ("),
])
def test_say_checks_its_output_before_any_work(output, message, tmp_path, capsys, monkeypatch):
    """At 8766ae5 `-o` onto a folder or an unwritable place failed with a traceback after the whole
    render; now the command refuses it at once (here before it even looks for a checkout)."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "folder").mkdir()
    (tmp_path / "file.txt").write_text("")
    assert cli.main(["say", "hello", "-o", output]) == 2
    assert message in capsys.readouterr().err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["file.txt", "folder"]


def test_a_failed_copy_leaves_nothing_under_the_output_name(tmp_path, monkeypatch):
    """A disk that fills up during the copy: at 8766ae5 a truncated mp4 was left under the final name."""
    video = tmp_path / "made.mp4"
    video.write_bytes(b"\0" * 100_000)

    def half_then_full(src, dst):
        dst.write(src.read(50_000))
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(cli.shutil, "copyfileobj", half_then_full)
    with pytest.raises(cli.CliError) as err:
        cli.deliver(video, tmp_path / "out.mp4")
    assert str(err.value).endswith("out.mp4: could not write the video (No space left on device); nothing was left there")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["made.mp4"]


def test_say_folds_accents_and_names_the_symbols_it_leaves_out(capsys, tmp_path, monkeypatch):
    """At 8766ae5 "a naïve café" became the words 'nave' and 'caf' without a word of warning."""
    monkeypatch.chdir(tmp_path)
    assert cli.main(["say", "a naïve café owner 🙂", "-o", "x.mp4"]) == 2      # not a checkout: stops there
    err = capsys.readouterr().err
    assert "speechmorph say: warning: left out 🙂 (not words)" in err
    assert cli.normalise("a naïve café owner 🙂") == ["a", "naive", "cafe", "owner"]
