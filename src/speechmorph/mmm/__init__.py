"""Multidimensional morphable model (thesis ch. 6, appendices A-C)."""
