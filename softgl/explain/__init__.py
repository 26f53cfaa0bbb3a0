"""softgl explain: why a pixel has its colour.

    ctx = softgl.Context(w, h, record=True)     # keeps a log of the frame's draws
    ...draw...
    story = ctx.explain(x, y)                   # GL window coordinates, as glReadPixels
    print(story); story.to_dict()
    ctx.terms(); ctx.save_terms("terms.png")    # one float image per lighting term

record.py keeps the log (the pipeline hands it each draw's Draw and batch through
``ctx.recorder``), replay.py re-runs the recorded draws at one pixel, equation.py is the
lighting equation term by term, story.py the report, terms.py the term images, cli.py the
``softgl explain`` command.  Importing this package lets softgl.Context(record=True) build its
recorder (softgl/__init__.py imports it).
"""
from ..context import Context
from .record import Recorder
from .replay import ExplainError
from .story import Story

Context.recorder_factory = Recorder

__all__ = ["Recorder", "Story", "ExplainError"]
