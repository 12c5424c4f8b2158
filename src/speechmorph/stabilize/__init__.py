"""Head-movement normalisation (thesis 5.2): a planar perspective warp per frame onto the reference."""
