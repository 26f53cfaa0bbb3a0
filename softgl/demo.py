"""The built-in scene rendered by ``softgl demo`` (and ``make demo``)."""
import math


def lecture_scene(gl, glu, width, height):
    """Coloured cubes and a pyramid on a checkered ground, in perspective, with points and lines.
    Written against the GL namespace it is given, so it runs on softgl and on PyOpenGL alike."""
    gl.glViewport(0, 0, width, height)
    gl.glClearColor(0.08, 0.09, 0.12, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPerspective(40.0, width / height, 0.5, 40.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    glu.gluLookAt(4.0, 3.2, 6.5, 0.0, 0.4, 0.0, 0.0, 1.0, 0.0)

    # ground: a checkerboard of quads
    gl.glBegin(gl.GL_QUADS)
    for i in range(-6, 6):
        for j in range(-6, 6):
            c = 0.55 if (i + j) % 2 else 0.35
            gl.glColor3f(c, c, c * 1.1)
            gl.glVertex3f(i, 0, j)
            gl.glVertex3f(i, 0, j + 1)
            gl.glVertex3f(i + 1, 0, j + 1)
            gl.glVertex3f(i + 1, 0, j)
    gl.glEnd()

    def cube(size):
        h = size / 2
        faces = [((0, 0, 1), (0.9, 0.3, 0.2)), ((0, 0, -1), (0.2, 0.6, 0.9)),
                 ((1, 0, 0), (0.3, 0.8, 0.3)), ((-1, 0, 0), (0.9, 0.8, 0.2)),
                 ((0, 1, 0), (0.8, 0.4, 0.9)), ((0, -1, 0), (0.4, 0.4, 0.4))]
        gl.glBegin(gl.GL_QUADS)
        for n, col in faces:
            a = [i for i in range(3) if n[i] == 0]
            for k, (s, t) in enumerate(((-1, -1), (1, -1), (1, 1), (-1, 1))):
                p = [n[0] * h, n[1] * h, n[2] * h]
                p[a[0]], p[a[1]] = s * h, t * h
                shade = 0.75 + 0.25 * (k / 3)
                gl.glColor3f(col[0] * shade, col[1] * shade, col[2] * shade)
                gl.glVertex3f(*p)
        gl.glEnd()

    for x, z, size, angle in ((-1.6, 0.5, 1.0, 20), (1.2, -0.8, 1.4, -35), (0.2, 1.8, 0.7, 60)):
        gl.glPushMatrix()
        gl.glTranslatef(x, size / 2, z)
        gl.glRotatef(angle, 0, 1, 0)
        cube(size)
        gl.glPopMatrix()

    # a smooth-shaded pyramid
    gl.glPushMatrix()
    gl.glTranslatef(2.4, 0.0, 1.6)
    gl.glBegin(gl.GL_TRIANGLE_FAN)
    gl.glColor3f(1.0, 1.0, 0.9)
    gl.glVertex3f(0, 1.4, 0)
    for k in range(5):
        a = math.pi / 2 * k
        gl.glColor3f(0.9 * (k % 2), 0.5, 0.9 * ((k + 1) % 2))
        gl.glVertex3f(0.7 * math.cos(a), 0, 0.7 * math.sin(a))
    gl.glEnd()
    gl.glPopMatrix()

    # axes as lines and the origin as a point
    gl.glLineWidth(2.0)
    gl.glBegin(gl.GL_LINES)
    for axis, col in (((2, 0, 0), (1, 0.2, 0.2)), ((0, 2, 0), (0.2, 1, 0.2)), ((0, 0, 2), (0.3, 0.4, 1))):
        gl.glColor3f(*col)
        gl.glVertex3f(0, 0.01, 0)
        gl.glVertex3f(*axis)
    gl.glEnd()
    gl.glLineWidth(1.0)
    gl.glPointSize(6.0)
    gl.glBegin(gl.GL_POINTS)
    gl.glColor3f(1, 1, 1)
    gl.glVertex3f(0, 0.01, 0)
    gl.glEnd()
