"""The texture entry points: objects and names (per context), images in every accepted form,
parameters, environment, texgen, multitexture units, glPushAttrib, and the "Bad input" rules of
issue 12 (a clear error, nothing changed).  Expected values that are Mesa's choices were read
from Mesa 22.3.6 (OSMesa) with the same calls."""
import numpy as np
import pytest

import softgl
from softgl.gl import *  # noqa: F401,F403
from softgl.state.texture import MAX_TEXTURE_SIZE


def gl_error(code):
    return pytest.raises(softgl.GLError, match=f"err = {code}")


def bound():
    st = softgl.context.current().state
    return st.texture.units[st.texture.active].bound[GL_TEXTURE_2D]


# --- names and objects --------------------------------------------------------------------

def test_gen_textures_in_both_pyopengl_forms(ctx):
    first = glGenTextures(1)
    assert first == 1 and isinstance(first, np.uint32)           # PyOpenGL: one np.uint32
    assert glGenTextures(1) == 2
    names = glGenTextures(3)
    assert names.dtype == np.uint32 and names.tolist() == [3, 4, 5]
    out = np.zeros(2, np.uint32)
    assert glGenTextures(2, out).tolist() == [6, 7] and out.tolist() == [6, 7]
    lst = [0, 0]
    glGenTextures(2, lst)
    assert lst == [8, 9]
    assert glGenTextures(0).size == 0


def test_names_are_textures_once_bound_and_belong_to_their_context(ctx):
    name = glGenTextures(1)
    assert glIsTexture(name) == GL_FALSE               # Mesa: generated but never bound
    glBindTexture(GL_TEXTURE_2D, name)
    assert glIsTexture(name) == GL_TRUE
    assert glGetIntegerv(GL_TEXTURE_BINDING_2D) == name
    other = softgl.Context(4, 4)
    assert glIsTexture(name) == GL_FALSE and glGenTextures(1) == 1
    ctx.make_current()
    assert glIsTexture(name) == GL_TRUE
    del other


def test_bind_to_the_other_target_and_delete(ctx):
    a, b = glGenTextures(2)
    glBindTexture(GL_TEXTURE_2D, a)
    with gl_error(GL_INVALID_OPERATION):
        glBindTexture(GL_TEXTURE_1D, a)
    glBindTexture(GL_TEXTURE_1D, b)
    glDeleteTextures([a])
    assert glIsTexture(a) == GL_FALSE and glGetIntegerv(GL_TEXTURE_BINDING_2D) == 0
    glDeleteTextures(1, [b])                            # PyOpenGL's (n, names) form
    assert glGetIntegerv(GL_TEXTURE_BINDING_1D) == 0
    glDeleteTextures([0, 12345])                        # 0 and unknown names are ignored


def test_resident_and_priorities(ctx):
    a, b = glGenTextures(2)
    glBindTexture(GL_TEXTURE_2D, a)
    glBindTexture(GL_TEXTURE_2D, b)
    assert glAreTexturesResident([a, b]).tolist() == [1, 1]
    glPrioritizeTextures(2, [a, b], [0.25, 3.0])
    assert glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY) == 1.0   # clamped
    glBindTexture(GL_TEXTURE_2D, a)
    assert glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY) == 0.25
    with gl_error(GL_INVALID_VALUE):
        glAreTexturesResident([a, 999])


# --- images --------------------------------------------------------------------------------------

RGBA = bytes([0x80, 0x47, 0x13, 0x99, 0x22, 0x99, 0xee, 0x10])


def get(fmt=GL_RGBA):
    return glGetTexImage(GL_TEXTURE_2D, 0, fmt, GL_UNSIGNED_BYTE)


def test_internal_formats_are_stored_as_mesa_stores_them(ctx):
    glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
    # values read back from Mesa 22.3.6 for the same upload
    cases = {GL_RGBA: "804713992299ee10", 3: "804713ff2299eeff", GL_RGBA4: "884411992299ee11",
             GL_RGB5: "844a10ff219cefff", GL_R3_G3_B2: "924900ff2492ffff",
             GL_RGB5_A1: "844a10ff219cef00", GL_RGB10_A2: "804713aa2299ee00",
             GL_LUMINANCE: "800000ff220000ff", GL_INTENSITY: "800000ff220000ff",
             GL_LUMINANCE_ALPHA: "8000009922000010", GL_LUMINANCE4_ALPHA4: "8800009922000011",
             GL_ALPHA: "0000009900000010"}
    for internal, expected in cases.items():
        glTexImage2D(GL_TEXTURE_2D, 0, internal, 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, RGBA)
        assert get().hex() == expected, hex(internal)
        assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT) == internal
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, RGBA)
    assert get(GL_LUMINANCE_ALPHA).hex() == "80ff22ff"
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_LUMINANCE_SIZE) == 8
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA4, 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, RGBA)
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_RED_SIZE) == 4
    # the sampler-ready form: L swizzled to (L, L, L, 1)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, RGBA)
    assert bound().levels[0].texels[0, 0].tolist() == [0x80, 0x80, 0x80, 0xff]


def test_pixels_as_bytes_arrays_sequences_and_none(ctx):
    glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
    img = np.arange(2 * 3 * 3, dtype=np.uint8).reshape(2, 3, 3)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    for pixels in (img.tobytes(), img, img.tolist(), img.reshape(-1)):
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 3, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, pixels)
        assert get(GL_RGB) == img.tobytes()
    floats = img.astype(np.float32) / 255
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 3, 2, 0, GL_RGB, GL_FLOAT, floats)
    assert get(GL_RGB) == img.tobytes()
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, None)
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH) == 4
    # a non-power-of-two size is accepted, as Mesa accepts it
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 3, 5, 0, GL_RGB, GL_UNSIGNED_BYTE, bytes(45))
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT) == 5


def test_unpack_state_and_packed_types(ctx):
    glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
    # rows of 1 RGB texel padded to 4 bytes (the default alignment); skip one row
    data = bytes([1, 2, 3, 0, 4, 5, 6, 0, 7, 8, 9, 0])
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 1)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 1, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, data)
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0)
    assert get(GL_RGB) == bytes([4, 5, 6, 7, 8, 9])
    # GL_UNSIGNED_SHORT_5_6_5: red in the top 5 bits; 31 -> 255, 63 -> 255, 0
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 1, 1, 0, GL_RGB, GL_UNSIGNED_SHORT_5_6_5,
                 np.array([0xFFE0], np.uint16))
    assert get(GL_RGB) == bytes([255, 255, 0])
    # BGRA with GL_UNSIGNED_INT_8_8_8_8_REV is the little-endian byte order B, G, R, A
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV,
                 np.array([0x11223344], np.uint32))
    assert get() == bytes([0x22, 0x33, 0x44, 0x11])


def test_border_texels_are_stripped(ctx):
    glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    img = np.arange(3 * 3, dtype=np.uint8).reshape(3, 3)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 3, 3, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, img)
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH) == 1
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_BORDER) == 0
    assert get(GL_LUMINANCE) == bytes([4])


def test_sub_image_copy_and_get(ctx):
    glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 4, 2, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE,
                 bytes(8))
    glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 2, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, bytes([7, 9]))
    assert get(GL_LUMINANCE) == bytes([0, 0, 0, 0, 0, 7, 9, 0])
    with gl_error(GL_INVALID_VALUE):
        glTexSubImage2D(GL_TEXTURE_2D, 0, 3, 0, 2, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, bytes(2))
    # copy from the colour buffer: a cleared red window, into an L texture (L takes R)
    glClearColor(0.6, 0.2, 0.0, 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 0, 0, 2, 2, 0)
    assert get(GL_LUMINANCE) == bytes([153] * 4)
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 0, 0, 2, 2, 0)
    glClearColor(0.0, 0.0, 1.0, 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 1, 0, 0, 0, 1, 1)
    assert get(GL_RGB) == bytes([153, 51, 0, 0, 0, 255, 153, 51, 0, 153, 51, 0])
    floats = glGetTexImage(GL_TEXTURE_2D, 0, GL_RGB, GL_FLOAT)
    assert floats.shape == (2, 2, 3) and floats.dtype == np.float32


def test_one_dimensional_textures(ctx):
    glBindTexture(GL_TEXTURE_1D, glGenTextures(1))
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, RGBA)
    assert glGetTexImage(GL_TEXTURE_1D, 0, GL_RGBA, GL_UNSIGNED_BYTE) == RGBA
    assert glGetTexLevelParameteriv(GL_TEXTURE_1D, 0, GL_TEXTURE_HEIGHT) == 1
    glTexSubImage1D(GL_TEXTURE_1D, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, bytes([1, 2, 3, 4]))
    assert glGetTexImage(GL_TEXTURE_1D, 0, GL_RGBA, GL_UNSIGNED_BYTE)[4:] == bytes([1, 2, 3, 4])


def test_generate_mipmap_builds_the_chain(ctx):
    glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE)
    img = np.zeros((4, 4), np.uint8)
    img[:, 2:] = 200
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 4, 4, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, img)
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 2, GL_TEXTURE_WIDTH) == 1
    assert glGetTexImage(GL_TEXTURE_2D, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE) == bytes([0, 200] * 2)
    # 1x1: the bilinear centre of (0, 200): lerp8(128, 0, 200) = 100
    assert glGetTexImage(GL_TEXTURE_2D, 2, GL_LUMINANCE, GL_UNSIGNED_BYTE) == bytes([100])
    assert bound().complete()


def test_proxy_texture_reports_sizes(ctx):
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 64, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, None)
    assert glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH) == 64


# --- bad input: a clear error, nothing changed ---------------------------------------------------

def test_short_data_is_a_value_error_naming_pixels_and_stores_nothing(ctx):
    glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
    with pytest.raises(ValueError, match="glTexImage2D pixels"):
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, bytes(47))
    assert bound().levels[0] is None
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 1, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, bytes(3))
    with pytest.raises(ValueError, match="glTexSubImage2D pixels"):
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, bytes(2))


@pytest.mark.parametrize("args, code", [
    ((GL_TEXTURE_2D, 0, GL_RGB, MAX_TEXTURE_SIZE * 2, 1, 0), GL_INVALID_VALUE),
    ((GL_TEXTURE_2D, 0, GL_RGB, -1, 1, 0), GL_INVALID_VALUE),
    ((GL_TEXTURE_2D, 15, GL_RGB, 1, 1, 0), GL_INVALID_VALUE),
    ((GL_TEXTURE_2D, -1, GL_RGB, 1, 1, 0), GL_INVALID_VALUE),
    ((GL_TEXTURE_2D, 14, GL_RGB, 2, 1, 0), GL_INVALID_VALUE),     # too big for the level
    ((GL_TEXTURE_2D, 0, 7, 1, 1, 0), GL_INVALID_VALUE),           # internal format
    ((GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 2), GL_INVALID_VALUE),      # border
    ((GL_TEXTURE_3D, 0, GL_RGB, 1, 1, 0), GL_INVALID_ENUM),
])
def test_tex_image_errors(ctx, args, code):
    glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
    with gl_error(code):
        glTexImage2D(*args, GL_RGB, GL_UNSIGNED_BYTE, bytes(64))
    assert bound().levels[0] is None


def test_format_and_type_errors(ctx):
    glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
    with gl_error(GL_INVALID_ENUM):
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 1, 1, 0, GL_INTENSITY, GL_UNSIGNED_BYTE, bytes(4))
    with gl_error(GL_INVALID_ENUM):
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 1, 1, 0, GL_RGB, GL_RGB, bytes(4))
    with gl_error(GL_INVALID_OPERATION):          # a 4-component packed type for RGB
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 1, 1, 0, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4,
                     bytes(4))
    assert bound().levels[0] is None


def test_tex_image_between_begin_and_end(ctx):
    glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
    glBegin(GL_POINTS)
    with gl_error(GL_INVALID_OPERATION):
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 1, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, bytes(3))
    glMultiTexCoord2f(GL_TEXTURE0, 0.5, 0.5)      # allowed between glBegin and glEnd
    glEnd()
    assert bound().levels[0] is None


def test_parameter_errors_change_nothing(ctx):
    glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
    for call in (lambda: glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_REPEAT),
                 lambda: glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_LINEAR),
                 lambda: glTexParameteri(GL_TEXTURE_2D, 0x1234, 0),
                 lambda: glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, 0),
                 lambda: glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_LINEAR),
                 lambda: glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP),
                 lambda: glActiveTexture(GL_TEXTURE0 + 8)):
        with gl_error(GL_INVALID_ENUM):
            call()
    with gl_error(GL_INVALID_VALUE):
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, -1)
    assert glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER) == GL_NEAREST_MIPMAP_LINEAR
    assert glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S) == GL_REPEAT
    with pytest.raises(NotImplementedError, match="GL_COMBINE"):
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE)


# --- parameters, environment, texgen -------------------------------------------------------------

def test_parameters_and_their_queries(ctx):
    glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
    assert glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER) == GL_LINEAR
    assert glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD) == 1000.0
    assert glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL) == 1000
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, [0.5, 1.5, -1, 0.25])
    np.testing.assert_array_equal(glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR),
                                  np.float32([0.5, 1, 0, 0.25]))
    assert glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR).tolist() == \
        [1073741823, 2147483647, 0, 536870911]                     # as Mesa
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_MIRRORED_REPEAT)
    assert glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T) == float(GL_MIRRORED_REPEAT)
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 3, GL_TEXTURE_WIDTH) == 0


def test_environment(ctx):
    assert glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE) == GL_MODULATE
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD)
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, [0.5, 1.5, -1, 0.25])
    assert glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE) == GL_ADD
    np.testing.assert_array_equal(glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR),
                                  np.float32([0.5, 1, 0, 0.25]))


def test_eye_plane_is_taken_under_the_modelview_of_the_call(ctx):
    np.testing.assert_array_equal(glGetTexGenfv(GL_T, GL_EYE_PLANE), [0, 1, 0, 0])
    assert glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE) == GL_EYE_LINEAR
    glTranslatef(1, 2, 3)
    glTexGenfv(GL_S, GL_EYE_PLANE, [1, 0, 0, 0])
    glLoadIdentity()                                  # a later change does not move it
    np.testing.assert_array_equal(glGetTexGenfv(GL_S, GL_EYE_PLANE), [1, 0, 0, -1])
    glTexGendv(GL_Q, GL_OBJECT_PLANE, [0, 0, 2, 1])
    np.testing.assert_array_equal(glGetTexGendv(GL_Q, GL_OBJECT_PLANE), [0, 0, 2, 1])
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
    assert glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE) == GL_SPHERE_MAP


# --- multitexture, attribute stacks --------------------------------------------------------------

def test_units_have_their_own_enables_matrices_coords_and_environment(ctx):
    glEnable(GL_TEXTURE_2D)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL)
    glActiveTexture(GL_TEXTURE1)
    assert glGetIntegerv(GL_ACTIVE_TEXTURE) == GL_TEXTURE1
    assert glIsEnabled(GL_TEXTURE_2D) == GL_FALSE
    assert glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE) == GL_MODULATE
    glMatrixMode(GL_TEXTURE)
    glTranslatef(5, 0, 0)
    glMultiTexCoord2f(GL_TEXTURE1, 0.25, 0.5)
    np.testing.assert_array_equal(glGetFloatv(GL_CURRENT_TEXTURE_COORDS), [0.25, 0.5, 0, 1])
    glActiveTexture(GL_TEXTURE0)
    np.testing.assert_array_equal(glGetFloatv(GL_TEXTURE_MATRIX)[3], [0, 0, 0, 1])
    np.testing.assert_array_equal(glGetFloatv(GL_CURRENT_TEXTURE_COORDS), [0, 0, 0, 1])
    assert glIsEnabled(GL_TEXTURE_2D) == GL_TRUE
    assert glGetIntegerv(GL_MAX_TEXTURE_UNITS) >= 2
    glClientActiveTexture(GL_TEXTURE1)
    glTexCoordPointer(2, GL_FLOAT, 0, np.zeros((3, 2), np.float32))
    glEnableClientState(GL_TEXTURE_COORD_ARRAY)
    glClientActiveTexture(GL_TEXTURE0)
    assert glIsEnabled(GL_TEXTURE_COORD_ARRAY) == GL_FALSE
    assert glGetIntegerv(GL_TEXTURE_COORD_ARRAY_SIZE) == 4
    glMatrixMode(GL_MODELVIEW)


def test_push_attrib_texture_bit_restores_bindings_and_parameters(ctx):
    a, b = glGenTextures(2)
    glBindTexture(GL_TEXTURE_2D, a)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glActiveTexture(GL_TEXTURE1)
    glEnable(GL_TEXTURE_1D)
    glPushAttrib(GL_TEXTURE_BIT)
    glDisable(GL_TEXTURE_1D)
    glActiveTexture(GL_TEXTURE0)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glBindTexture(GL_TEXTURE_2D, b)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    glPopAttrib()
    assert glGetIntegerv(GL_ACTIVE_TEXTURE) == GL_TEXTURE1
    assert glIsEnabled(GL_TEXTURE_1D) == GL_TRUE
    glActiveTexture(GL_TEXTURE0)
    assert glGetIntegerv(GL_TEXTURE_BINDING_2D) == a
    assert glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER) == GL_LINEAR
    assert glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE) == GL_MODULATE


def test_push_attrib_enable_and_current_bits_cover_every_unit(ctx):
    glActiveTexture(GL_TEXTURE1)
    glEnable(GL_TEXTURE_2D)
    glMultiTexCoord2f(GL_TEXTURE1, 0.5, 0.5)
    glActiveTexture(GL_TEXTURE0)
    glPushAttrib(GL_ENABLE_BIT | GL_CURRENT_BIT)
    glActiveTexture(GL_TEXTURE1)
    glDisable(GL_TEXTURE_2D)
    glMultiTexCoord2f(GL_TEXTURE1, 0.0, 0.0)
    glActiveTexture(GL_TEXTURE0)
    glPopAttrib()
    glActiveTexture(GL_TEXTURE1)
    assert glIsEnabled(GL_TEXTURE_2D) == GL_TRUE
    np.testing.assert_array_equal(glGetFloatv(GL_CURRENT_TEXTURE_COORDS), [0.5, 0.5, 0, 1])
    glActiveTexture(GL_TEXTURE0)


def test_arb_names():
    from softgl.api.texture import ARB_MULTITEXTURE
    assert ARB_MULTITEXTURE["GL_TEXTURE1_ARB"] == GL_TEXTURE1
    assert ARB_MULTITEXTURE["glMultiTexCoord2fARB"] is glMultiTexCoord2f
    assert ARB_MULTITEXTURE["glActiveTextureARB"] is glActiveTexture


def test_display_lists_record_texture_state_calls(ctx):
    name = glGenTextures(1)
    lst = glGenLists(1)
    glNewList(lst, GL_COMPILE)
    glBindTexture(GL_TEXTURE_2D, name)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    glEndList()
    assert glGetIntegerv(GL_TEXTURE_BINDING_2D) == 0
    glCallList(lst)
    assert glGetIntegerv(GL_TEXTURE_BINDING_2D) == name
    assert glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE) == GL_REPLACE
