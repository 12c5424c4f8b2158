"""Rule say_speech: a render.say sentence as speech (eSpeak NG, or the user's recording) with the
pronunciations of its words that the CMU dictionary lacks."""

from speechmorph.logs import start_job
from speechmorph.say.stage import prepare_speech

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
o, p = sm.output, sm.params
info = prepare_speech(p.entry, voice=p.voice, rate=p.rate, extra=(sm.input.extra[0] if sm.input.extra else None),
                      wav=o.wav, text_out=o.text, dictionary=o.dictionary)
log.info("%s: %s", sm.wildcards.name, info)
