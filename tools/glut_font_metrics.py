"""Measure GLUT's bitmap font metrics on freeglut (run under X: ``DISPLAY=:1 python
tools/glut_font_metrics.py``): each font's line height, descent and the advance of every
printable character.  softgl.glut.fonts keeps the numbers this prints, so that text laid out
with softgl's GLUT moves the raster position exactly as freeglut's does (the glyph shapes come
from Pillow's font)."""
import os

os.environ.setdefault("PYOPENGL_PLATFORM", "glx")

import numpy as np  # noqa: E402
from OpenGL import GL, GLUT  # noqa: E402

FONTS = ["GLUT_BITMAP_8_BY_13", "GLUT_BITMAP_9_BY_15", "GLUT_BITMAP_TIMES_ROMAN_10",
         "GLUT_BITMAP_TIMES_ROMAN_24", "GLUT_BITMAP_HELVETICA_10", "GLUT_BITMAP_HELVETICA_12",
         "GLUT_BITMAP_HELVETICA_18"]


def descent(font):
    """Rows below the baseline the glyphs reach: draw the descending letters, find the lowest."""
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glWindowPos2i(4, 40)
    for ch in b"gjpqy|_":
        GLUT.glutBitmapCharacter(font, ch)
    GL.glFinish()
    GL.glReadBuffer(GL.GL_BACK)
    px = np.frombuffer(GL.glReadPixels(0, 0, 200, 80, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE),
                       np.uint8).reshape(80, 200, 4)
    rows = np.nonzero(px[..., 0].any(axis=1))[0]
    return int(40 - rows.min()) if rows.size else 0


def main():
    GLUT.glutInit([])
    GLUT.glutInitDisplayMode(GLUT.GLUT_RGBA | GLUT.GLUT_DOUBLE)
    GLUT.glutInitWindowSize(200, 80)
    GLUT.glutCreateWindow(b"metrics")
    GL.glClearColor(0, 0, 0, 1)
    GL.glColor3f(1, 1, 1)
    for name in FONTS:
        font = getattr(GLUT, name)
        widths = [GLUT.glutBitmapWidth(font, c) for c in range(32, 127)]
        print(f'    "{name}": ({GLUT.glutBitmapHeight(font)}, {descent(font)}, '
              f'"{" ".join(map(str, widths))}"),')


if __name__ == "__main__":
    main()
