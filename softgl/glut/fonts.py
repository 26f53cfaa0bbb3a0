"""GLUT's bitmap fonts: glutBitmapCharacter / glutBitmapString / glutBitmapWidth.

Each GLUT font name keeps GLUT's glyph size (the cell height, and the advance of the fixed
fonts); the glyphs are drawn from the font Pillow ships (ImageFont.load_default), turned into
bitmaps once per character and drawn with glBitmap at the raster position, which advances as in
GLUT.  (They are not GLUT's X11 glyphs: text is left out of pixel comparisons with freeglut.)
"""
import numpy as np

from .. import gl


class BitmapFont:
    def __init__(self, name, height, descent, advance=None):
        self.name = name
        self.height = height          # GLUT's line height in pixels
        self.descent = descent        # pixels below the baseline
        self.advance = advance        # fixed advance (the 8x13 and 9x15 fonts), else None
        self._glyphs = {}
        self._font = None

    def __repr__(self):
        return f"<GLUT font {self.name}>"

    def _pillow_font(self):
        if self._font is None:
            from PIL import ImageFont
            try:
                self._font = ImageFont.load_default(size=self.height - self.descent + 2)
            except TypeError:                    # Pillow without FreeType sizes
                self._font = ImageFont.load_default()
        return self._font

    def glyph(self, ch):
        """(width, height, xorig, yorig, advance, packed rows bottom first) for character ch."""
        g = self._glyphs.get(ch)
        if g is None:
            g = self._glyphs[ch] = self._render(ch)
        return g

    def _render(self, ch):
        from PIL import Image, ImageDraw
        font = self._pillow_font()
        advance = self.advance or max(int(round(font.getlength(ch))), 1)
        width, height = max(advance, 1), self.height
        img = Image.new("L", (width, height), 0)
        ascent = height - self.descent
        ImageDraw.Draw(img).text((0, ascent), ch, fill=255, font=font, anchor="ls")
        bits = np.asarray(img)[::-1] >= 128           # rows bottom first, as glBitmap reads
        return width, height, 0.0, float(self.descent), float(advance), \
            np.packbits(bits, axis=1, bitorder="big")


GLUT_BITMAP_8_BY_13 = BitmapFont("GLUT_BITMAP_8_BY_13", 13, 3, 8)
GLUT_BITMAP_9_BY_15 = BitmapFont("GLUT_BITMAP_9_BY_15", 15, 4, 9)
GLUT_BITMAP_TIMES_ROMAN_10 = BitmapFont("GLUT_BITMAP_TIMES_ROMAN_10", 13, 3)
GLUT_BITMAP_TIMES_ROMAN_24 = BitmapFont("GLUT_BITMAP_TIMES_ROMAN_24", 28, 7)
GLUT_BITMAP_HELVETICA_10 = BitmapFont("GLUT_BITMAP_HELVETICA_10", 13, 3)
GLUT_BITMAP_HELVETICA_12 = BitmapFont("GLUT_BITMAP_HELVETICA_12", 16, 4)
GLUT_BITMAP_HELVETICA_18 = BitmapFont("GLUT_BITMAP_HELVETICA_18", 23, 5)
GLUT_STROKE_ROMAN = "GLUT_STROKE_ROMAN"
GLUT_STROKE_MONO_ROMAN = "GLUT_STROKE_MONO_ROMAN"


def _font(font):
    if not isinstance(font, BitmapFont):
        if font in (GLUT_STROKE_ROMAN, GLUT_STROKE_MONO_ROMAN):
            raise NotImplementedError("softgl's GLUT has no stroke fonts yet; use a bitmap font"
                                      " such as GLUT_BITMAP_HELVETICA_18")
        raise TypeError(f"not a GLUT bitmap font: {font!r}")
    return font


def _char(c):
    if isinstance(c, (bytes, bytearray)):
        return c.decode("latin-1")
    if isinstance(c, int):
        return chr(c)
    return str(c)


def glutBitmapCharacter(font, character):
    font = _font(font)
    ch = _char(character)
    if ch == "\n":
        return
    from ..gl import GL_UNPACK_ALIGNMENT, GL_UNPACK_LSB_FIRST, glPixelStorei, glGetIntegerv
    w, h, xo, yo, adv, rows = font.glyph(ch)
    align, lsb = int(glGetIntegerv(GL_UNPACK_ALIGNMENT)), int(glGetIntegerv(GL_UNPACK_LSB_FIRST))
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)            # as freeglut draws its glyphs
    glPixelStorei(GL_UNPACK_LSB_FIRST, 0)
    try:
        gl.glBitmap(w, h, xo, yo, adv, 0.0, rows.tobytes())
    finally:
        glPixelStorei(GL_UNPACK_ALIGNMENT, align)
        glPixelStorei(GL_UNPACK_LSB_FIRST, lsb)


def glutBitmapString(font, string):
    """freeglut: draw a whole string; a newline returns to the starting x one line down."""
    font = _font(font)
    text = _char(string) if isinstance(string, (bytes, bytearray)) else str(string)
    from ..gl import GL_CURRENT_RASTER_POSITION, glGetFloatv
    x0 = float(glGetFloatv(GL_CURRENT_RASTER_POSITION)[0])
    for ch in text:
        if ch == "\n":
            x, y = (float(v) for v in glGetFloatv(GL_CURRENT_RASTER_POSITION)[:2])
            gl.glBitmap(0, 0, 0, 0, x0 - x, -font.height, None)
        else:
            glutBitmapCharacter(font, ch)


def glutBitmapWidth(font, character):
    return int(_font(font).glyph(_char(character))[4])


def glutBitmapLength(font, string):
    text = _char(string) if isinstance(string, (bytes, bytearray)) else str(string)
    return sum(glutBitmapWidth(font, ch) for ch in text if ch != "\n")


def glutBitmapHeight(font):
    return _font(font).height


def glutStrokeCharacter(font, character):
    _font(font)


def glutStrokeString(font, string):
    _font(font)


def glutStrokeWidth(font, character):
    _font(font)


def glutStrokeLength(font, string):
    _font(font)
