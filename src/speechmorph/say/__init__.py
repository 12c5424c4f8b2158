"""The text front end: any English sentence to speech audio (eSpeak NG) and pronunciations for
words the CMU dictionary lacks (eSpeak's phonemes mapped to ARPAbet), so that the align and
render stages can animate it."""
