"""GLUT's bitmap fonts: glutBitmapCharacter / glutBitmapString / glutBitmapWidth.

Each GLUT font keeps freeglut's metrics — its line height, its descent and the advance of every
character, measured on freeglut by tools/glut_font_metrics.py — so text moves the raster
position exactly as it does there.  The glyph shapes are drawn from the font Pillow ships
(ImageFont.load_default) into each character's cell, turned into bitmaps once per character,
and drawn with glBitmap at the raster position.  (They are not GLUT's X11 glyphs: text is left
out of pixel comparisons with freeglut.)
"""
import numpy as np

from .. import gl

# name: (line height, descent, advances of the characters 32..126), from freeglut 3.4
METRICS = {
    "GLUT_BITMAP_8_BY_13": (14, 2,
        "8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 "
        "8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 8 "
        "8 8 8 8 8 8 8 8 8 8 8"),
    "GLUT_BITMAP_9_BY_15": (16, 3,
        "9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 "
        "9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 9 "
        "9 9 9 9 9 9 9 9 9 9 9"),
    "GLUT_BITMAP_TIMES_ROMAN_10": (14, 3,
        "2 3 4 5 5 8 8 3 4 4 5 6 3 7 3 3 5 5 5 5 5 5 5 5 5 5 3 3 5 6 5 4 9 8 6 7 7 6 6 7 8 4 "
        "4 7 6 10 8 7 6 7 7 5 6 8 8 10 8 8 6 3 3 3 5 5 3 4 5 4 5 4 4 5 5 3 3 5 4 8 5 5 5 5 4 "
        "4 4 5 5 8 6 5 5 4 2 4 7"),
    "GLUT_BITMAP_TIMES_ROMAN_24": (29, 5,
        "6 8 10 13 12 19 18 8 8 8 12 14 7 14 6 7 12 12 12 12 12 12 12 12 12 12 6 7 13 14 13 "
        "11 22 17 16 16 17 15 14 18 19 8 11 17 14 22 18 18 15 18 16 13 16 18 17 23 18 16 15 8 "
        "7 8 11 13 7 11 12 11 12 11 7 12 13 6 6 12 6 20 13 12 12 12 8 10 7 13 11 17 13 11 10 "
        "10 6 10 13"),
    "GLUT_BITMAP_HELVETICA_10": (14, 2,
        "3 3 4 6 6 9 8 3 4 4 4 6 3 7 3 3 6 6 6 6 6 6 6 6 6 6 3 3 6 5 6 6 11 7 7 8 8 7 6 8 8 3 "
        "5 7 6 9 8 8 7 8 7 7 5 8 7 9 7 7 7 3 3 3 6 6 3 5 6 5 6 5 4 6 6 2 2 5 2 8 6 6 6 6 4 5 "
        "4 5 6 8 6 5 5 3 3 3 7"),
    "GLUT_BITMAP_HELVETICA_12": (16, 3,
        "4 3 5 7 7 11 9 3 4 4 5 7 4 8 3 4 7 7 7 7 7 7 7 7 7 7 3 3 7 7 7 7 12 9 8 9 9 8 8 9 9 "
        "3 7 8 7 11 9 10 8 10 8 8 7 8 9 11 9 9 9 3 4 3 6 7 3 7 7 7 7 7 3 7 7 3 3 6 3 9 7 7 7 "
        "7 4 6 3 7 7 9 6 7 6 4 3 4 7"),
    "GLUT_BITMAP_HELVETICA_18": (23, 4,
        "5 6 5 10 10 16 13 4 6 6 7 10 5 11 5 5 10 10 10 10 10 10 10 10 10 10 5 5 10 11 10 10 "
        "18 12 13 14 13 11 11 14 13 6 10 13 10 16 13 15 12 15 12 13 12 13 14 18 13 14 12 5 5 "
        "5 9 10 4 9 11 10 11 10 6 11 10 4 4 9 4 14 10 11 11 11 6 9 6 10 10 14 10 10 9 6 4 6 "
        "10"),
}


class BitmapFont:
    def __init__(self, name):
        height, descent, widths = METRICS[name]
        self.name = name
        self.height = height          # GLUT's line height in pixels
        self.descent = descent        # pixels below the baseline
        self.widths = dict(zip(range(32, 127), map(int, widths.split())))
        self._glyphs = {}
        self._font = None

    def __repr__(self):
        return f"<GLUT font {self.name}>"

    def advance(self, ch):
        """freeglut's advance of ``ch``; characters outside its table advance like a space."""
        return self.widths.get(ord(ch), self.widths[32]) if len(ch) == 1 else 0

    def _pillow_font(self):
        if self._font is None:
            from PIL import ImageFont
            self._font = ImageFont.load_default(size=max(self.height - self.descent, 6))
        return self._font

    def glyph(self, ch):
        """(width, height, xorig, yorig, advance, packed rows bottom first) for character ch."""
        g = self._glyphs.get(ch)
        if g is None:
            g = self._glyphs[ch] = self._render(ch)
        return g

    def _render(self, ch):
        from PIL import Image, ImageDraw
        advance = self.advance(ch)
        width, height = max(advance, 1), self.height
        img = Image.new("L", (width, height), 0)
        font = self._pillow_font()
        # in the fixed-width fonts each glyph is centred in its cell
        fixed = len(set(self.widths.values())) == 1
        x = max((advance - font.getlength(ch)) / 2, 0) if fixed else 0
        ImageDraw.Draw(img).text((x, height - self.descent), ch, fill=255, font=font,
                                 anchor="ls")
        bits = np.asarray(img)[::-1] >= 128           # rows bottom first, as glBitmap reads
        return width, height, 0.0, float(self.descent), float(advance), \
            np.packbits(bits, axis=1, bitorder="big")


GLUT_BITMAP_8_BY_13 = BitmapFont("GLUT_BITMAP_8_BY_13")
GLUT_BITMAP_9_BY_15 = BitmapFont("GLUT_BITMAP_9_BY_15")
GLUT_BITMAP_TIMES_ROMAN_10 = BitmapFont("GLUT_BITMAP_TIMES_ROMAN_10")
GLUT_BITMAP_TIMES_ROMAN_24 = BitmapFont("GLUT_BITMAP_TIMES_ROMAN_24")
GLUT_BITMAP_HELVETICA_10 = BitmapFont("GLUT_BITMAP_HELVETICA_10")
GLUT_BITMAP_HELVETICA_12 = BitmapFont("GLUT_BITMAP_HELVETICA_12")
GLUT_BITMAP_HELVETICA_18 = BitmapFont("GLUT_BITMAP_HELVETICA_18")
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
    return _font(font).advance(_char(character))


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
