"""dlib's 68-point facial landmarks on video frames.

The detector is dlib's HOG frontal-face detector; the shape predictor is the 68-point model
``shape_predictor_68_face_landmarks.dat`` shipped inside the ``face-recognition-models``
package (found on disk without importing that package, whose ``__init__`` needs
``pkg_resources``). Nothing is downloaded.

The face detector takes about nine tenths of the time; it runs on every :data:`DETECT_EVERY`-th
frame of a clip, the frames in between keeping its box, and the 68-point fit on every frame. On
six GRID clips (450 frames), every 12th frame against every frame: 3.3 against 15.0 ms a frame,
the points 0.04 px apart on average (0.26 px when the box was moved with the face's points
between detections: the detector's box is steadier than that).

Points follow the iBUG 300-W convention, 0-based: jaw 0-16, brows 17-26, nose 27-35, eyes
36-47, outer lips 48-59, inner lips 60-67. Coordinates are pixels, x right, y down.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np

POINTS = 68
#: A clip's face is detected on every this-many-th frame (:meth:`LandmarkDetector.clip`).
DETECT_EVERY = 12
MODEL_FILE = "shape_predictor_68_face_landmarks.dat"


def model_path() -> Path:
    """Path of the 68-point shape predictor inside the installed ``face-recognition-models``."""
    spec = importlib.util.find_spec("face_recognition_models")
    if spec is None or not spec.submodule_search_locations:
        raise ModuleNotFoundError("lip-sync: the package face-recognition-models (the 68-point landmark model) "
                                  "is not installed; run `make venv`")
    path = Path(list(spec.submodule_search_locations)[0]) / "models" / MODEL_FILE
    if not path.is_file():
        raise FileNotFoundError(f"lip-sync: {path} is missing from face-recognition-models")
    return path


class LandmarkDetector:
    """Per frame, the largest detected face's 68 landmarks."""

    def __init__(self):
        import dlib

        self._detect = dlib.get_frontal_face_detector()
        self._predict = dlib.shape_predictor(str(model_path()))

    def face(self, image: np.ndarray):
        """The largest face's box (a dlib rectangle) in ``image`` (H, W, 3) uint8 RGB, or None (the
        detector is retried on the image upsampled once)."""
        faces = self._detect(image, 0) or self._detect(image, 1)
        return max(faces, key=lambda r: r.width() * r.height()) if faces else None

    def points(self, image: np.ndarray, face) -> np.ndarray:
        """Landmarks (68, 2) float64 of the face in box ``face`` of ``image``."""
        shape = self._predict(image, face)
        return np.array([[shape.part(i).x, shape.part(i).y] for i in range(POINTS)], np.float64)

    def frame(self, image: np.ndarray) -> np.ndarray | None:
        """Landmarks (68, 2) float64 of ``image`` (H, W, 3) uint8 RGB, or None if no face is found."""
        image = np.ascontiguousarray(image)
        face = self.face(image)
        return None if face is None else self.points(image, face)

    def clip(self, frames, every: int = DETECT_EVERY) -> np.ndarray:
        """Landmarks (T, 68, 2) of an iterable of frames; NaN where no face was found. The face is
        detected on every ``every``-th frame (1: every frame) and on any frame after one where no
        face was found; the frames in between keep the last box (the 68-point fit takes about a
        tenth of the detector's time)."""
        out, box = [], None
        for t, image in enumerate(frames):
            image = np.ascontiguousarray(image)
            if t % every == 0 or box is None:
                box = self.face(image)
            out.append(np.full((POINTS, 2), np.nan) if box is None else self.points(image, box))
        return np.stack(out) if out else np.zeros((0, POINTS, 2))
