"""The ``softgl`` command line: ``softgl demo`` renders the built-in scene."""
import argparse
import os
import sys
import time


class UsageError(Exception):
    pass


def _size(text):
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"size must look like 1280x720, got {text!r}") from None
    if not (1 <= w <= 16384 and 1 <= h <= 16384):
        raise argparse.ArgumentTypeError(f"size {w}x{h} must be between 1x1 and 16384x16384")
    return w, h


class _Parser(argparse.ArgumentParser):
    def error(self, message):                       # one line, no usage dump, exit 2
        raise UsageError(message)


def _parser():
    p = _Parser(prog="softgl", description="The OpenGL fixed-function pipeline, in Python.")
    sub = p.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    d = sub.add_parser("demo", help="render the built-in scene to a PNG")
    d.add_argument("--size", type=_size, default=(1280, 720), metavar="WxH",
                   help="image size (default 1280x720)")
    d.add_argument("--output", default="demo.png", metavar="PATH",
                   help="where to write the PNG (default demo.png)")
    d.add_argument("--shading", choices=("flat", "gouraud", "phong"), default="phong",
                   help="flat, gouraud (per vertex) or phong (per fragment, the default)")
    d.add_argument("--specular", choices=("blinn", "phong"), default="blinn",
                   help="Blinn's N.H (OpenGL's, the default) or Phong's R.V highlights")
    d.add_argument("--compare", action="store_true",
                   help="write one labelled sheet of the lecture's comparisons instead")
    r = sub.add_parser("run", help="run a PyOpenGL/GLUT program headless (or in a Tk window)",
                       description="Run an unmodified PyOpenGL program (OpenGL.GL, OpenGL.GLU,"
                       " OpenGL.GLUT) on softgl, driving its GLUT main loop offscreen.")
    r.add_argument("--frames", type=_positive, default=1, metavar="N",
                   help="frames to render (default 1; at least one more than the keys)")
    r.add_argument("--output", metavar="PATH",
                   help="out.png (the last frame), or anim.gif / anim.mp4 (every frame)")
    r.add_argument("--size", type=_size, metavar="WxH", help="override the window size")
    r.add_argument("--keys", default="", metavar="KEYS",
                   help='keys for the keyboard callback before frames 2, 3, ...: "a,b,ESC,LEFT"')
    r.add_argument("--fps", type=float, default=30.0,
                   help="frames per second of the virtual clock and of GIF/MP4 (default 30)")
    r.add_argument("--window", action="store_true",
                   help="show the frames live in a Tk window, with keyboard and mouse")
    r.add_argument("program", metavar="PROGRAM.py", help="the program to run")
    r.add_argument("args", nargs=argparse.REMAINDER, help="the program's own arguments")
    return p


def _positive(text):
    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text!r}") from None
    if n < 1:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {n}")
    return n


_OUTPUTS = (".png", ".gif", ".mp4")


def run(args):
    from softgl.glut.window import parse_keys
    from softgl.run import run as run_program
    if not os.path.isfile(args.program):
        raise UsageError(f"no such program: {args.program}")
    if args.output:
        if os.path.splitext(args.output)[1].lower() not in _OUTPUTS:
            raise UsageError(f"--output must end in .png, .gif or .mp4, got {args.output}")
        _check_writable(args.output)
    if not 0 < args.fps <= 1000:
        raise UsageError(f"--fps must be between 0 and 1000, got {args.fps}")
    try:
        keys = parse_keys(args.keys)
    except ValueError as e:
        raise UsageError(str(e)) from None
    if args.window:
        _check_window()
    status, sink = run_program(args.program, args.args, frames=args.frames, output=args.output,
                               size=args.size, keys=keys, fps=args.fps, window=args.window)
    if args.output and status == 0 and sink.count:
        h, w = sink.shape
        print(f"wrote {args.output} ({w}x{h}, {sink.count} frame{'s' * (sink.count != 1)})",
              file=sys.stderr)
    elif args.output and sink.count == 0 and status == 0:
        print(f"softgl: {args.program} created no window: nothing written", file=sys.stderr)
        return 1
    return status


def _check_window():
    """--window needs Tk and, on X11 systems, a display."""
    try:
        import tkinter  # noqa: F401
    except ImportError:
        raise UsageError("--window needs Tk (tkinter), which this Python lacks; run without"
                         " --window to render offscreen") from None
    if sys.platform.startswith("linux") and not (os.environ.get("DISPLAY") or
                                                 os.environ.get("WAYLAND_DISPLAY")):
        raise UsageError("--window needs a display and DISPLAY is not set; run without --window"
                         " to render offscreen (or under Xvfb)")


def _check_writable(path):
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder):
        raise UsageError(f"cannot write {path}: folder {folder} does not exist")
    if not os.access(folder, os.W_OK) or (os.path.exists(path) and not os.access(path, os.W_OK)):
        raise UsageError(f"cannot write {path}: permission denied")


def demo(args):
    import softgl
    from softgl import gl, glu
    from softgl.demo import comparison_sheet, lecture_scene

    _check_writable(args.output)
    w, h = args.size
    start = time.perf_counter()
    if args.compare:
        image = comparison_sheet(w, h)
    else:
        ctx = softgl.Context(w, h)
        lecture_scene(gl, glu, w, h, shading=args.shading, specular=args.specular)
        gl.glFinish()
        image = ctx.image()
    try:
        from PIL import Image
        Image.fromarray(image).save(args.output, format="PNG")
    except (OSError, ValueError) as e:
        raise UsageError(f"cannot write {args.output}: {getattr(e, 'strerror', None) or e}") from None
    what = "comparison sheet" if args.compare else f"{args.shading} shading"
    print(f"wrote {args.output} ({image.shape[1]}x{image.shape[0]}, {what}) in "
          f"{time.perf_counter() - start:.2f} s")


def main(argv=None):
    try:
        args = _parser().parse_args(argv)
        if args.command == "demo":
            demo(args)
        elif args.command == "run":
            return run(args)
        else:
            _parser().print_help()
            return 2
    except UsageError as e:
        print(f"softgl: error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("softgl: interrupted", file=sys.stderr)
        return 130
    return 0


if __name__ == "__main__":
    sys.exit(main())
