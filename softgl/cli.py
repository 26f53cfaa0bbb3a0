"""The ``softgl`` command line: ``softgl demo`` renders the built-in scene, ``softgl run`` runs a
PyOpenGL/GLUT program headless, ``softgl view`` renders a mesh file."""
import argparse
import os
import sys
import time

from softgl.explain import cli as explain_cli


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
    d.add_argument("--explain", type=explain_cli.pixel, metavar="X,Y",
                   help="print why pixel X,Y (origin bottom-left) has its colour, instead")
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
    v = sub.add_parser("view", help="render a mesh file (OBJ, STL, PLY, OFF, glTF/GLB), lit",
                       description="Render a mesh lit and framed from its bounding sphere: a"
                       " PNG, or a turntable as a GIF or MP4.")
    v.add_argument("mesh", metavar="MESH", help="the mesh file")
    v.add_argument("--output", metavar="PATH",
                   help="out.png, or out.gif / out.mp4 for a turntable (default MESH.png here)")
    v.add_argument("--turntable", type=_positive, metavar="N",
                   help=f"N frames of one turn about the vertical axis (default {_TURNTABLE}"
                   " for a GIF or MP4)")
    v.add_argument("--shading", choices=("flat", "gouraud", "phong"), default="phong",
                   help="flat (face normals), gouraud (per vertex) or phong (per fragment,"
                   " the default)")
    v.add_argument("--size", type=_size, default=(800, 600), metavar="WxH",
                   help="image size (default 800x600)")
    v.add_argument("--shadow", action="store_true",
                   help="on a ground plane, with the mesh's planar shadow")
    v.add_argument("--fps", type=float, default=30.0, help="frames per second of a GIF/MP4")
    explain_cli.add_parser(sub, _positive, _size)
    return p


_TURNTABLE = 60                 # frames of a GIF / MP4 turntable when --turntable is not given


def _positive(text):
    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text!r}") from None
    if n < 1:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {n}")
    return n


_OUTPUTS = (".png", ".gif", ".mp4")


# softgl run's own options: after PROGRAM.py they are the program's arguments
_RUN_OPTIONS = ("--frames", "--output", "--size", "--keys", "--fps", "--window")


def run(args):
    from softgl.glut.window import parse_keys
    from softgl.run import run as run_program
    if not os.path.isfile(args.program):
        raise UsageError(f"no such program: {args.program}")
    misplaced = [a for a in args.args if a.split("=", 1)[0] in _RUN_OPTIONS]
    if misplaced:
        print(f"softgl: {' '.join(misplaced)} after {os.path.basename(args.program)} go"
              f"{'es' * (len(misplaced) == 1)} to the program; softgl's options come before it"
              f" (softgl run {misplaced[0]} ... {os.path.basename(args.program)})",
              file=sys.stderr)
    if args.output is None and not args.window:
        # the last frame beside the user, named after the program
        args.output = os.path.splitext(os.path.basename(args.program))[0] + ".png"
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
    before = _stamp(args.output)
    status, sink = run_program(args.program, args.args, frames=args.frames, output=args.output,
                               size=args.size, keys=keys, fps=args.fps, window=args.window)
    if args.output and sink.count and _stamp(args.output) not in (None, before):
        h, w = sink.shape
        print(f"wrote {args.output} ({w}x{h}, {sink.count} frame{'s' * (sink.count != 1)})",
              file=sys.stderr)
    elif args.output and sink.count == 0 and status == 0:
        print(f"softgl: {args.program} created no window: nothing written", file=sys.stderr)
        return 1
    return status


def _stamp(path):
    """The file's modification time (ns), None when there is none: tells a file this run wrote
    from one left by an earlier run."""
    try:
        return os.stat(path).st_mtime_ns if path else None
    except OSError:
        return None


def view(args):
    from softgl.mesh import MeshError, load
    if not args.output:
        args.output = os.path.splitext(os.path.basename(args.mesh))[0] + ".png"
    kind = os.path.splitext(args.output)[1].lower()
    if kind not in _OUTPUTS:
        raise UsageError(f"--output must end in .png, .gif or .mp4, got {args.output}")
    if kind == ".png" and args.turntable:
        raise UsageError("--turntable writes every frame: give an --output ending in .gif or .mp4")
    if not 0 < args.fps <= 1000:
        raise UsageError(f"--fps must be between 0 and 1000, got {args.fps}")
    _check_writable(args.output)
    start = time.perf_counter()
    try:
        mesh = load(args.mesh)
    except MeshError as e:
        raise UsageError(str(e)) from None
    frames = 1 if kind == ".png" else (args.turntable or _TURNTABLE)
    loaded = time.perf_counter()
    try:
        _view_frames(mesh, args, frames)
    except OSError as e:
        raise UsageError(f"cannot write {args.output}: {e.strerror or e}") from None
    done = time.perf_counter()
    print(f"wrote {args.output} ({args.size[0]}x{args.size[1]}, {mesh.triangles:,} triangles, "
          f"{frames} frame{'s' * (frames != 1)}, {args.shading} shading): read in "
          f"{loaded - start:.2f} s, rendered in {done - loaded:.2f} s")


def _view_frames(mesh, args, frames):
    """Render the frames into softgl.run's FrameSink, which writes a GIF / MP4 under a temporary
    name and renames it when complete; nothing is left behind when a frame fails."""
    import softgl
    from softgl import gl, glu
    from softgl.mesh import view_scene
    from softgl.run import FrameSink
    w, h = args.size
    try:
        ctx = softgl.Context(w, h)
    except MemoryError as e:
        raise UsageError(str(e)) from None
    before = _stamp(args.output)
    sink = FrameSink(args.output, frames, args.fps, progress=frames > 1)
    try:
        for i in range(frames):
            view_scene(gl, glu, mesh, w, h, args.shading, angle=360.0 * i / frames,
                       shadow=args.shadow)
            gl.glFinish()
            sink(i, ctx.image())
        sink.close()
    except BaseException:
        sink.discard()
        if _stamp(args.output) not in (None, before):
            os.remove(args.output)      # a PNG cut short while it was being written
        raise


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

    if args.explain is not None:
        return explain_cli.demo(args, UsageError)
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
        elif args.command == "view":
            view(args)
        elif args.command == "explain":
            return explain_cli.run(args, UsageError)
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
