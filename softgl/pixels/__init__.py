"""Pixel transfer (3.6, 4.3): client memory <-> pixel values, for every call that moves pixel
rectangles (glDrawPixels, glBitmap, glReadPixels, glTexImage)."""
