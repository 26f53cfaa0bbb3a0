"""OpenGL.GL.ARB.vertex_buffer_object, EXT.fog_coord, ARB.multitexture and ARB.window_pos as a
classic program imports them: a triangle from a buffer object, fogged by fragment depth."""
from OpenGL.GL import *
from OpenGL.GLUT import *
from OpenGL.GL.ARB.vertex_buffer_object import *
from OpenGL.GL.EXT.fog_coord import *
from OpenGL.GL.ARB.multitexture import glActiveTextureARB
import OpenGL.GL.ARB.window_pos as wp
import numpy as np, ctypes
assert glInitVertexBufferObjectARB() and glInitFogCoordEXT()
glutInit(); glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE); glutInitWindowSize(64, 64); glutCreateWindow(b"x")
def display():
    glClear(GL_COLOR_BUFFER_BIT)
    b = glGenBuffersARB(1)
    glBindBufferARB(GL_ARRAY_BUFFER_ARB, b)
    glBufferDataARB(GL_ARRAY_BUFFER_ARB, np.array([-1,-1,1,-1,0,1], np.float32), GL_STATIC_DRAW_ARB)
    glEnableClientState(GL_VERTEX_ARRAY); glVertexPointer(2, GL_FLOAT, 0, None)
    glFogi(GL_FOG_COORDINATE_SOURCE_EXT, GL_FRAGMENT_DEPTH_EXT); glFogCoordfEXT(0.5)
    glDrawArrays(GL_TRIANGLES, 0, 3)
    wp.glWindowPos2iARB(1, 1)
    glutSwapBuffers()
glutDisplayFunc(display); glutMainLoop()
