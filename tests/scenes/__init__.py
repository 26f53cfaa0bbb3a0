"""Differential scenes: functions ``scene(gl, glu, width, height)`` rendered on Mesa and softgl.

Each module registers its scenes with ``@scene(name, width, height)``; tests/test_scenes.py runs
every registered scene both ways and compares the pixels.
"""
SCENES = {}


def scene(name, width=160, height=120):
    def register(fn):
        fn.size = (width, height)
        SCENES[name] = fn
        return fn
    return register


from . import accum, classic, core, evaluators, fog_coord, glu_tess_nurbs, lighting, nurbs, phong, pixel_rects, round2  # noqa: E402,F401  (register their scenes)
