"""Random GL call sequences against a fresh context (hypothesis).

Every case checks: the process survives; only documented exceptions escape (softgl.GLError,
TypeError, ValueError); nothing is written outside the viewport and scissor boxes the draws
used (a canary in the colour, depth and stencil buffers); the buffers keep their shapes and
dtypes; a call that raises leaves the GL state as it was.

    python -m tests.fuzz [--cases N] [--textured]   # make fuzz: at least 100,000 sequences
"""
import copy
import sys
from array import array

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import softgl
from softgl import gl, glu

W, H = 24, 20
NASTY = [float("nan"), float("inf"), -float("inf"), 1e30, -1e30, 1e-310, 0.0, -0.0, 5e5, 1.0,
         -1.0, 0.5]
MODES = [gl.GL_POINTS, gl.GL_LINES, gl.GL_LINE_STRIP, gl.GL_LINE_LOOP, gl.GL_TRIANGLES,
         gl.GL_TRIANGLE_STRIP, gl.GL_TRIANGLE_FAN, gl.GL_QUADS, gl.GL_QUAD_STRIP, gl.GL_POLYGON]
ENUMS = MODES + [gl.GL_DEPTH_TEST, gl.GL_BLEND, gl.GL_CULL_FACE, gl.GL_LIGHTING, gl.GL_LIGHT0,
                 gl.GL_LIGHT7, gl.GL_STENCIL_TEST, gl.GL_SCISSOR_TEST, gl.GL_NORMALIZE,
                 gl.GL_COLOR_MATERIAL, gl.GL_POLYGON_OFFSET_FILL, gl.GL_FRONT, gl.GL_BACK,
                 gl.GL_LESS, gl.GL_GREATER, gl.GL_ALWAYS, gl.GL_SRC_ALPHA, gl.GL_ONE,
                 gl.GL_INCR, gl.GL_INVERT, gl.GL_FLAT, gl.GL_SMOOTH, gl.GL_PHONG_WIN,
                 gl.GL_MODELVIEW, gl.GL_PROJECTION, gl.GL_LINE_STIPPLE, gl.GL_FOG,
                 gl.GL_CLIP_PLANE0, gl.GL_CLIP_PLANE5, gl.GL_POINT, gl.GL_LINE, gl.GL_FILL,
                 gl.GL_FRONT_AND_BACK, gl.GL_COMPILE, gl.GL_COMPILE_AND_EXECUTE, gl.GL_EXP2,
                 gl.GL_COLOR_LOGIC_OP, gl.GL_POLYGON_STIPPLE,
                 gl.GL_TEXTURE_2D, gl.GL_TEXTURE_1D, gl.GL_TEXTURE_GEN_S, gl.GL_TEXTURE_GEN_T,
                 gl.GL_TEXTURE,
                 0, 1, 0x1234, 0xFFFF, -1]
# texturing: small and odd sizes, every filter and wrap, bad values among them
TEX_FORMATS = [gl.GL_RGB, gl.GL_RGBA, gl.GL_LUMINANCE, gl.GL_ALPHA, gl.GL_LUMINANCE_ALPHA, 0]
TEX_PARAMS = [gl.GL_TEXTURE_MIN_FILTER, gl.GL_TEXTURE_MAG_FILTER, gl.GL_TEXTURE_WRAP_S,
              gl.GL_TEXTURE_WRAP_T, gl.GL_TEXTURE_BASE_LEVEL, gl.GL_TEXTURE_MAX_LEVEL]
TEX_VALUES = [gl.GL_NEAREST, gl.GL_LINEAR, gl.GL_NEAREST_MIPMAP_NEAREST,
              gl.GL_LINEAR_MIPMAP_NEAREST, gl.GL_NEAREST_MIPMAP_LINEAR, gl.GL_LINEAR_MIPMAP_LINEAR,
              gl.GL_REPEAT, gl.GL_CLAMP, gl.GL_CLAMP_TO_EDGE, gl.GL_MIRRORED_REPEAT,
              0, 1, 2, -1, 1000]

number = st.one_of(st.sampled_from(NASTY), st.floats(-4, 4, allow_nan=False, width=32))
small_int = st.integers(-40, 60)
coord = st.one_of(st.floats(-1.5, 1.5, allow_nan=False, width=32), st.sampled_from(NASTY))
enum = st.sampled_from(ENUMS)


def _call(name, *args):
    return (name, args)


# a complete texture, bound and on (what the draws after it sample, with any filter)
texture_on = st.builds(lambda *v: _call("texture_on", *v), st.integers(1, 9), st.integers(1, 9),
                       st.sampled_from(TEX_FORMATS[:-1]), st.sampled_from(TEX_VALUES[:6]),
                       st.sampled_from(TEX_VALUES[:2]), st.sampled_from(TEX_VALUES[6:10]),
                       st.sampled_from(TEX_VALUES[6:10]))

ops = st.one_of(
    st.builds(lambda c: _call("glEnable", c), enum),
    st.builds(lambda c: _call("glDisable", c), enum),
    st.builds(lambda m: _call("glBegin", m), enum),
    st.just(_call("glEnd")),
    st.builds(lambda x, y, z, w: _call("glVertex4f", x, y, z, w), number, number, number,
              st.sampled_from([1.0, 1.0, 0.0, -1.0, 1e-8, float("nan"), 2.0])),
    st.builds(lambda x, y: _call("glVertex2f", x, y), number, number),
    st.builds(lambda r, g, b, a: _call("glColor4f", r, g, b, a), number, number, number, number),
    st.builds(lambda x, y, z: _call("glNormal3f", x, y, z), number, number, number),
    st.builds(lambda *v: _call("glViewport", *v), small_int, small_int, small_int, small_int),
    st.builds(lambda *v: _call("glScissor", *v), small_int, small_int, small_int, small_int),
    st.builds(lambda m: _call("glMatrixMode", m), enum),
    st.just(_call("glPushMatrix")), st.just(_call("glPopMatrix")), st.just(_call("glLoadIdentity")),
    st.builds(lambda m: _call("glLoadMatrixf", m), st.lists(number, min_size=16, max_size=16)),
    st.builds(lambda a, x, y, z: _call("glRotatef", a, x, y, z), number, number, number, number),
    st.builds(lambda x, y, z: _call("glScalef", x, y, z), number, number, number),
    st.builds(lambda *v: _call("glFrustum", *v), number, number, number, number, number, number),
    st.builds(lambda *v: _call("glOrtho", *v), number, number, number, number, number, number),
    st.builds(lambda f: _call("glDepthFunc", f), enum),
    st.builds(lambda s, d: _call("glBlendFunc", s, d), enum, enum),
    st.builds(lambda f, r, m: _call("glStencilFunc", f, r, m), enum, small_int, small_int),
    st.builds(lambda a, b, c: _call("glStencilOp", a, b, c), enum, enum, enum),
    st.builds(lambda m: _call("glShadeModel", m), enum),
    st.builds(lambda s: _call("glPointSize", s), number),
    st.builds(lambda s: _call("glLineWidth", s), number),
    st.builds(lambda f, u: _call("glPolygonOffset", f, u), number, number),
    st.builds(lambda m: _call("glClear", m), st.sampled_from([0x4000, 0x100, 0x400, 0x4500, 0x1, 0]),),
    st.builds(lambda *v: _call("glReadPixels", *v), small_int, small_int, small_int, small_int,
              st.sampled_from([gl.GL_RGBA, gl.GL_RGB, gl.GL_DEPTH_COMPONENT, gl.GL_STENCIL_INDEX, 0]),
              st.sampled_from([gl.GL_UNSIGNED_BYTE, gl.GL_FLOAT, gl.GL_UNSIGNED_INT, 0])),
    st.builds(lambda v: _call("glLightModeli", gl.GL_LIGHT_MODEL_TWO_SIDE, v), st.integers(-1, 2)),
    st.builds(lambda v: _call("glLightModeli", gl.GL_LIGHT_MODEL_LOCAL_VIEWER, v), st.integers(0, 1)),
    st.builds(lambda f, m: _call("glColorMaterial", f, m), enum,
              st.sampled_from([gl.GL_AMBIENT_AND_DIFFUSE, gl.GL_DIFFUSE, gl.GL_EMISSION, 0])),
    st.builds(lambda m: _call("glFrontFace", m), st.sampled_from([gl.GL_CW, gl.GL_CCW, 0])),
    st.builds(lambda m: _call("glCullFace", m), enum),
    st.builds(lambda p, v: _call("glLightfv", gl.GL_LIGHT0, p, v),
              st.sampled_from([gl.GL_POSITION, gl.GL_DIFFUSE, gl.GL_SPOT_DIRECTION, gl.GL_AMBIENT, 0]),
              st.lists(number, min_size=4, max_size=4)),
    st.builds(lambda p, v: _call("glLightf", gl.GL_LIGHT0, p, v),
              st.sampled_from([gl.GL_SPOT_CUTOFF, gl.GL_SPOT_EXPONENT, gl.GL_LINEAR_ATTENUATION]),
              number),
    st.builds(lambda v: _call("glMaterialf", gl.GL_FRONT, gl.GL_SHININESS, v), number),
    st.builds(lambda n, k: _call("arrays", n, k), st.integers(0, 12), st.integers(0, 16)),
    st.builds(lambda m, i: _call("elements", m, i), enum, st.lists(st.integers(0, 40), max_size=12)),
    st.builds(lambda m, f, c: _call("glDrawArrays", m, f, c), enum, st.integers(-2, 8), st.integers(-2, 20)),
    # the classic calls: polygon modes, stipple, fog, clip planes, pixel rectangles, lists
    st.builds(lambda f, m: _call("glPolygonMode", f, m), enum, enum),
    st.builds(lambda f, p: _call("glLineStipple", f, p), small_int, st.integers(-5, 0x1FFFF)),
    st.builds(lambda p, v: _call("glFogf", p, v),
              st.sampled_from([gl.GL_FOG_START, gl.GL_FOG_END, gl.GL_FOG_DENSITY, gl.GL_FOG_MODE, 0]),
              st.one_of(number, st.sampled_from([float(gl.GL_LINEAR), float(gl.GL_EXP)]))),
    st.builds(lambda p, v: _call("glClipPlane", p, v), enum, st.lists(number, min_size=4, max_size=4)),
    st.builds(lambda *v: _call("glRasterPos4f", *v), number, number, number, number),
    st.builds(lambda w, h, xo, yo, xm, ym: _call("glBitmap", w, h, xo, yo, xm, ym, bytes(range(256)) * 4),
              st.integers(-1, 40), st.integers(-1, 30), number, number, number, number),
    st.builds(lambda w, h, f: _call("glDrawPixels", w, h, f, gl.GL_UNSIGNED_BYTE, bytes(4 * 40 * 40)),
              st.integers(-1, 40), st.integers(-1, 40),
              st.sampled_from([gl.GL_RGBA, gl.GL_RGB, gl.GL_LUMINANCE, gl.GL_DEPTH_COMPONENT, 0])),
    st.builds(lambda x, y: _call("glPixelZoom", x, y), number, number),
    st.builds(lambda *v: _call("glRectf", *v), number, number, number, number),
    st.builds(lambda n, m: _call("glNewList", n, m), st.integers(-1, 3), enum),
    st.just(_call("glEndList")),
    st.builds(lambda n: _call("glCallList", n), st.integers(0, 3)),
    st.builds(lambda m: _call("glPushAttrib", m), st.sampled_from([0xFFFFFFFF, 0x8, 0x1000, 0x40])),
    st.builds(lambda o: _call("glLogicOp", o), st.sampled_from([gl.GL_XOR, gl.GL_SET, gl.GL_CLEAR, 0])),
    st.builds(lambda e: _call("glBlendEquation", e),
              st.sampled_from([gl.GL_FUNC_SUBTRACT, gl.GL_MIN, gl.GL_MAX, gl.GL_FUNC_ADD, 0])),
    st.builds(lambda *v: _call("glCopyPixels", *v), small_int, small_int, small_int, small_int,
              st.sampled_from([gl.GL_COLOR, gl.GL_DEPTH, gl.GL_STENCIL, 0])),
    st.just(_call("glPopAttrib")),
    # texturing (softgl.fragment._texture*: texel addresses come from the coordinates)
    st.builds(lambda w, h, lvl, f: _call("teximage", w, h, lvl, f), st.integers(-1, 9),
              st.integers(-1, 9), st.integers(-1, 4), st.sampled_from(TEX_FORMATS)),
    st.builds(lambda w, f: _call("teximage1d", w, f), st.integers(-1, 9),
              st.sampled_from(TEX_FORMATS)),
    st.builds(lambda p, v: _call("glTexParameteri", gl.GL_TEXTURE_2D, p, v),
              st.sampled_from(TEX_PARAMS), st.sampled_from(TEX_VALUES)),
    st.builds(lambda p, v: _call("glTexParameterf", gl.GL_TEXTURE_2D, p, v),
              st.sampled_from([gl.GL_TEXTURE_MIN_LOD, gl.GL_TEXTURE_MAX_LOD,
                               gl.GL_TEXTURE_LOD_BIAS]), number),
    st.builds(lambda s_, t, r, q: _call("glTexCoord4f", s_, t, r, q), number, number, number,
              number),
    st.builds(lambda s_, t: _call("glTexCoord2f", s_, t), number, number),
    st.builds(lambda m: _call("glTexEnvi", gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, m),
              st.sampled_from([gl.GL_MODULATE, gl.GL_DECAL, gl.GL_BLEND, gl.GL_REPLACE, gl.GL_ADD,
                               0])),
    st.builds(lambda c, m: _call("glTexGeni", c, gl.GL_TEXTURE_GEN_MODE, m),
              st.sampled_from([gl.GL_S, gl.GL_T, gl.GL_R, gl.GL_Q]),
              st.sampled_from([gl.GL_OBJECT_LINEAR, gl.GL_EYE_LINEAR, gl.GL_SPHERE_MAP, 0])),
    st.builds(lambda n: _call("glBindTexture", gl.GL_TEXTURE_2D, n), st.integers(0, 3)),
    texture_on,
    # a whole primitive in one step (random steps rarely complete one): mostly on-screen
    # vertices, hostile ones among them, each with texture coordinates
    st.builds(lambda m, v: _call("prim", m, v), st.sampled_from(MODES + [0x1234]),
              st.lists(st.tuples(coord, coord, coord, st.sampled_from([1.0, 1.0, 0.5, 0.0, -1.0]),
                                 number, number), max_size=9)),
    st.builds(lambda u: _call("glActiveTexture", gl.GL_TEXTURE0 + u), st.sampled_from([0, 1, 5])),
)


def clip_box(ctx):
    """The pixels a draw may touch now: framebuffer ∩ viewport (∩ scissor)."""
    from softgl.raster.setup import clip_rect
    s = ctx.state
    return clip_rect(s.viewport, s.scissor, s.enabled[gl.GL_SCISSOR_TEST], W, H)


DRAWS = {"glEnd", "glDrawArrays", "elements", "glDrawElements", "glRectf", "prim"}
WINDOW_DRAWS = {"glBitmap", "glDrawPixels", "glCopyPixels"}     # limited by the window and scissor, not the viewport
ANYWHERE = {"glCallList", "glEndList"}         # a list may change the viewport as it replays


def clear_box(ctx):
    """The pixels glClear may touch now: the scissor box when the test is on, else all."""
    s = ctx.state
    if not s.enabled[gl.GL_SCISSOR_TEST]:
        return 0, 0, W, H
    x, y, w, h = s.scissor
    return max(x, 0), max(y, 0), min(x + w, W), min(y + h, H)


def _texels(w, h):
    """Bytes enough for a w x h image of any format (4 bytes a texel, plus row padding), varied
    (16 bytes for a negative size, which is an error anyway)."""
    return (bytes(range(7, 256, 3)) * 8)[:4 * max(w, 0) * max(h, 0) + 16]


def run_sequence(seq):
    softgl.ERROR_CHECKING = True
    ctx = softgl.Context(W, H)
    fb = ctx.framebuffer
    fb.color[...] = (11, 22, 33, 44)
    fb.depth[...] = 12345
    fb.stencil[...] = 77
    allowed = np.zeros((H, W), bool)
    for name, args in seq:
        if name in DRAWS or name == "glClear" or name in WINDOW_DRAWS:
            x0, y0, x1, y1 = clip_box(ctx) if name in DRAWS else clear_box(ctx)
            allowed[y0:max(y1, y0), x0:max(x1, x0)] = True
        elif name in ANYWHERE:
            allowed[...] = True
        before = copy.deepcopy(ctx.state)
        try:
            if name == "arrays":                    # client arrays of n vertices, k colours
                n, k = args
                gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
                gl.glVertexPointer(3, gl.GL_FLOAT, 0, np.linspace(-1, 1, 3 * n, dtype=np.float32))
                if k:
                    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
                    gl.glColorPointer(4, gl.GL_UNSIGNED_BYTE, 0, np.arange(k * 4, dtype=np.uint8))
                else:
                    gl.glDisableClientState(gl.GL_COLOR_ARRAY)
            elif name == "prim":                    # (a glBegin that fails changes nothing)
                mode, vertices = args
                gl.glBegin(mode)
                for x, y, z, w, s_, t in vertices:
                    gl.glTexCoord2f(s_, t)
                    gl.glVertex4f(x, y, z, w)
                gl.glEnd()
            elif name == "texture_on":
                w, h, fmt, min_filter, mag_filter, wrap_s, wrap_t = args
                texels = _texels(w, h)
                if min_filter in (gl.GL_NEAREST, gl.GL_LINEAR):
                    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, fmt, w, h, 0, fmt, gl.GL_UNSIGNED_BYTE,
                                    texels)
                else:
                    glu.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, fmt, w, h, fmt, gl.GL_UNSIGNED_BYTE,
                                          texels)
                for pname, value in ((gl.GL_TEXTURE_MIN_FILTER, min_filter),
                                     (gl.GL_TEXTURE_MAG_FILTER, mag_filter),
                                     (gl.GL_TEXTURE_WRAP_S, wrap_s),
                                     (gl.GL_TEXTURE_WRAP_T, wrap_t)):
                    gl.glTexParameteri(gl.GL_TEXTURE_2D, pname, value)
                gl.glEnable(gl.GL_TEXTURE_2D)
            elif name in ("teximage", "teximage1d"):
                w, h, lvl, fmt = args if name == "teximage" else (args[0], 1, 0, args[1])
                texels = _texels(w, h)
                if name == "teximage":
                    gl.glTexImage2D(gl.GL_TEXTURE_2D, lvl, fmt, w, h, 0, fmt, gl.GL_UNSIGNED_BYTE,
                                    texels)
                else:
                    gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, fmt, w, 0, fmt, gl.GL_UNSIGNED_BYTE,
                                    texels)
            elif name == "elements":
                mode, idx = args
                gl.glDrawElements(mode, len(idx), gl.GL_UNSIGNED_INT, np.array(idx, np.uint32))
            else:
                getattr(gl, name)(*args)
        except (softgl.GLError, TypeError, ValueError) as e:
            # (a list that ran reports the failure of a command in it, after running on)
            from_list = getattr(e, "baseOperation", None) is not None and \
                getattr(e.baseOperation, "__name__", name) != name
            if isinstance(e, softgl.GLError) and name != "glEnd" and not from_list:
                assert _same_state(before, ctx.state), f"{name}{args} changed state on error"
        assert fb.color.shape == (H, W, 4) and fb.color.dtype == np.uint8
        assert fb.depth.shape == (H, W) and fb.depth.dtype == np.uint32
        assert fb.stencil.shape == (H, W) and fb.stencil.dtype == np.uint8
    fb = ctx.framebuffer                        # (draws what is batched or queued first)
    outside = ~allowed
    assert (fb.color[outside] == (11, 22, 33, 44)).all(), "colour written outside the clip box"
    assert (fb.depth[outside] == 12345).all(), "depth written outside the clip box"
    assert (fb.stencil[outside] == 77).all(), "stencil written outside the clip box"


def _fields(v):
    """An object's attributes, its __slots__ included (a texture level keeps its texels in
    slots), or None for a plain value."""
    slots = []
    for cls in type(v).__mro__:
        names = cls.__dict__.get("__slots__", ())
        slots += [names] if isinstance(names, str) else list(names)
    if not hasattr(v, "__dict__") and not slots:
        return None
    fields = dict(vars(v)) if hasattr(v, "__dict__") else {}
    for name in slots:
        if name not in ("__dict__", "__weakref__") and hasattr(v, name):
            fields[name] = getattr(v, name)
    return fields


def _same_state(a, b):
    def norm(v):
        if isinstance(v, np.ndarray):
            return ("nd", v.shape, v.tobytes())
        if isinstance(v, array):                   # immediate-mode buffers: compare the bits
            return ("array", v.tobytes())
        if isinstance(v, dict):
            return tuple(sorted((k, norm(x)) for k, x in v.items()))
        if isinstance(v, (list, tuple)):
            return tuple(norm(x) for x in v)
        fields = _fields(v)
        if fields is not None:
            return tuple(sorted((k, norm(x)) for k, x in fields.items()))
        if isinstance(v, float) and v != v:
            return "nan"
        return v
    return norm(a) == norm(b)


sequences = st.lists(ops, min_size=1, max_size=30)
# the same, after a complete texture is bound and on (--textured): the draws sample it
textured_sequences = st.builds(lambda first, rest: [first] + rest, texture_on, sequences)


def make_test(max_examples, deadline=None):
    @settings(max_examples=max_examples, deadline=deadline, database=None,
              suppress_health_check=list(HealthCheck))
    @given(sequences)
    def fuzz(seq):
        run_sequence(seq)
    return fuzz


def main(argv=None):
    import argparse
    ap = argparse.ArgumentParser(prog="python -m tests.fuzz")
    ap.add_argument("--cases", type=int, default=100_000)
    ap.add_argument("--textured", action="store_true",
                    help="every sequence starts with a complete texture bound and on")
    args = ap.parse_args(argv)
    counter = {"ran": 0}

    @settings(max_examples=args.cases, deadline=None, database=None,
              suppress_health_check=list(HealthCheck))
    @given(textured_sequences if args.textured else sequences)
    def fuzz(seq):
        counter["ran"] += 1
        if counter["ran"] % 5000 == 0:
            print(f"  {counter['ran']} sequences ...", flush=True)
        run_sequence(seq)
    failed = 0
    try:
        fuzz()
    except Exception as e:                       # hypothesis re-raises the shrunk failure
        failed = 1
        import traceback
        traceback.print_exc()
        print(f"FAILED: {type(e).__name__}: {e}", file=sys.stderr)
    print(f"fuzz: {counter['ran'] - failed} passed, {failed} failed")
    return failed


if __name__ == "__main__":
    sys.exit(main())
