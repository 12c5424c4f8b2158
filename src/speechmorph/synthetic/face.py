"""The synthetic face: a neutral textured image, its masks, the mouth displacement field
and the inner-mouth layer, all in reference (head-fixed, neutral) coordinates.

Coordinates are pixels, x to the right, y down. The mouth field follows the flow
convention of the package: the neutral-face pixel at p moves to p + d(p) in the
articulated face. Lips part where the field of the upper lip (which moves up)
and that of the lower lip and jaw (which move down) separate; the gap between
them shows the inner mouth (dark cavity, teeth, tongue), which no flow explains.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

#: Pixel amplitudes of the mouth field per unit articulatory parameter.
JAW_DROP_PX = 11.0       # lower lip and chin move down by up to this much
UPPER_LIFT_PX = 2.5      # the upper lip lifts a little as the jaw opens
LIP_PART_PX = 6.0        # extra parting of the lips at the centre with the jaw
WIDTH_PX = 6.0           # horizontal stretch of the mouth corners (spread lips)
PROTRUSION_NARROW_PX = 5.0
PROTRUSION_ROUND_PX = 2.0
FIXED_POINT_ITERATIONS = 12
#: The mouth field is computed inside a box where, at the most extreme articulation,
#: it exceeds this (px); outside, it is taken as zero.
FIELD_SUPPORT_PX = 0.02
#: The reference mouth mask is where, on the face, the phone targets move pixels by more than this (px).
MOUTH_MASK_PX = 1.0
#: Articulations spanning the parameter ranges, with room for overshoot (for the field's support).
EXTREMES = np.array([(j, w, p) for j in (0.0, 1.2) for w in (-1.2, 1.2) for p in (0.0, 1.2)])
#: The most extreme phone targets (jaw of /aa/, width of /w/ and /iy/, protrusion of /w/): the mouth mask.
TARGET_EXTREMES = np.array([(j, w, p) for j in (0.0, 0.85) for w in (-0.8, 0.6) for p in (0.0, 0.9)])


@dataclass
class FaceGeometry:
    """Where the parts of the face are, in reference pixels, for an image of ``height`` x ``width``."""

    height: int
    width: int

    def __post_init__(self):
        h, w = self.height, self.width
        self.cx = w / 2.0
        self.head_cy, self.head_rx, self.head_ry = 0.48 * h, 0.35 * w, 0.40 * h
        self.eye_y = 0.40 * h
        self.eye_dx = 0.15 * w
        self.eye_rx, self.eye_ry = 0.065 * w, 0.026 * h
        self.mouth_cy = 0.715 * h
        self.mouth_half = 0.12 * w
        self.scale = h / 240.0  # field amplitudes are given for a 240-pixel-high face


@dataclass
class Face:
    """The neutral face and its masks.

    Attributes
    ----------
    neutral : (H, W, 3) float32 in [0, 1], the face with closed lips, open eyes, no noise
    background : (H, W, 3) float32, the plain (chroma-key blue) background
    layer_alpha : (H, W) float32, opacity of the face layer (head and neck) over the background
    eyelid : (H, W, 3) float32, the eyelid skin drawn over the eyes in a blink
    inner : (H, W, 3) float32, the inner mouth at rest (cavity and upper teeth)
    masks : dict of (H, W) bool: ``head``, ``mouth``, ``eyes``, ``background``
    geometry : FaceGeometry
    roi : (slice, slice), rows and columns outside which the mouth field is zero
    """

    neutral: np.ndarray
    background: np.ndarray
    layer_alpha: np.ndarray
    eyelid: np.ndarray
    masks: dict
    geometry: FaceGeometry
    roi: tuple


def field_extent(g: "FaceGeometry", extremes: np.ndarray = EXTREMES) -> np.ndarray:
    """(H, W) largest displacement magnitude (px) the mouth field reaches over ``extremes``."""
    x, y = _grid(g.height, g.width)
    mags = [np.hypot(*_field_at(g, prm, x, y)) for prm in extremes]
    return np.max(mags, axis=0)


def _grid(h: int, w: int) -> tuple[np.ndarray, np.ndarray]:
    y, x = np.mgrid[0:h, 0:w].astype(np.float32)
    return x, y


def _bandpass_noise(rng: np.random.Generator, shape, fine: float, coarse: float) -> np.ndarray:
    n = rng.standard_normal(shape).astype(np.float32)
    blur = lambda img, sigma: cv2.GaussianBlur(img, (0, 0), sigma, borderType=cv2.BORDER_REFLECT)  # noqa: E731
    out = blur(n, fine) - blur(n, coarse)
    return out / (out.std() + 1e-8)


def _ellipse(x, y, cx, cy, rx, ry) -> np.ndarray:
    return ((x - cx) / rx) ** 2 + ((y - cy) / ry) ** 2


def _soft(inside: np.ndarray, px: float = 1.0) -> np.ndarray:
    """Anti-aliased step from a signed 'distance' in pixels (positive inside)."""
    return np.clip(0.5 + inside / px, 0.0, 1.0).astype(np.float32)


def make_face(height: int, width: int, rng: np.random.Generator) -> Face:
    """Draw the neutral face (textured skin, hair, eyes, brows, nose, lips) and its masks."""
    g = FaceGeometry(height, width)
    x, y = _grid(height, width)
    s = g.scale
    # background: chroma-key blue with a faint vertical gradient
    grad = (y / height)[..., None]
    background = np.array([0.12, 0.22, 0.62], np.float32) * (1.05 - 0.15 * grad)
    # skin with shading and band-pass texture (what optical flow locks on to)
    e_head = _ellipse(x, y, g.cx, g.head_cy, g.head_rx, g.head_ry)
    head = _soft((1.0 - np.sqrt(e_head)) * g.head_rx)
    neck = _soft(np.minimum(0.17 * width - np.abs(x - g.cx), y - g.head_cy))
    layer_alpha = np.maximum(head, neck)
    shade = np.clip(1.0 - 0.28 * e_head, 0.55, 1.0)[..., None]
    skin_tex = 0.05 * _bandpass_noise(rng, (height, width), 0.8 * s, 4.0 * s)
    mottle = 0.03 * _bandpass_noise(rng, (height, width), 3.0 * s, 12.0 * s)
    skin = np.array([0.86, 0.64, 0.52], np.float32) * shade * (1.0 + skin_tex + mottle)[..., None]
    img = skin.copy()
    # hair above a curved hairline
    hairline = g.head_cy - 0.62 * g.head_ry + 0.06 * height * ((x - g.cx) / g.head_rx) ** 2
    hair = _soft(hairline - y, 1.5 * s) * head
    hair_tex = 0.12 * _bandpass_noise(rng, (height, width), 0.6 * s, 2.5 * s)
    hair_col = np.array([0.22, 0.14, 0.09], np.float32) * (1.0 + hair_tex)[..., None]
    img = img * (1 - hair[..., None]) + hair_col * hair[..., None]
    # eyebrows
    for side in (-1, 1):
        ex = g.cx + side * g.eye_dx
        brow_y = g.eye_y - 2.6 * g.eye_ry - 0.02 * height * (1 - ((x - ex) / (1.3 * g.eye_rx)) ** 2)
        brow = _soft(1.6 * s - np.abs(y - brow_y), 1.0) * _soft(1.3 * g.eye_rx - np.abs(x - ex), 1.0)
        img = img * (1 - 0.8 * brow[..., None]) + np.array([0.2, 0.13, 0.08]) * 0.8 * brow[..., None]
    # eyes: sclera, iris, pupil, lash line
    eyelid = skin * 0.93
    for side in (-1, 1):
        ex = g.cx + side * g.eye_dx
        e = _ellipse(x, y, ex, g.eye_y, g.eye_rx, g.eye_ry)
        sclera = _soft((1 - np.sqrt(e)) * g.eye_ry, 0.7)
        r = np.hypot(x - ex, y - g.eye_y)
        iris = _soft(0.95 * g.eye_ry * 1.4 - r, 0.7) * sclera
        pupil = _soft(0.5 * g.eye_ry - r, 0.7) * sclera
        img = img * (1 - sclera[..., None]) + np.array([0.93, 0.92, 0.9]) * sclera[..., None]
        img = img * (1 - iris[..., None]) + np.array([0.35, 0.22, 0.12]) * iris[..., None]
        img = img * (1 - pupil[..., None]) + np.array([0.03, 0.02, 0.02]) * pupil[..., None]
        lash = _soft(1.0 * s - np.abs(np.sqrt(e) - 1.0) * g.eye_ry, 0.7) * (y < g.eye_y + 0.3 * g.eye_ry)
        img = img * (1 - 0.7 * lash[..., None]) + np.array([0.1, 0.06, 0.05]) * 0.7 * lash[..., None]
    # nose: shading on both sides and nostrils
    nose_top, nose_bot = g.eye_y + 0.6 * g.eye_ry, g.mouth_cy - 0.09 * height
    for side in (-1, 1):
        ridge = np.exp(-((x - g.cx - side * 0.045 * width) ** 2) / (2 * (1.5 * s) ** 2))
        ridge = ridge * ((y > nose_top) & (y < nose_bot))
        img = img * (1 - 0.18 * ridge[..., None])
        nostril = _soft((1 - np.sqrt(_ellipse(x, y, g.cx + side * 0.035 * width, nose_bot, 0.022 * width,
                                              0.009 * height))) * 3 * s)
        img = img * (1 - 0.7 * nostril[..., None]) + np.array([0.3, 0.15, 0.12]) * 0.7 * nostril[..., None]
    # lips: upper and lower lip shapes meeting at the mouth line
    u = (x - g.cx) / g.mouth_half
    prof = np.sqrt(np.clip(1 - u ** 2, 0, 1))
    upper = _soft(np.minimum(y - (g.mouth_cy - (4.0 * s + 2.0 * s * prof) * prof), g.mouth_cy - y + 0.5), 0.8)
    lower = _soft(np.minimum((g.mouth_cy + 7.0 * s * prof) - y, y - g.mouth_cy + 0.5), 0.8)
    lips = np.maximum(upper, lower) * (np.abs(u) < 1.02)
    lip_tex = 0.08 * _bandpass_noise(rng, (height, width), 0.6 * s, 3.0 * s)
    lip_col = np.array([0.72, 0.34, 0.36], np.float32) * (1.0 + lip_tex)[..., None]
    img = img * (1 - lips[..., None]) + lip_col * lips[..., None]
    seam = _soft(0.8 - np.abs(y - g.mouth_cy), 0.6) * (np.abs(u) < 1.0)
    img = img * (1 - 0.6 * seam[..., None]) + np.array([0.3, 0.1, 0.1]) * 0.6 * seam[..., None]
    neutral = np.clip(img, 0, 1).astype(np.float32)
    # masks in reference coordinates
    eyes = np.zeros((height, width), bool)
    for side in (-1, 1):
        eyes |= _ellipse(x, y, g.cx + side * g.eye_dx, g.eye_y, 1.5 * g.eye_rx, 2.4 * g.eye_ry) <= 1
    extent = field_extent(g)
    mouth = (field_extent(g, TARGET_EXTREMES) > MOUTH_MASK_PX) & (head > 0.5)
    rows, cols = np.nonzero(extent > FIELD_SUPPORT_PX)
    roi = (slice(max(rows.min() - 2, 0), rows.max() + 3), slice(max(cols.min() - 2, 0), cols.max() + 3))
    masks = {
        "head": (head > 0.5),
        "mouth": mouth,
        "eyes": eyes,
        "background": layer_alpha < 0.5,
    }
    return Face(neutral, background.astype(np.float32), layer_alpha, eyelid.astype(np.float32), masks, g, roi)


def mouth_field(g: FaceGeometry, params: np.ndarray, x: np.ndarray, y: np.ndarray, *, lower: bool) -> np.ndarray:
    """Displacement (2, ...) at reference points (x, y) for the upper (``lower=False``) or lower part.

    ``params`` is (jaw, width, protrusion). Each part's field is smooth; the two agree
    on the mouth line outside the lips, and separate between the lip corners.
    """
    jaw, width, protr = (float(v) for v in params)
    s = g.scale
    dxc, dyc = x - g.cx, y - g.mouth_cy
    u = dxc / g.mouth_half
    opening = np.clip(1 - u ** 2, 0, None) ** 2                       # 1 at the centre, 0 beyond the corners
    envelope = np.exp(-(dxc ** 2) / (2 * (0.9 * g.mouth_half) ** 2) - dyc ** 2 / (2 * (0.06 * g.height) ** 2))
    dx = s * (WIDTH_PX * width - PROTRUSION_NARROW_PX * protr) * (dxc / g.mouth_half) * envelope
    near = np.exp(-dyc ** 2 / (2 * (0.045 * g.height) ** 2))
    if not lower:
        dy = -s * (UPPER_LIFT_PX * jaw + PROTRUSION_ROUND_PX * protr) * opening * near
    else:
        below = np.clip(dyc / (0.06 * g.height), 0, 1)                # 0 on the mouth line, 1 from the chin up
        fall = np.exp(-np.clip(dyc - 0.12 * g.height, 0, None) ** 2 / (2 * (0.04 * g.height) ** 2))
        jaw_x = np.exp(-(dxc ** 2) / (2 * (1.2 * g.mouth_half) ** 2))
        dy = s * (JAW_DROP_PX * jaw * below * fall * jaw_x
                  + (LIP_PART_PX * jaw + PROTRUSION_ROUND_PX * protr) * opening * near)
    return np.stack([dx, dy]).astype(np.float32)


def _field_at(g: FaceGeometry, params: np.ndarray, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """The mouth field (2, ...) at reference points: the upper part's above the mouth line, the lower's on and below."""
    up = mouth_field(g, params, x, y, lower=False)
    low = mouth_field(g, params, x, y, lower=True)
    return np.where(y[None] < g.mouth_cy, up, low)


def true_field(face: Face, params: np.ndarray) -> np.ndarray:
    """The mouth displacement field (2, H, W) float32 of the whole neutral face for ``params``.

    Zero outside ``face.roi``, where it stays below :data:`FIELD_SUPPORT_PX`.
    """
    g = face.geometry
    x, y = _grid(g.height, g.width)
    out = np.zeros((2, g.height, g.width), np.float32)
    out[(slice(None),) + face.roi] = _field_at(g, params, x[face.roi], y[face.roi])
    return out


def _invert(g: FaceGeometry, params: np.ndarray, x: np.ndarray, y: np.ndarray, lower: bool):
    """Reference points p with p + d(p) = (x, y) for one part, by fixed-point iteration."""
    px, py = x.copy(), y.copy()
    for _ in range(FIXED_POINT_ITERATIONS):
        d = mouth_field(g, params, px, py, lower=lower)
        px, py = x - d[0], y - d[1]
    return px, py


def inner_mouth(g: FaceGeometry, params: np.ndarray, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Colour (H, W, 3) of the inner mouth seen through parted lips: cavity, upper and lower teeth, tongue.

    The upper teeth are fixed to the head; the lower teeth and tongue ride the jaw.
    """
    return _inner_mouth(g, params, x, y)[0]


def _inner_mouth(g: FaceGeometry, params: np.ndarray, x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """:func:`inner_mouth`'s colour and its teeth mask (H, W) bool."""
    jaw = float(params[0])
    s = g.scale
    u = (x - g.cx) / g.mouth_half
    drop = s * JAW_DROP_PX * jaw
    depth = np.clip(1 - np.abs(u), 0, 1)
    col = np.empty(x.shape + (3,), np.float32)
    col[:] = np.array([0.28, 0.07, 0.08], np.float32)
    col *= (0.6 + 0.4 * (1 - depth))[..., None]
    gaps = 0.75 + 0.25 * np.cos(np.pi * (x - g.cx) / (2.6 * s)) ** 8     # dark gaps between teeth
    upper_t = (y > g.mouth_cy - 2.5 * s) & (y < g.mouth_cy + 2.8 * s) & (np.abs(u) < 0.75)
    lower_t = (y > g.mouth_cy + 0.7 * drop - 2.2 * s) & (y < g.mouth_cy + 0.7 * drop + 0.8 * s) & (np.abs(u) < 0.6)
    tongue = _ellipse(x, y, g.cx, g.mouth_cy + 0.95 * drop, 0.6 * g.mouth_half, 2.0 * s + 0.2 * drop) <= 1
    col[tongue] = np.array([0.62, 0.26, 0.3], np.float32)
    teeth = upper_t | lower_t
    col[teeth] = (np.array([0.93, 0.9, 0.8], np.float32) * gaps[..., None])[teeth]
    return col, teeth


def visible_teeth(face: Face, params: np.ndarray) -> int:
    """How many pixels of teeth the face shows (reference coordinates) at articulation ``params``:
    teeth of the inner mouth where neither lip covers it (the ground truth of a teeth measure)."""
    g = face.geometry
    x, y = _grid(g.height, g.width)
    x, y = x[face.roi], y[face.roi]
    _, uy = _invert(g, params, x, y, lower=False)
    _, ly = _invert(g, params, x, y, lower=True)
    cavity = ~((uy < g.mouth_cy) | ((ly >= g.mouth_cy) & ~(uy < g.mouth_cy)))
    return int((_inner_mouth(g, params, x, y)[1] & cavity).sum())


def articulate_face(face: Face, params: np.ndarray, blink: float) -> np.ndarray:
    """The face layer (H, W, 3) float32 in reference coordinates for one frame.

    The neutral face is warped by the mouth field (backward sampling through the
    inverted field of each lip part); pixels reached by neither part show the inner
    mouth. ``blink`` in [0, 1] closes the eyelids from the top.
    """
    g = face.geometry
    x, y = _grid(g.height, g.width)
    x, y = x[face.roi], y[face.roi]
    ux, uy = _invert(g, params, x, y, lower=False)
    lx, ly = _invert(g, params, x, y, lower=True)
    from_upper = uy < g.mouth_cy
    from_lower = (ly >= g.mouth_cy) & ~from_upper
    mx = np.where(from_upper, ux, lx).astype(np.float32)
    my = np.where(from_upper, uy, ly).astype(np.float32)
    img = face.neutral.copy()
    mouth = cv2.remap(face.neutral, mx, my, cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)
    cavity = ~(from_upper | from_lower)
    if cavity.any():
        mouth[cavity] = inner_mouth(g, params, x, y)[cavity]
    img[face.roi] = mouth
    x, y = _grid(g.height, g.width)
    if blink > 0:
        lid_edge = g.eye_y - 1.3 * g.eye_ry + blink * 2.6 * g.eye_ry
        lid = face.masks["eyes"] & (y < lid_edge) & (np.abs(y - g.eye_y) < 1.6 * g.eye_ry)
        img[lid] = face.eyelid[lid]
    return img


def composite(face: Face, layer: np.ndarray, homography: np.ndarray) -> np.ndarray:
    """Move the face layer by ``homography`` (reference -> frame) and lay it over the background."""
    h, w = layer.shape[:2]
    moved = cv2.warpPerspective(layer, homography, (w, h), flags=cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)
    alpha = cv2.warpPerspective(face.layer_alpha, homography, (w, h), flags=cv2.INTER_LINEAR,
                                borderMode=cv2.BORDER_REPLICATE)[..., None]
    return moved * alpha + face.background * (1 - alpha)
