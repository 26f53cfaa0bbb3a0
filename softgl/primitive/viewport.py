"""Perspective divide and viewport transform (2.11.1), and face culling (2.14.1 / 3.5.1)."""
import numpy as np

from .. import constants as C


def to_window(clip, viewport, depth_range):
    """(N, 4) clip -> (N, 4) window x, y, z and 1/w (kept for perspective-correct attributes)."""
    # In float32 like Mesa's draw module: ndc * scale + translate.
    f32 = np.float32
    vx, vy, vw, vh = viewport
    n, f = depth_range
    clip = clip.astype(f32)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        oow = f32(1.0) / clip[:, 3]
        ndc = clip[:, :3] * oow[:, None]
    scale = np.array([vw * 0.5, vh * 0.5, (f - n) * 0.5], f32)
    trans = np.array([vx + vw * 0.5, vy + vh * 0.5, (n + f) * 0.5], f32)
    win = np.empty((clip.shape[0], 4))
    win[:, :3] = ndc * scale + trans
    win[:, 3] = oow
    return win


def signed_area(win, tris):
    """Twice the signed window-space area of each triangle (> 0: counter-clockwise)."""
    a, b, c = win[tris[:, 0], :2], win[tris[:, 1], :2], win[tris[:, 2], :2]
    return (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (c[:, 0] - a[:, 0]) * (b[:, 1] - a[:, 1])


def front_facing(area, front_face):
    return (area > 0) if front_face == C.GL_CCW else (area < 0)


def cull_mask(front, cull_enabled, cull_face):
    """True for the triangles that survive culling."""
    if not cull_enabled:
        return np.ones(front.shape, bool)
    if cull_face == C.GL_FRONT_AND_BACK:
        return np.zeros(front.shape, bool)
    return ~front if cull_face == C.GL_FRONT else front
