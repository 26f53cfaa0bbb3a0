"""Render the same GL calls on Mesa (llvmpipe through OSMesa, driven by PyOpenGL) and on softgl.

A *scene* is a function ``scene(gl, glu, width, height)`` that only uses the two namespaces it is
given; ``render_mesa`` passes PyOpenGL's OpenGL.GL / OpenGL.GLU, ``render_softgl`` softgl's.
Both return the colour buffer as an (H, W, 4) uint8 array, bottom row first (GL order).
"""
import os

import numpy as np

os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")

_mesa = None


class MesaUnavailable(RuntimeError):
    pass


def mesa():
    """(GL, GLU, osmesa) modules of PyOpenGL on OSMesa, or MesaUnavailable saying why."""
    global _mesa
    if _mesa is None:
        if os.environ.get("PYOPENGL_PLATFORM") != "osmesa":
            raise MesaUnavailable("PYOPENGL_PLATFORM must be 'osmesa' before OpenGL is imported")
        try:
            from OpenGL import GL, GLU, osmesa
            osmesa.OSMesaCreateContextExt          # resolves libOSMesa
        except Exception as e:  # ImportError, NullFunctionError, OSError
            raise MesaUnavailable(f"Mesa's OSMesa is not usable ({e}); install Debian's"
                                  " libosmesa6 (make test does this)") from e
        _mesa = (GL, GLU, osmesa)
    return _mesa


def render_mesa(scene, width, height):
    GL, GLU, osmesa = mesa()
    from OpenGL import arrays
    ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, 0, None)
    buf = arrays.GLubyteArray.zeros((height, width, 4))
    try:
        if not osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, width, height):
            raise MesaUnavailable("OSMesaMakeCurrent failed")
        scene(GL, GLU, width, height)
        GL.glFinish()
        data = GL.glReadPixels(0, 0, width, height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        return np.frombuffer(data, np.uint8).reshape(height, width, 4).copy()
    finally:
        osmesa.OSMesaDestroyContext(ctx)


def render_softgl(scene, width, height):
    import softgl
    from softgl import gl, glu
    softgl.Context(width, height)
    scene(gl, glu, width, height)
    gl.glFinish()
    data = gl.glReadPixels(0, 0, width, height, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    return np.frombuffer(data, np.uint8).reshape(height, width, 4).copy()


def compare(ref, out, tol=2, max_frac=0.005, max_mean=0.5):
    """The differential criterion: at most ``max_frac`` of the pixels differ by more than
    ``tol``/255 in any of R, G, B, and the mean absolute difference is at most ``max_mean``/255.
    Returns (ok, fraction of bad pixels, mean absolute difference)."""
    d = np.abs(ref[..., :3].astype(np.int16) - out[..., :3].astype(np.int16))
    frac = float((d.max(axis=-1) > tol).mean())
    mean = float(d.mean())
    return frac <= max_frac and mean <= max_mean, frac, mean


def save_diff(path_stem, ref, out):
    """Write reference / result / difference images (top row first) for a person to look at."""
    from PIL import Image
    os.makedirs(os.path.dirname(path_stem) or ".", exist_ok=True)
    d = np.abs(ref.astype(np.int16) - out.astype(np.int16)).max(axis=-1)
    diff = np.zeros(ref.shape[:2] + (3,), np.uint8)
    diff[..., 0] = np.where(d > 2, 255, 0)
    diff[..., 1] = np.clip(d * 16, 0, 255)
    paths = []
    for name, img in (("reference", ref[..., :3]), ("result", out[..., :3]), ("difference", diff)):
        p = f"{path_stem}-{name}.png"
        Image.fromarray(np.ascontiguousarray(img[::-1])).save(p)
        paths.append(p)
    return paths
