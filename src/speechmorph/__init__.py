"""speechmorph: a reproducible implementation of Ezzat (2002), *Trainable
Videorealistic Speech Animation*.

Conventions used across the package
-----------------------------------
- Images inside the pipeline are float32 in [0, 1]; on disk and in the frame
  cache they are uint8 RGB. Every function says which it takes.
- Arrays of frames are shaped (T, H, W, 3); a single image (H, W, 3) or (H, W).
- Flow fields are float32 arrays shaped (2, H, W) holding (dx, dy): the pixel of
  the reference image at p = (x, y) corresponds to p + (dx, dy) in the other
  image (thesis eq. 6.1).
- Homographies are 3x3 float64 matrices mapping reference (stabilized)
  coordinates to frame coordinates, in pixels, x to the right, y down.
- Phones are ARPAbet without stress digits, lower case, plus ``sil``.
"""

__version__ = "0.1.0"
