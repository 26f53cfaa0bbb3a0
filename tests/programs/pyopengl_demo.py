"""Runs one program of the PyOpenGL-Demo package, unchanged, as its users run it: from its own
folder (the NeHe lessons open their bitmaps by bare file name).  Which program: the environment
variable PYOPENGL_DEMO_PROGRAM, a path under the package's OpenGL_Demo/ folder (e.g.
"NeHe/lesson6.py").  So that softgl and Mesa draw the same frame, Python's random numbers start
from seed 0 (NeHe lesson 19's particles) and ``time.clock``, which NeHe lesson 45 prefers for its
frame timing when it exists, is a clock that stands still."""
import os
import random
import runpy
import sys
import time

import OpenGL_Demo

path = os.path.join(os.path.dirname(os.path.abspath(OpenGL_Demo.__file__)),
                    os.environ["PYOPENGL_DEMO_PROGRAM"])
random.seed(0)
time.clock = lambda: 1000.0
os.chdir(os.path.dirname(path))
sys.path.insert(0, os.path.dirname(path))
sys.argv = [path]
runpy.run_path(path, run_name="__main__")
