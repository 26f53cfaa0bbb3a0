"""Same pixels: render every scene at two commits and compare the bytes.

    python tools/same_pixels.py [OLD [NEW]]        # default: HEAD~1 against the working tree
    python tools/same_pixels.py --render DIR [--root ROOT]

Renders, with softgl only (no Mesa needed): every differential scene of tests/scenes, the
benchmark scenes, the lecture scene in each shading and specular mode, and every frame case of
the GLUT program tests (through ``softgl run``). A commit is checked out in a temporary git
worktree and rendered there by this file, so the tool works on commits older than itself.
Exits 1 and names the images that differ.
"""
import argparse
import hashlib
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def render(out_dir, root):
    """Render everything under ``root`` (a checkout) and write DIR/hashes.json plus the images."""
    sys.path.insert(0, root)
    os.environ["SOFTGL_QUIET"] = "1"
    import numpy as np

    import softgl
    from softgl import gl, glu
    from tests.scenes import SCENES

    os.makedirs(out_dir, exist_ok=True)
    hashes = {}

    def keep(name, pixels):
        pixels = np.ascontiguousarray(pixels)
        hashes[name] = hashlib.sha256(pixels.tobytes()).hexdigest()
        np.save(os.path.join(out_dir, name + ".npy"), pixels)

    def draw(fn, w, h):
        softgl.Context(w, h, **({"accum": fn.accum_bits} if getattr(fn, "accum_bits", 0) else {}))
        fn(gl, glu, w, h)
        gl.glFinish()
        return np.frombuffer(gl.glReadPixels(0, 0, w, h, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE),
                             np.uint8).reshape(h, w, 4)

    for name in sorted(SCENES):
        keep("scene-" + name, draw(SCENES[name], *SCENES[name].size))
    from benchmarks import scenes as bench
    for fname, w, h in (("sphere_vga", 640, 480), ("phong_720p", 1280, 720),
                        ("million", 640, 480), ("immediate", 640, 480),
                        ("many_draws", 640, 480), ("fill_1080p", 1920, 1080),
                        ("shadows_720p", 1280, 720), ("textured_720p", 1280, 720)):
        if hasattr(bench, fname):
            keep("bench-" + fname, draw(getattr(bench, fname), w, h))
    import inspect

    from softgl import demo
    params = inspect.signature(demo.lecture_scene).parameters
    for shading in ("flat", "gouraud", "phong"):
        for specular in ("blinn", "phong"):
            kw = {k: v for k, v in (("shading", shading), ("specular", specular)) if k in params}
            keep(f"demo-{shading}-{specular}",
                 draw(lambda g, u, w, h: demo.lecture_scene(g, u, w, h, **kw), 640, 360))
    from tests.test_glut_programs import CASES
    for prog, keys, frames in CASES:
        png = os.path.join(out_dir, "program.png")
        cmd = [sys.executable, "-m", "softgl", "run", "--frames", str(frames), "--output", png]
        if keys:
            cmd += ["--keys", keys]
        env = {**os.environ, "PYTHONPATH": root}
        env.pop("PYOPENGL_PLATFORM", None)
        r = subprocess.run(cmd + [os.path.join(root, "tests", "programs", prog)], cwd=root,
                           env=env, capture_output=True, text=True)
        if r.returncode != 0:
            raise SystemExit(f"softgl run {prog} failed:\n{r.stderr}")
        from PIL import Image
        keep(f"program-{prog[:-3]}-{keys or 'nokeys'}-{frames}", np.asarray(Image.open(png)))
    os.remove(os.path.join(out_dir, "program.png"))
    with open(os.path.join(out_dir, "hashes.json"), "w") as f:
        json.dump(hashes, f, indent=1, sort_keys=True)
    print(f"rendered {len(hashes)} images into {out_dir}")


def render_commit(rev, out_dir):
    """Render commit ``rev`` (or the working tree when ``rev`` is None) into ``out_dir``."""
    cmd = [sys.executable, os.path.abspath(__file__), "--render", out_dir]
    if rev is None:
        subprocess.run(cmd + ["--root", ROOT], check=True)
        return
    with tempfile.TemporaryDirectory() as tmp:
        tree = os.path.join(tmp, "tree")
        subprocess.run(["git", "-C", ROOT, "worktree", "add", "--detach", "-q", tree, rev], check=True)
        try:
            subprocess.run(cmd + ["--root", tree], check=True)
        finally:
            subprocess.run(["git", "-C", ROOT, "worktree", "remove", "--force", tree], check=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("old", nargs="?", default="HEAD~1")
    ap.add_argument("new", nargs="?", default=None, help="a commit (default: the working tree)")
    ap.add_argument("--render", metavar="DIR")
    ap.add_argument("--root", default=ROOT)
    args = ap.parse_args()
    if args.render:
        render(args.render, args.root)
        return
    with tempfile.TemporaryDirectory() as tmp:
        a, b = os.path.join(tmp, "old"), os.path.join(tmp, "new")
        render_commit(args.old, a)
        render_commit(args.new, b)
        ha = json.load(open(os.path.join(a, "hashes.json")))
        hb = json.load(open(os.path.join(b, "hashes.json")))
    common = sorted(set(ha) & set(hb))
    differ = [n for n in common if ha[n] != hb[n]]
    print(f"{len(ha)} images at {args.old}, {len(hb)} at {args.new or 'the working tree'}: "
          f"{len(common) - len(differ)} of the {len(common)} both render are byte-identical")
    for n in differ:
        print(f"  differs: {n}")
    for n in sorted(set(ha) - set(hb)):
        print(f"  only at {args.old}: {n}")
    new_only = sorted(set(hb) - set(ha))
    if new_only:
        print(f"  {len(new_only)} only at {args.new or 'the working tree'} (new scenes)")
    sys.exit(1 if differ or set(ha) - set(hb) else 0)


if __name__ == "__main__":
    main()
