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
    return p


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
