"""Trajectory synthesis: phone models, the regularised solve 7.6, training, cross-validation (thesis ch. 7)."""

#: The articulation methods: how phones drive the mouth (``articulation.method`` in params.yaml);
#: here, not in :mod:`.articulator`, so that the workflow reads them without importing the models.
METHODS = ("thesis", "default")
