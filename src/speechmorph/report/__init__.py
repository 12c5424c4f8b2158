"""Figures and tables regenerated from results (the thesis' figures, per stage)."""
