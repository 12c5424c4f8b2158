"""Corpus stage: find the utterances of a corpus, decode and check them, write the manifest."""
