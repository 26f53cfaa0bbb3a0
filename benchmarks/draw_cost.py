"""The cost of one draw, in microseconds, on softgl and on Mesa (llvmpipe through OSMesa and
PyOpenGL), side by side:

    python -m benchmarks.draw_cost [--draws N] [--repeats R] [--no-mesa]

Each shape is drawn N times into a 640x480 lit, depth-tested window, small (a few pixels each)
so that the cost is the draw's and not its pixels'; the time of the N draws plus glFinish, over
N, is the cost of one draw (the minimum over R repeats, each after a glClear; wall clock and
CPU time):

- ``quad``: a lit glBegin(GL_QUADS) / glNormal / 4 glVertex / glEnd; ``quad, batched``: the
  same quads back to back (the state shared: Mesa and softgl batch them into one draw);
  ``quad + matrix``: a glTranslatef before each (each quad is its own draw);
- ``glDrawElements, 100 triangles``: client arrays (positions and normals) of a 10 x 5 grid, a
  glTranslatef before each draw;
- ``gluSphere 16x12``: GLU's sphere (16 slices, 12 stacks: 2 fans and 10 quad strips), a
  glTranslatef before each.

Only timing is reported (no assertions).
"""
import argparse
import os
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")
os.environ.setdefault("SOFTGL_QUIET", "1")

W, H = 640, 480


def _setup(gl, glu):
    gl.glViewport(0, 0, W, H)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPerspective(45, W / H, 0.5, 50)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    glu.gluLookAt(0, 0, 14, 0, 0, 0, 0, 1, 0)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (2, 3, 4, 1))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.8, 0.5, 0.3, 1))


def _grid(nx=10, ny=5, size=0.05):
    """A grid of 2 * nx * ny triangles, ``size`` object units a cell: positions, normals and
    element indices (uint32)."""
    x, y = np.meshgrid(np.arange(nx + 1) * size, np.arange(ny + 1) * size)
    pos = np.column_stack([x.ravel(), y.ravel(), np.zeros(x.size)]).astype(np.float32)
    nrm = np.tile(np.array([0, 0, 1], np.float32), (len(pos), 1))
    i = (np.arange(ny)[:, None] * (nx + 1) + np.arange(nx)[None, :]).ravel()
    tris = np.column_stack([i, i + 1, i + nx + 2, i, i + nx + 2, i + nx + 1]).reshape(-1, 3)
    return pos, nrm, tris.astype(np.uint32).ravel()


def shapes(gl, glu):
    """name -> (prepare(), draw(k)) for the shapes measured."""
    step = 0.001            # a glTranslatef small enough to keep every draw in place

    def quad(k):
        gl.glBegin(gl.GL_QUADS)
        gl.glNormal3f(0, 0, 1)
        gl.glVertex3f(-0.05, -0.05, 0)
        gl.glVertex3f(0.05, -0.05, 0)
        gl.glVertex3f(0.05, 0.05, 0)
        gl.glVertex3f(-0.05, 0.05, 0)
        gl.glEnd()

    def quad_matrix(k):
        gl.glTranslatef(step, 0, 0)
        quad(k)

    def quad_alone(k):
        gl.glTranslatef(step, 0, 0)
        quad(k)
        gl.glFinish()                      # nothing to batch with: the draw's whole cost

    pos, nrm, idx = _grid()

    def prepare_elements():
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, pos)
        gl.glNormalPointer(gl.GL_FLOAT, 0, nrm)

    def elements(k):
        gl.glTranslatef(step, 0, 0)
        gl.glDrawElements(gl.GL_TRIANGLES, len(idx), gl.GL_UNSIGNED_INT, idx)

    quadric = glu.gluNewQuadric()

    def sphere(k):
        gl.glTranslatef(step, 0, 0)
        glu.gluSphere(quadric, 0.1, 16, 12)

    def nothing():
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
        gl.glDisableClientState(gl.GL_NORMAL_ARRAY)

    return {
        "quad, batched": (nothing, quad),
        "quad + matrix": (nothing, quad_matrix),
        "quad + matrix, glFinish each": (nothing, quad_alone),
        "glDrawElements, 100 triangles": (prepare_elements, elements),
        "gluSphere 16x12": (nothing, sphere),
    }


def measure(gl, glu, draws, repeats):
    """name -> (wall, CPU) microseconds per draw, the minima over the repeats (CPU: the
    process's, all its threads; on a shared machine the wall clock also counts the time other
    processes held the cores)."""
    _setup(gl, glu)
    out = {}
    for name, (prepare, draw) in shapes(gl, glu).items():
        prepare()
        wall = cpu = float("inf")
        for r in range(repeats + 1):                 # (the first: warm-up)
            gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
            gl.glFinish()
            gl.glPushMatrix()
            t, c = time.perf_counter(), time.process_time()
            for k in range(draws):
                draw(k)
            gl.glFinish()
            dt, dc = time.perf_counter() - t, time.process_time() - c
            gl.glPopMatrix()
            if r:
                wall, cpu = min(wall, dt), min(cpu, dc)
        out[name] = (wall / draws * 1e6, cpu / draws * 1e6)
    return out


def softgl_costs(draws, repeats):
    import softgl
    from softgl import gl, glu
    softgl.Context(W, H)
    return measure(gl, glu, draws, repeats)


def mesa_costs(draws, repeats):
    from benchmarks.__main__ import MesaTarget
    target = MesaTarget(W, H)
    GL = target.GL
    assert target.osmesa.OSMesaMakeCurrent(target.ctx, target.buf, GL.GL_UNSIGNED_BYTE, W, H)
    try:
        return measure(GL, target.GLU, draws, repeats)
    finally:
        target.close()


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m benchmarks.draw_cost",
                                 description=__doc__.split("\n")[0])
    ap.add_argument("--draws", type=int, default=200)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--no-mesa", action="store_true")
    args = ap.parse_args(argv)
    soft = softgl_costs(args.draws, args.repeats)
    mesa = None
    if not args.no_mesa:
        try:
            mesa = mesa_costs(args.draws, args.repeats)
        except Exception as e:                       # (no OSMesa here: softgl alone)
            print(f"(Mesa not measured: {e})")
    print("microseconds per draw, wall clock / CPU time")
    print(f"{'shape':32s} {'softgl':>15s}" + (f" {'Mesa':>15s}" if mesa else ""))
    for name, (wall, cpu) in soft.items():
        line = f"{name:32s} {wall:7.1f} / {cpu:5.1f}"
        if mesa:
            line += f" {mesa[name][0]:7.1f} / {mesa[name][1]:5.1f}"
        print(line)


if __name__ == "__main__":
    main()
