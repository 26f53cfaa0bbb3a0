"""Setup that happens before the triangle kernel, vectorised across the primitives of a draw:
the clip rectangle, and lines turned into the parallelograms llvmpipe draws them as.  (The
triangles' own setup - orientation, tie rule, bounding box, plane equations - happens per
triangle inside softgl.raster._kernels.draw_triangles; snapping in the vertex stage.)
"""
import numpy as np

from ..framebuffer import DEPTH_MAX
from ..vertex.viewport import SUBPIXEL

MAX_WIDTH = 255.0                  # largest point size / line width (as Mesa's llvmpipe)
# Smallest resolvable depth difference of the 24-bit buffer, as llvmpipe scales polygon offset
# units (lp_setup: mrd of a unorm24 buffer).
DEPTH_MRD = 1.0 / DEPTH_MAX


def clip_rect(viewport, scissor, scissor_on, width, height):
    """framebuffer ∩ viewport (∩ scissor): (x0, y0, x1, y1), x1/y1 exclusive, as int64."""
    vx, vy, vw, vh = viewport
    x0, y0, x1, y1 = max(vx, 0), max(vy, 0), min(vx + vw, width), min(vy + vh, height)
    if scissor_on:
        sx, sy, sw, sh = scissor
        x0, y0, x1, y1 = max(x0, sx), max(y0, sy), min(x1, sx + sw), min(y1, sy + sh)
    return np.array([x0, y0, max(x1, x0), max(y1, y0)], np.int64)


def _sign(x):
    return x >= 0                                        # llvmpipe's sign(): true for x >= 0


def _frac(x):
    return x - np.floor(x)


def lines(wa, wb, width, height):
    """Aliased lines as llvmpipe draws them (lp_setup_line.c): each line becomes a parallelogram
    whose ends are moved by the diamond-exit rule, rasterized by the triangle rasterizer.

    wa, wb (L, 4): window x, y, z, 1/w of the endpoints.  Returns (L, 4, 2) snapped fixed-point
    corners (counter-clockwise in GL window space) and the (L,) x-major flags.

    llvmpipe rasterizes an OSMesa buffer upside down (y = 0 at the top, top-left fill rule),
    and its endpoint decisions depend on the direction of y, so they are made in that flipped
    space and the corners flipped back at the end."""
    f32 = np.float32
    v1 = wa[:, :2].astype(f32).copy()
    v2 = wb[:, :2].astype(f32).copy()
    v1[:, 1] = f32(height) - v1[:, 1]
    v2[:, 1] = f32(height) - v2[:, 1]
    dx = v1[:, 0] - v2[:, 0]
    dy = v1[:, 1] - v2[:, 1]
    x1d = v1[:, 0] - np.floor(v1[:, 0]) - f32(0.5)
    y1d = v1[:, 1] - np.floor(v1[:, 1]) - f32(0.5)
    x2d = v2[:, 0] - np.floor(v2[:, 0]) - f32(0.5)
    y2d = v2[:, 1] - np.floor(v2[:, 1]) - f32(0.5)
    fixed_width = int(np.floor(width + 0.5)) * SUBPIXEL
    xmajor = np.abs(dx) >= np.abs(dy)
    with np.errstate(divide="ignore", invalid="ignore"):
        dydx = np.where(xmajor, dy / dx, 0).astype(f32)
        dxdy = np.where(~xmajor, dx / dy, 0).astype(f32)
    # Rename to a major (m) / minor (n) frame so both branches share the code.
    m1d = np.where(xmajor, x1d, y1d)
    n1d = np.where(xmajor, y1d, x1d)
    m2d = np.where(xmajor, x2d, y2d)
    n2d = np.where(xmajor, y2d, x2d)
    dm = np.where(xmajor, dx, dy)
    dn = np.where(xmajor, dy, dx)
    slope = np.where(xmajor, dydx, dxdy)
    n1 = np.where(xmajor, v1[:, 1], v1[:, 0])
    n2 = np.where(xmajor, v2[:, 1], v2[:, 0])
    n2d = np.where((n2d == -0.5) & (dn < 0), f32(0.5), n2d)

    # Diamond exit rule for the start point (the x-major / y-major tests differ in which sign
    # test comes first, hence the two forms).
    inside1 = np.abs(x1d) + np.abs(y1d) < 0.5
    inter1 = _frac(n1) + m1d * slope
    hit1 = (inter1 < 1.0) & (inter1 > 0.0)
    ds_x = np.where(_sign(m1d) == _sign(-dm), False, np.where(_sign(-n1d) != _sign(dn), True, hit1))
    ds_y = np.where(_sign(-m1d) == _sign(dm), False, np.where(_sign(n1d) != _sign(-dn), True, hit1))
    draw_start = inside1 | np.where(xmajor, ds_x, ds_y)
    inside2 = np.abs(x2d) + np.abs(y2d) < 0.5
    inter2 = _frac(n2) + m2d * slope
    hit2_x = (inter2 < 1.0) & (inter2 > 0.0)
    hit2_y = (inter2 < 1.0) & (inter2 >= 0.0)
    de_x = np.where(_sign(m2d) != _sign(-dm), False, np.where(_sign(-n2d) == _sign(dn), True, hit2_x))
    de_y = np.where(_sign(-m2d) != _sign(dm), False, np.where(_sign(n2d) == _sign(-dn), True, hit2_y))
    draw_end = ~inside2 & np.where(xmajor, de_x, de_y)

    swap = np.where(xmajor, dx < 0, dy > 0)
    wds_y = np.where(swap, m1d > 0, m1d <= 0)      # llvmpipe with bottom_edge_rule off
    wde_y = np.where(swap, m2d <= 0, m2d > 0)
    wds_x = np.where(swap, m1d <= 0, m1d > 0)
    wde_x = np.where(swap, m2d > 0, m2d <= 0)
    will_start = np.where(xmajor, wds_x, wds_y)
    will_end = np.where(xmajor, wde_x, wde_y)
    # Offsets along the major axis that move an end across the pixel centre when needed.
    sgn = np.where(xmajor, np.where(swap, f32(-0.5), f32(0.5)), np.where(swap, f32(0.5), f32(-0.5)))
    off_start = np.where(will_start != draw_start, -m1d + sgn, f32(0)).astype(f32)
    off_end = np.where(will_end != draw_end, -m2d + sgn, f32(0)).astype(f32)
    # After the swap, v1's offset belongs to the far end and v2's to the near end.
    p1 = np.where(swap[:, None], v2, v1)
    p2 = np.where(swap[:, None], v1, v2)
    o1 = np.where(swap, off_end, off_start)           # offset of the (new) v1
    o2 = np.where(swap, off_start, off_end)
    o1n, o2n = o1 * slope, o2 * slope
    half = fixed_width // 2

    def snapf(a):
        return np.rint(a.astype(f32) * f32(SUBPIXEL)).astype(np.int64)

    q = np.empty((len(v1), 4, 2), np.int64)
    mx = xmajor
    # major-axis coordinate with offset, minor-axis coordinate with offset * slope
    p1x = np.where(mx, p1[:, 0] + o1, p1[:, 0] + o1n) - f32(0.5)
    p1y = np.where(mx, p1[:, 1] + o1n, p1[:, 1] + o1) - f32(0.5)
    p2x = np.where(mx, p2[:, 0] + o2, p2[:, 0] + o2n) - f32(0.5)
    p2y = np.where(mx, p2[:, 1] + o2n, p2[:, 1] + o2) - f32(0.5)
    X1, Y1, X2, Y2 = snapf(p1x), snapf(p1y), snapf(p2x), snapf(p2y)
    ex = np.where(mx, 0, half)                          # widen across the minor axis
    ey = np.where(mx, half, 0)
    q[:, 0, 0], q[:, 0, 1] = X1 - ex, Y1 - ey
    q[:, 1, 0], q[:, 1, 1] = X2 - ex, Y2 - ey
    q[:, 2, 0], q[:, 2, 1] = X2 + ex, Y2 + ey
    q[:, 3, 0], q[:, 3, 1] = X1 + ex, Y1 + ey
    # back to GL window space: y' = H - y; with the -0.5 pixel offset, Y' = (H - 1) * 256 - Y
    q[..., 1] = (height - 1) * SUBPIXEL - q[..., 1]
    return q, xmajor


def line_setup(wa, wb, ca, cb, width, height):
    """Lines (window endpoints wa, wb (L, 4) and their colours) -> vertices and triangles for
    the triangle kernel: each line's parallelogram as two triangles (the tie rule gives every
    pixel to exactly one).  Attributes vary along the major axis only (llvmpipe's "wide lines
    formula"): each corner gets the value of that linear function at the corner, so the plane
    through the corners is that function.

    Returns (win (4L, 4), fixed (4L, 2), colors (4L, K), tris (2L, 3))."""
    quads, xmajor = lines(wa, wb, width, height)
    xy = quads.astype(np.float64) / SUBPIXEL + 0.5                      # (L, 4, 2), exact
    ma = np.where(xmajor, wa[:, 0], wa[:, 1])[:, None]
    mb = np.where(xmajor, wb[:, 0], wb[:, 1])[:, None]
    m = np.where(xmajor[:, None], xy[..., 0], xy[..., 1])              # (L, 4)
    t = (m - ma) / (mb - ma)                                           # along the line
    oow = wa[:, 3:4] + t * (wb[:, 3:4] - wa[:, 3:4])
    z = wa[:, 2:3] + t * (wb[:, 2:3] - wa[:, 2:3])
    # colour / w is the linear quantity; the kernel multiplies the colour by the corner's 1/w
    cw = (ca * wa[:, 3:4])[:, None, :] + t[..., None] * (cb * wb[:, 3:4] - ca * wa[:, 3:4])[:, None, :]
    with np.errstate(divide="ignore", invalid="ignore"):
        colors = np.where(oow[..., None] != 0, cw / oow[..., None], ca[:, None, :])
    win = np.concatenate([xy, z[..., None], oow[..., None]], axis=-1).reshape(-1, 4)
    base = np.arange(len(wa))[:, None] * 4
    tris = np.concatenate([base + [0, 1, 2], base + [0, 2, 3]], axis=1).reshape(-1, 3)
    return (np.ascontiguousarray(win), np.ascontiguousarray(quads.reshape(-1, 2)),
            np.ascontiguousarray(colors.reshape(-1, ca.shape[1])),
            np.ascontiguousarray(tris.astype(np.int64)))


def stipple(wa, wb, ca, cb, resets, factor, pattern, budget=1 << 22):
    """Line stipple (3.5.2) as Mesa's draw module does it: each segment is cut into the runs of
    its pixels (along the major axis) whose pattern bit is set; the counter runs on across a
    strip and restarts where ``resets``.  Returns the pieces' endpoints and attributes."""
    f32 = np.float32
    with np.errstate(invalid="ignore"):
        length = np.maximum(np.abs(wb[:, 0] - wa[:, 0]).astype(f32),
                            np.abs(wb[:, 1] - wa[:, 1]).astype(f32)).astype(np.float64)
    length = np.where(np.isfinite(length), length, 0.0)
    steps = np.ceil(length).astype(np.int64)                   # pixels i = 0 .. ceil(len) - 1
    # The counter advances by each segment's pixel count (ceil of its length: measured
    # against Mesa 22.3) and restarts where ``resets``.
    before = np.cumsum(steps) - steps
    first_of_group = np.maximum.accumulate(np.where(resets, np.arange(len(resets)), 0))
    start = before - before[first_of_group]
    pieces = ([], [], [], [])
    lo = 0
    while lo < len(steps):                                     # chunks of bounded size
        hi = lo + max(int(np.searchsorted(np.cumsum(steps[lo:]), budget)), 1)
        _stipple_chunk(wa[lo:hi], wb[lo:hi], ca[lo:hi], cb[lo:hi], length[lo:hi], steps[lo:hi],
                       start[lo:hi], factor, pattern, pieces)
        lo = hi
    if not pieces[0]:
        return wa[:0], wb[:0], ca[:0], cb[:0]
    return tuple(np.vstack(p) for p in pieces)


def _stipple_chunk(wa, wb, ca, cb, length, steps, start, factor, pattern, out):
    total = int(steps.sum())
    if total == 0:
        return
    seg = np.repeat(np.arange(len(steps)), steps)
    first = np.cumsum(steps) - steps
    i = np.arange(total) - first[seg]
    on = ((pattern >> (((start[seg] + i) // factor) & 15)) & 1).astype(bool)
    prev = np.concatenate([[False], on[:-1]]) & (i > 0)
    nxt = np.concatenate([on[1:], [False]]) & (i < steps[seg] - 1)
    run_start = np.nonzero(on & ~prev)[0]
    run_end = np.nonzero(on & ~nxt)[0]
    s = seg[run_start]
    t0 = i[run_start] / length[s]
    last = i[run_end]
    t1 = np.where(last + 1 >= steps[s], 1.0, (last + 1) / length[s])
    t0, t1 = t0[:, None], t1[:, None]
    a, b = wa[s], wb[s]
    fa, fb = ca[s], cb[s]
    out[0].append(a + t0 * (b - a))
    out[1].append(a + t1 * (b - a))
    out[2].append(fa + t0 * (fb - fa))
    out[3].append(fa + t1 * (fb - fa))
