"""Perspective divide and viewport transform (2.11.1).  (Facing and culling are decided per
triangle in the triangle kernel, from the same window coordinates.)"""
import numpy as np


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
