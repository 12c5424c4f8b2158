"""Phonetic alignment (thesis 5.1): forced alignment with pocketsphinx, per-frame phone streams."""
