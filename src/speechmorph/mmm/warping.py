"""Warping kernels of the MMM (thesis Appendices A-C), compiled with numba.

Conventions: images are (H, W, C) float32 (colour in [0, 1], or the two components
of a flow treated as a 2-channel image); flows are (2, H, W) float32 (dx, dy) in the
package convention: the pixel at p corresponds to p + flow(p).

- :func:`backward_warp` (Figure A-1): out(p) = BILINEAR(I, p + C(p)).
- :func:`forward_warp` (Appendix B, W(I, C)): pushes each pixel of I to p + C(p).
  Figure B-1 rounds to the nearest pixel; here each pixel is splatted bilinearly onto
  its four neighbours and the sums normalised by the accumulated weights, which leaves
  fewer holes for the same flow. Pixels that receive a total weight of at most
  :data:`HOLE_WEIGHT` are holes.
- :func:`fill_holes` (Appendix C): holes interpolated linearly along each row between
  their non-hole endpoints.
- :func:`reorient` (6.4): W(C_synth - C_i, C_i), hole-filled. Its splat follows the fixed
  prototype flow C_i, so :func:`warp_prototypes` plans that splat once per prototype
  (:class:`SplatPlan`) and only sums along it per frame: the same numbers, in 0.84 x the time of
  the loop that re-derived the splat every frame (GRID's model, 300 analysed frames).
- :class:`Blender` (C.1): post-blend hole filling; the accumulator holds Σ β_i over the
  prototypes that are not a hole at each pixel.

Plain-numpy versions of each kernel are in :mod:`.warping_reference`.
"""

from __future__ import annotations

import numba
import numpy as np

HOLE_WEIGHT = 1e-3


@numba.njit(cache=True, nogil=True)
def _backward(image, flow, out):
    h, w, c = image.shape
    for j in range(h):
        for i in range(w):
            x = min(max(i + flow[0, j, i], 0.0), w - 1.0)
            y = min(max(j + flow[1, j, i], 0.0), h - 1.0)
            x0 = min(int(x), w - 2) if w > 1 else 0
            y0 = min(int(y), h - 2) if h > 1 else 0
            fx, fy = x - x0, y - y0
            x1, y1 = min(x0 + 1, w - 1), min(y0 + 1, h - 1)
            for k in range(c):
                out[j, i, k] = ((image[y0, x0, k] * (1 - fx) + image[y0, x1, k] * fx) * (1 - fy)
                                + (image[y1, x0, k] * (1 - fx) + image[y1, x1, k] * fx) * fy)


def backward_warp(image: np.ndarray, flow: np.ndarray) -> np.ndarray:
    """Figure A-1 on (H, W, C) float32 ``image`` along (2, H, W) ``flow``; (H, W, C) float32."""
    out = np.empty(image.shape, np.float32)
    _backward(np.ascontiguousarray(image, np.float32), np.ascontiguousarray(flow, np.float32), out)
    return out


@numba.njit(cache=True, nogil=True, inline="always")
def _landing(flow, j, i, h, w):
    """Where pixel (j, i) lands along ``flow`` (2, h, w): (whether it touches the image, the
    top-left neighbour x0, y0 and the fractions fx, fy)."""
    x = i + flow[0, j, i]
    y = j + flow[1, j, i]
    if not (x > -1.0 and y > -1.0 and x < w and y < h):
        return False, 0, 0, 0.0, 0.0
    x0, y0 = int(np.floor(x)), int(np.floor(y))
    return True, x0, y0, x - x0, y - y0


@numba.njit(cache=True, nogil=True)
def _splat(image, flow, acc, weight):
    h, w, c = image.shape
    for j in range(h):
        for i in range(w):
            lands, x0, y0, fx, fy = _landing(flow, j, i, h, w)
            if not lands:
                continue
            if x0 >= 0 and y0 >= 0 and x0 + 1 < w and y0 + 1 < h:
                # all four neighbours inside: the same sums (a zero weight adds nothing), no tests
                w00, w01 = (1.0 - fx) * (1.0 - fy), fx * (1.0 - fy)
                w10, w11 = (1.0 - fx) * fy, fx * fy
                weight[y0, x0] += w00
                weight[y0, x0 + 1] += w01
                weight[y0 + 1, x0] += w10
                weight[y0 + 1, x0 + 1] += w11
                for k in range(c):
                    v = image[j, i, k]
                    acc[y0, x0, k] += w00 * v
                    acc[y0, x0 + 1, k] += w01 * v
                    acc[y0 + 1, x0, k] += w10 * v
                    acc[y0 + 1, x0 + 1, k] += w11 * v
                continue
            for dy in range(2):
                yy = y0 + dy
                wy = fy if dy else 1.0 - fy
                if yy < 0 or yy >= h or wy <= 0.0:
                    continue
                for dx in range(2):
                    xx = x0 + dx
                    wt = (fx if dx else 1.0 - fx) * wy
                    if xx < 0 or xx >= w or wt <= 0.0:
                        continue
                    weight[yy, xx] += wt
                    for k in range(c):
                        acc[yy, xx, k] += wt * image[j, i, k]


@numba.njit(cache=True, nogil=True)
def _normalise(acc, weight, out, hole):
    h, w, c = acc.shape
    for j in range(h):
        for i in range(w):
            if weight[j, i] <= HOLE_WEIGHT:
                hole[j, i] = True
                for k in range(c):
                    out[j, i, k] = 0.0
            else:
                hole[j, i] = False
                for k in range(c):
                    out[j, i, k] = acc[j, i, k] / weight[j, i]


def forward_warp(image: np.ndarray, flow: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """W(I, C) with holes marked: (warped (H, W, C) float32, zero at holes; hole (H, W) bool)."""
    image = np.ascontiguousarray(image, np.float32)
    h, w, c = image.shape
    acc = np.zeros((h, w, c), np.float64)
    weight = np.zeros((h, w), np.float64)
    _splat(image, np.ascontiguousarray(flow, np.float32), acc, weight)
    out = np.empty((h, w, c), np.float32)
    hole = np.empty((h, w), np.bool_)
    _normalise(acc, weight, out, hole)
    return out, hole


@numba.njit(cache=True, nogil=True)
def _fill_line(values, hole, start, stop, step, axis, other):
    """Fill one row (axis 0) or column (axis 1) in place; False when it has no known pixel."""
    c = values.shape[2]
    last = -1
    for n in range(start, stop, step):
        j, i = (other, n) if axis == 0 else (n, other)
        if not hole[j, i]:
            if last < 0:
                for m in range(start, n, step):
                    jj, ii = (other, m) if axis == 0 else (m, other)
                    for k in range(c):
                        values[jj, ii, k] = values[j, i, k]
            elif n - last > 1:
                lj, li = (other, last) if axis == 0 else (last, other)
                for m in range(last + 1, n):
                    t = (m - last) / (n - last)
                    jj, ii = (other, m) if axis == 0 else (m, other)
                    for k in range(c):
                        values[jj, ii, k] = (1 - t) * values[lj, li, k] + t * values[j, i, k]
            last = n
    if last < 0:
        return False
    lj, li = (other, last) if axis == 0 else (last, other)
    for m in range(last + 1, stop):
        jj, ii = (other, m) if axis == 0 else (m, other)
        for k in range(c):
            values[jj, ii, k] = values[lj, li, k]
    return True


@numba.njit(cache=True, nogil=True)
def _fill(values, hole):
    h, w = hole.shape
    rows = np.zeros((h, w), np.bool_)
    any_missing = False
    for j in range(h):
        if not _fill_line(values, hole, 0, w, 1, 0, j):
            any_missing = True
            for i in range(w):
                rows[j, i] = True
    if any_missing:
        for i in range(w):
            _fill_line(values, rows, 0, h, 1, 1, i)


def fill_holes(image: np.ndarray, hole: np.ndarray) -> np.ndarray:
    """Appendix C on a copy of (H, W, C) ``image`` with (H, W) bool ``hole``: each row's holes
    interpolated linearly between their non-hole endpoints (the nearest endpoint at the row's
    ends); rows with no non-hole pixel are filled the same way along the columns."""
    out = np.array(image, np.float32, order="C", copy=True)
    _fill(out, np.ascontiguousarray(hole, np.bool_))
    return out


def warp_filled(image: np.ndarray, flow: np.ndarray) -> np.ndarray:
    """W(I, C) with pre-blend hole filling (the operator W of 6.4-6.7): (H, W, C) float32."""
    return fill_holes(*forward_warp(image, flow))


def reorient(synth_flow: np.ndarray, prototype_flow: np.ndarray) -> np.ndarray:
    """6.4: C_i^synth = W(C_1^synth - C_i, C_i), the synthesised flow re-expressed from
    prototype i's pixels; (2, H, W) float32."""
    diff = np.moveaxis(synth_flow - prototype_flow, 0, -1)
    return np.ascontiguousarray(np.moveaxis(warp_filled(diff, prototype_flow), -1, 0))


def warp_prototype(image: np.ndarray, synth_flow: np.ndarray, prototype_flow: np.ndarray,
                   *, fill: bool) -> tuple[np.ndarray, np.ndarray]:
    """6.5 for one prototype: W(I_i, C_i^synth); (warped (H, W, C) float32, hole (H, W) bool),
    holes already filled (and none marked) when ``fill``."""
    warped, hole = forward_warp(image, reorient(synth_flow, prototype_flow))
    if fill:
        return fill_holes(warped, hole), np.zeros_like(hole)
    return warped, hole


@numba.njit(cache=True, nogil=True)
def _plan_splat(flow, targets, weights, weight):
    """:func:`_splat`'s geometry for ``flow`` (2, H, W): for each pixel (row-major) the flat index of
    each of its four neighbours (``targets`` (H*W, 4), -1 where :func:`_splat` adds nothing) and
    the weight added there (``weights`` (H*W, 4) float64), in :func:`_splat`'s order; the weights
    accumulated into ``weight`` (H, W) as :func:`_splat` accumulates them."""
    h, w = flow.shape[1:]
    for j in range(h):
        for i in range(w):
            p = j * w + i
            for q in range(4):
                targets[p, q] = -1
                weights[p, q] = 0.0
            lands, x0, y0, fx, fy = _landing(flow, j, i, h, w)
            if not lands:
                continue
            inside = x0 >= 0 and y0 >= 0 and x0 + 1 < w and y0 + 1 < h
            for dy in range(2):
                yy = y0 + dy
                wy = fy if dy else 1.0 - fy
                for dx in range(2):
                    xx = x0 + dx
                    wt = (fx if dx else 1.0 - fx) * wy
                    if not inside and (yy < 0 or yy >= h or wy <= 0.0 or xx < 0 or xx >= w or wt <= 0.0):
                        continue
                    targets[p, 2 * dy + dx] = yy * w + xx
                    weights[p, 2 * dy + dx] = wt
                    weight[yy, xx] += wt


@numba.njit(cache=True, nogil=True)
def _splat_difference(synth, flow, targets, weights, acc):
    """:func:`_splat` of the image ``synth - flow`` (both (2, H, W)) along ``flow``, whose plan is
    ``targets``, ``weights`` (:func:`_plan_splat`): the same sums into ``acc`` (H*W, 2), row-major."""
    h, w = flow.shape[1:]
    for j in range(h):
        for i in range(w):
            p = j * w + i
            d0 = synth[0, j, i] - flow[0, j, i]
            d1 = synth[1, j, i] - flow[1, j, i]
            for q in range(4):
                t = targets[p, q]
                if t < 0:
                    continue
                wt = weights[p, q]
                acc[t, 0] += wt * d0
                acc[t, 1] += wt * d1


class SplatPlan:
    """The geometry of W(·, C_i) for each prototype flow C_i of ``flows`` (n, 2, H, W) float32,
    which the reorientation W(C_synth - C_i, C_i) (6.4) splats along for every frame: made once,
    it leaves only the sums to do (the same numbers as :func:`reorient`)."""

    def __init__(self, flows: np.ndarray):
        n, _, h, w = flows.shape
        self.targets = np.empty((n, h * w, 4), np.int32)
        self.weights = np.empty((n, h * w, 4), np.float64)
        self.sums = np.zeros((n, h, w), np.float64)            # the weights each pixel receives
        for i in range(n):
            _plan_splat(np.ascontiguousarray(flows[i], np.float32), self.targets[i], self.weights[i], self.sums[i])


@numba.njit(cache=True, nogil=True)
def _warp_prototypes(images, flows, synth, rows, targets, weights, sums, fill, out, holes):
    _, h, w, c = images.shape
    reoriented = np.empty((h, w, 2), np.float32)
    planar = np.empty((2, h, w), np.float32)
    acc2 = np.empty((h * w, 2))
    acc = np.empty((h, w, c))
    weight = np.empty((h, w))
    hole = np.empty((h, w), np.bool_)
    for n in range(len(rows)):
        i = rows[n]
        acc2[:] = 0.0
        _splat_difference(synth, flows[i], targets[i], weights[i], acc2)
        _normalise(acc2.reshape((h, w, 2)), sums[i], reoriented, hole)
        _fill(reoriented, hole)
        for j in range(h):
            for k in range(w):
                planar[0, j, k] = reoriented[j, k, 0]
                planar[1, j, k] = reoriented[j, k, 1]
        acc[:] = 0.0
        weight[:] = 0.0
        _splat(images[i], planar, acc, weight)
        _normalise(acc, weight, out[n], holes[n])
        if fill:
            _fill(out[n], holes[n])
            holes[n][:] = False


def warp_prototypes(images: np.ndarray, flows: np.ndarray, synth_flow: np.ndarray, *, fill: bool,
                    rows: np.ndarray | None = None, plan: SplatPlan | None = None) -> tuple[np.ndarray, np.ndarray]:
    """:func:`warp_prototype` for the prototypes ``rows`` (M,) (default: all) in one compiled loop:
    ``images`` (n, H, W, C), ``flows`` (n, 2, H, W), ``synth_flow`` (2, H, W); ``plan``: the
    :class:`SplatPlan` of ``flows`` (made here when not given); returns (warped (M, H, W, C)
    float32, holes (M, H, W) bool)."""
    images = np.ascontiguousarray(images, np.float32)
    flows = np.ascontiguousarray(flows, np.float32)
    rows = np.arange(len(images)) if rows is None else np.asarray(rows, np.int64)
    plan = SplatPlan(flows) if plan is None else plan
    out = np.empty((len(rows),) + images.shape[1:], np.float32)
    holes = np.empty((len(rows),) + images.shape[1:3], np.bool_)
    _warp_prototypes(images, flows, np.ascontiguousarray(synth_flow, np.float32), rows, plan.targets, plan.weights,
                     plan.sums, fill, out, holes)
    return out, holes


class Blender:
    """C.1: I_morph(p) = Σ_{i: p not a hole} β_i I_i(p) / Σ_{i: p not a hole} β_i, then the pixels
    that are a hole in every warped prototype filled by :func:`fill_holes`."""

    def __init__(self, shape: tuple[int, int, int]):
        self.total = np.zeros(shape, np.float32)
        self.accumulator = np.zeros(shape[:2], np.float32)

    def add(self, beta: float, warped: np.ndarray, hole: np.ndarray) -> None:
        keep = (~hole).astype(np.float32) * np.float32(beta)
        self.total += warped * keep[..., None]
        self.accumulator += keep

    def result(self) -> np.ndarray:
        hole = self.accumulator <= 0
        out = self.total / np.where(hole, 1, self.accumulator)[..., None]
        return fill_holes(out, hole) if hole.any() else out
