"""The glut* entry points with PyOpenGL's signatures: initialisation, windows, callbacks, the
main loop, queries and (inert) menus."""
import sys

from . import constants as G
from .window import LeaveMainLoop, SCREEN_SIZE, state


def _text(s):
    return s.decode("utf-8", "replace") if isinstance(s, (bytes, bytearray)) else str(s)


def _size(w, h, what):
    w, h = int(w), int(h)
    if w < 1 or h < 1:
        raise ValueError(f"{what}: window size must be positive, got {w}x{h}")
    return w, h


# --- initialisation ------------------------------------------------------------------------

def glutInit(*args):
    """glutInit(sys.argv) or glutInit(): returns the arguments GLUT did not consume."""
    state.initialized = True
    argv = list(args[0]) if len(args) == 1 and isinstance(args[0], (list, tuple)) else list(args)
    if not argv:
        argv = list(sys.argv)
    return [_text(a) for a in argv]


def glutInitDisplayMode(mode):
    state.display_mode = int(mode)


# freeglut's display-string words, in its order: a word matches the first that it begins
# (so "acc" is "acca", "rgb" is "rgba"); comparisons ("depth>=16") are ignored, as freeglut
# 3.4 ignores them
_DISPLAY_WORDS = (
    ("alpha", G.GLUT_ALPHA), ("acca", G.GLUT_ACCUM), ("acc", G.GLUT_ACCUM), ("blue", 0),
    ("buffer", 0), ("conformant", 0), ("depth", G.GLUT_DEPTH), ("double", G.GLUT_DOUBLE),
    ("green", 0), ("index", G.GLUT_INDEX), ("num", 0), ("red", 0), ("rgba", G.GLUT_RGBA),
    ("rgb", G.GLUT_RGB), ("luminance", G.GLUT_LUMINANCE), ("stencil", G.GLUT_STENCIL),
    ("single", G.GLUT_SINGLE), ("stereo", G.GLUT_STEREO), ("samples", G.GLUT_MULTISAMPLE))


def glutInitDisplayString(string):
    """The display mode from words such as ``"rgba double depth>=16 stencil"``, as freeglut
    reads them (fg_init.c): each word sets its GLUT_* bit; the buffers follow the mode."""
    mode = 0
    for word in _text(string).split():
        name = word
        for stop in "=<>~!":
            name = name.split(stop, 1)[0]
        for known, bit in _DISPLAY_WORDS:
            if known.startswith(name):
                mode |= bit
                break
    state.display_mode = mode


def glutInitWindowSize(width, height):
    state.init_size = _size(width, height, "glutInitWindowSize")


def glutInitWindowPosition(x, y):
    state.init_position = (int(x), int(y))


def glutInitContextVersion(major, minor):
    pass


def glutInitContextProfile(profile):
    pass


def glutInitContextFlags(flags):
    pass


def glutSetOption(what, value):
    state.options[int(what)] = value


# --- windows ----------------------------------------------------------------------------

def glutCreateWindow(title=b""):
    return state.create_window(_text(title))


def glutCreateSubWindow(win, x, y, width, height):
    raise NotImplementedError("softgl's GLUT has no subwindows; draw into glViewport regions instead")


def glutDestroyWindow(win):
    state.destroy(int(win))


def glutGetWindow():
    return state.current or 0


def glutSetWindow(win):
    state.make_current(int(win))


def glutSetWindowTitle(title):
    state.window("glutSetWindowTitle").title = _text(title)


def glutSetIconTitle(title):
    pass


def glutReshapeWindow(width, height):
    w = state.window("glutReshapeWindow")
    w.resize(*_size(width, height, "glutReshapeWindow"))


def glutPositionWindow(x, y):
    state.window("glutPositionWindow").position = (int(x), int(y))


def glutFullScreen():
    state.window("glutFullScreen")          # headless: the window keeps its size


def glutLeaveFullScreen():
    pass


def glutFullScreenToggle():
    pass


def glutShowWindow():
    pass


def glutHideWindow():
    pass


def glutIconifyWindow():
    pass


def glutPopWindow():
    pass


def glutPushWindow():
    pass


def glutSetCursor(cursor):
    pass


def glutWarpPointer(x, y):
    pass


def glutPostRedisplay():
    state.window("glutPostRedisplay").redisplay = True


def glutPostWindowRedisplay(win):
    w = state.windows.get(int(win))
    if w is not None:
        w.redisplay = True


def glutSwapBuffers():
    """Each swap (glFlush in a single-buffered window) is a frame of ``softgl run``."""
    state.swap_buffers()


def glutIgnoreKeyRepeat(ignore):
    pass


def glutSetKeyRepeat(mode):
    pass


def glutGetModifiers():
    return state.modifiers


# --- callbacks --------------------------------------------------------------------------

def _window_callback(name, glut_name):
    def register(func):
        w = state.window(glut_name)
        if func is None or func == 0:
            w.callbacks.pop(name, None)
        elif not callable(func):
            raise TypeError(f"{glut_name} needs a function (or None), got {type(func).__name__}")
        else:
            w.callbacks[name] = func
    register.__name__ = register.__qualname__ = glut_name
    return register


glutDisplayFunc = _window_callback("display", "glutDisplayFunc")
glutReshapeFunc = _window_callback("reshape", "glutReshapeFunc")
glutKeyboardFunc = _window_callback("keyboard", "glutKeyboardFunc")
glutKeyboardUpFunc = _window_callback("keyboard_up", "glutKeyboardUpFunc")
glutSpecialFunc = _window_callback("special", "glutSpecialFunc")
glutSpecialUpFunc = _window_callback("special_up", "glutSpecialUpFunc")
glutMouseFunc = _window_callback("mouse", "glutMouseFunc")
glutMotionFunc = _window_callback("motion", "glutMotionFunc")
glutPassiveMotionFunc = _window_callback("passive_motion", "glutPassiveMotionFunc")
glutMouseWheelFunc = _window_callback("mouse_wheel", "glutMouseWheelFunc")
glutVisibilityFunc = _window_callback("visibility", "glutVisibilityFunc")
glutWindowStatusFunc = _window_callback("window_status", "glutWindowStatusFunc")
glutEntryFunc = _window_callback("entry", "glutEntryFunc")
glutCloseFunc = _window_callback("close", "glutCloseFunc")
glutWMCloseFunc = glutCloseFunc
glutOverlayDisplayFunc = _window_callback("overlay_display", "glutOverlayDisplayFunc")


def glutIdleFunc(func):
    if func is not None and func != 0 and not callable(func):
        raise TypeError(f"glutIdleFunc needs a function (or None), got {type(func).__name__}")
    state.idle = func or None


def glutTimerFunc(msecs, func, value):
    if not callable(func):
        raise TypeError(f"glutTimerFunc needs a function, got {type(func).__name__}")
    state.add_timer(float(msecs), func, value)


# --- the main loop ----------------------------------------------------------------------

def glutMainLoop():
    state.main_loop()


def glutLeaveMainLoop():
    raise LeaveMainLoop()


def glutMainLoopEvent():
    """One pass of the headless loop without the idle callback (freeglut's, for programs that
    run their own loop), one frame later on the clock.  Under ``softgl run`` the program's loop
    ends, as if by glutLeaveMainLoop, once the frames asked for are rendered."""
    state.main_loop_event()


def glutExit():
    state.windows.clear()


# --- queries ----------------------------------------------------------------------------

def glutGet(what):
    what = int(what)
    w = state.windows.get(state.current)
    bits = state.buffer_bits(w) if w is not None else {}
    if what == G.GLUT_ELAPSED_TIME:
        return int(state.elapsed_ms())
    if what == G.GLUT_INIT_STATE:
        return int(state.initialized)
    window_values = {
        G.GLUT_WINDOW_X: lambda w: max(w.position[0], 0),
        G.GLUT_WINDOW_Y: lambda w: max(w.position[1], 0),
        G.GLUT_WINDOW_WIDTH: lambda w: w.width, G.GLUT_WINDOW_HEIGHT: lambda w: w.height,
        G.GLUT_WINDOW_DOUBLEBUFFER: lambda w: int(bool(w.mode & G.GLUT_DOUBLE)),
        G.GLUT_WINDOW_RGBA: lambda w: 1,
        G.GLUT_WINDOW_DEPTH_SIZE: lambda w: bits["depth"],
        G.GLUT_WINDOW_STENCIL_SIZE: lambda w: bits["stencil"],
        G.GLUT_WINDOW_RED_SIZE: lambda w: bits["red"],
        G.GLUT_WINDOW_GREEN_SIZE: lambda w: bits["green"],
        G.GLUT_WINDOW_BLUE_SIZE: lambda w: bits["blue"],
        G.GLUT_WINDOW_ALPHA_SIZE: lambda w: bits["alpha"],
        G.GLUT_WINDOW_BUFFER_SIZE: lambda w: bits["red"] + bits["green"] + bits["blue"] +
        bits["alpha"],
        **{q: (lambda w: bits["accum"]) for q in (
            G.GLUT_WINDOW_ACCUM_RED_SIZE, G.GLUT_WINDOW_ACCUM_GREEN_SIZE,
            G.GLUT_WINDOW_ACCUM_BLUE_SIZE, G.GLUT_WINDOW_ACCUM_ALPHA_SIZE)},
        G.GLUT_WINDOW_NUM_SAMPLES: lambda w: 0, G.GLUT_WINDOW_NUM_CHILDREN: lambda w: 0,
        G.GLUT_WINDOW_PARENT: lambda w: 0, G.GLUT_WINDOW_STEREO: lambda w: 0,
        G.GLUT_WINDOW_BORDER_WIDTH: lambda w: 0, G.GLUT_WINDOW_HEADER_HEIGHT: lambda w: 0,
    }
    if what in window_values:
        return window_values[what](w) if w is not None else 0
    values = {
        G.GLUT_SCREEN_WIDTH: SCREEN_SIZE[0], G.GLUT_SCREEN_HEIGHT: SCREEN_SIZE[1],
        G.GLUT_SCREEN_WIDTH_MM: 508, G.GLUT_SCREEN_HEIGHT_MM: 286,
        G.GLUT_INIT_WINDOW_X: state.init_position[0], G.GLUT_INIT_WINDOW_Y: state.init_position[1],
        G.GLUT_INIT_WINDOW_WIDTH: state.init_size[0], G.GLUT_INIT_WINDOW_HEIGHT: state.init_size[1],
        G.GLUT_INIT_DISPLAY_MODE: state.display_mode, G.GLUT_DISPLAY_MODE_POSSIBLE: 1,
        G.GLUT_MENU_NUM_ITEMS: 0, G.GLUT_VERSION: 30400,
    }
    return values.get(what, state.options.get(what, 0))


def glutDeviceGet(what):
    what = int(what)
    return {G.GLUT_HAS_KEYBOARD: 1, G.GLUT_HAS_MOUSE: 1, G.GLUT_NUM_MOUSE_BUTTONS: 3}.get(what, 0)


def glutLayerGet(what):
    return 0


def glutExtensionSupported(name):
    return 0


# --- menus: kept, never shown (there is no pointer to open them) -----------------------------

def glutCreateMenu(func):
    mid = state.next_menu
    state.next_menu += 1
    state.menus[mid] = {"func": func, "entries": []}
    state.current_menu = mid
    return mid


def glutDestroyMenu(menu):
    state.menus.pop(int(menu), None)


def glutGetMenu():
    return state.current_menu or 0


def glutSetMenu(menu):
    state.current_menu = int(menu)


def glutAddMenuEntry(label, value):
    m = state.menus.get(state.current_menu)
    if m is not None:
        m["entries"].append((_text(label), value))


def glutAddSubMenu(label, submenu):
    glutAddMenuEntry(label, ("submenu", submenu))


def glutChangeToMenuEntry(item, label, value):
    pass


def glutRemoveMenuItem(item):
    pass


def glutAttachMenu(button):
    pass


def glutDetachMenu(button):
    pass
