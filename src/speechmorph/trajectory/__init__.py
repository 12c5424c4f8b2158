"""Trajectory synthesis: phone models, the regularised solve 7.6, training, cross-validation (thesis ch. 7)."""
