"""``softgl explain --pixel X,Y [--frames N] [--json] [--terms OUT.png] PROGRAM.py [args]`` and
``softgl demo --explain X,Y``: the story of one pixel of a program's frame, or of the lecture
scene.  A bad pixel, a frame past the program's end or an unwritable output is one line on
stderr and exit status 2 (the caller's UsageError)."""
import argparse
import contextlib
import json
import os
import re
import sys

import numpy as np

from .. import gl, glu
from ..context import Context
from ..demo import lecture_scene
from ..glut.window import parse_keys
from ..run import run as run_program
from . import record, replay, terms


def pixel(text):
    """"X,Y" -> (x, y) ints (argparse type)."""
    try:
        x, y = (int(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"a pixel is X,Y in window coordinates (origin "
                                         f"bottom-left), e.g. 320,240; got {text!r}") from None
    return x, y


def dumps(obj):
    """JSON with one key per line and each list of numbers on one line."""
    text = json.dumps(obj, indent=1)
    return re.sub(r"\[\s*([-0-9.eE+,\s]*|[-0-9.eE+,\snul]*)\s*\]",
                  lambda m: "[" + ", ".join(v.strip() for v in m.group(1).split(",")
                                            if v.strip()) + "]", text)


def add_parser(sub, positive, size):
    e = sub.add_parser("explain", help="why one pixel of a GLUT program's frame has its colour",
                       description="Run a PyOpenGL/GLUT program as softgl run does, recording its"
                       " draws, and tell the story of one pixel of frame N: every fragment that"
                       " reached it, its tests, the lighting equation term by term and its texturing.")
    e.add_argument("--pixel", type=pixel, required=True, metavar="X,Y",
                   help="window coordinates, origin bottom-left (as glReadPixels)")
    e.add_argument("--frames", type=positive, default=1, metavar="N",
                   help="explain the pixel in frame N (default 1)")
    e.add_argument("--json", action="store_true", help="print the story as JSON")
    e.add_argument("--terms", metavar="OUT.png",
                   help="also write the frame's lighting terms as one labelled sheet")
    e.add_argument("--size", type=size, metavar="WxH", help="override the window size")
    e.add_argument("--keys", default="", metavar="KEYS",
                   help='keys for the keyboard callback before frames 2, 3, ... (as softgl run)')
    e.add_argument("program", metavar="PROGRAM.py", help="the program to run")
    e.add_argument("args", nargs=argparse.REMAINDER, help="the program's own arguments")
    return e


def _check_output(path, usage_error):
    if path is None:
        return
    if not path.lower().endswith(".png"):
        raise usage_error(f"--terms writes a PNG: its name must end in .png, got {path}")
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder) or not os.access(folder, os.W_OK):
        raise usage_error(f"cannot write {path}: folder {folder} is missing or not writable")


def _tell(frame, x, y, as_json, terms_path, usage_error):
    try:
        story = replay.explain(frame, x, y)
    except replay.ExplainError as e:
        raise usage_error(str(e)) from None
    print(dumps(story.to_dict()) if as_json else str(story))
    if terms_path:
        terms.save_sheet(terms.term_images(frame), terms_path)
        print(f"wrote {terms_path} (the lighting terms of the frame)", file=sys.stderr)
    return 0


def run(args, usage_error):
    """softgl explain: returns the exit status."""
    if not os.path.isfile(args.program):
        raise usage_error(f"no such program: {args.program}")
    _check_output(args.terms, usage_error)
    try:
        keys = parse_keys(args.keys)
    except ValueError as e:
        raise usage_error(str(e)) from None
    want = args.frames
    captured = {}

    def on_frame(index, image):
        if index != want - 1:
            return
        for rec in list(record.LIVE):          # the context whose picture this frame is
            fb = rec.ctx.framebuffer
            if fb.color.shape == image.shape and np.array_equal(fb.color[::-1], image):
                captured["frame"] = rec.frame(copy_final=True)
                return

    saved = Context.record_default
    Context.record_default = True
    try:
        # the program's own prints go to stderr: stdout is the story
        with contextlib.redirect_stdout(sys.stderr):
            status, sink = run_program(args.program, args.args, frames=want, output=None,
                                       size=args.size, keys=keys, progress=False,
                                       on_frame=on_frame)
    finally:
        Context.record_default = saved
    if "frame" not in captured:
        if sink.count < want:
            raise usage_error(f"{os.path.basename(args.program)} made {sink.count} frame"
                              f"{'s' * (sink.count != 1)}: there is no frame {want} to explain")
        raise usage_error(f"frame {want} of {os.path.basename(args.program)} is no softgl "
                          "context's picture: nothing to explain")
    x, y = args.pixel
    _tell(captured["frame"], x, y, args.json, args.terms, usage_error)
    return status


def demo(args, usage_error):
    """softgl demo --explain X,Y: the lecture scene at --size, recorded, and the pixel's story."""
    w, h = args.size
    x, y = args.explain
    ctx = Context(w, h, record=True)
    lecture_scene(gl, glu, w, h, shading=args.shading, specular=args.specular)
    gl.glFinish()
    return _tell(ctx.recorder.frame(), x, y, False, None, usage_error)
