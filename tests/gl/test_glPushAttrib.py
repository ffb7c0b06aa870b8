"""glPushAttrib / glPopAttrib (GL 1.5, 6.1.14): the groups a mask names are saved and
restored; other state is left as it is at the pop. Stack depth 16, with
GL_STACK_OVERFLOW / GL_STACK_UNDERFLOW, and GL_ATTRIB_STACK_DEPTH reports it."""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import assert_raises_gl, c_errors, new_ctx


def test_depth_overflow_underflow():
    new_ctx()
    assert glGetIntegerv(GL_MAX_ATTRIB_STACK_DEPTH) == 16
    assert_raises_gl(GL_STACK_UNDERFLOW, glPopAttrib)
    for k in range(16):
        glPushAttrib(GL_ALL_ATTRIB_BITS)
        assert glGetIntegerv(GL_ATTRIB_STACK_DEPTH) == k + 1
    assert_raises_gl(GL_STACK_OVERFLOW, glPushAttrib, GL_CURRENT_BIT)
    assert glGetIntegerv(GL_ATTRIB_STACK_DEPTH) == 16
    for _ in range(16):
        glPopAttrib()
    assert glGetIntegerv(GL_ATTRIB_STACK_DEPTH) == 0


def test_enable_bit_restores_all_enables_only():
    new_ctx()
    glEnable(GL_DEPTH_TEST)
    glPushAttrib(GL_ENABLE_BIT)
    glDisable(GL_DEPTH_TEST)
    glEnable(GL_BLEND)
    glEnable(GL_LIGHT3)
    glDepthFunc(GL_GREATER)
    glPopAttrib()
    assert glIsEnabled(GL_DEPTH_TEST) and not glIsEnabled(GL_BLEND) and not glIsEnabled(GL_LIGHT3)
    assert glGetIntegerv(GL_DEPTH_FUNC) == GL_GREATER     # not in GL_ENABLE_BIT


def test_groups_are_independent():
    new_ctx()
    glPushAttrib(GL_STENCIL_BUFFER_BIT)
    glStencilFunc(GL_EQUAL, 3, 0x0F)
    glStencilOp(GL_INCR, GL_DECR, GL_REPLACE)
    glEnable(GL_STENCIL_TEST)
    glDepthMask(GL_FALSE)
    glPopAttrib()
    assert glGetIntegerv(GL_STENCIL_FUNC) == GL_ALWAYS
    assert glGetIntegerv(GL_STENCIL_PASS_DEPTH_PASS) == GL_KEEP
    assert not glIsEnabled(GL_STENCIL_TEST)
    assert not glGetBooleanv(GL_DEPTH_WRITEMASK)          # not in GL_STENCIL_BUFFER_BIT


@pytest.mark.parametrize("bit,change,check", [
    ("GL_VIEWPORT_BIT", lambda: (glViewport(1, 2, 3, 4), glDepthRange(0.2, 0.3)),
     lambda: list(glGetIntegerv(GL_VIEWPORT)) == [0, 0, 16, 16] and np.allclose(glGetFloatv(GL_DEPTH_RANGE), [0, 1])),
    ("GL_DEPTH_BUFFER_BIT", lambda: (glDepthFunc(GL_ALWAYS), glDepthMask(GL_FALSE), glEnable(GL_DEPTH_TEST)),
     lambda: glGetIntegerv(GL_DEPTH_FUNC) == GL_LESS and glGetBooleanv(GL_DEPTH_WRITEMASK)
     and not glIsEnabled(GL_DEPTH_TEST)),
    ("GL_COLOR_BUFFER_BIT", lambda: (glBlendFunc(GL_SRC_ALPHA, GL_ONE), glColorMask(0, 1, 0, 1),
                                     glClearColor(1, 1, 0, 1), glEnable(GL_BLEND)),
     lambda: glGetIntegerv(GL_BLEND_SRC) == GL_ONE and list(glGetBooleanv(GL_COLOR_WRITEMASK)) == [1, 1, 1, 1]
     and np.allclose(glGetFloatv(GL_COLOR_CLEAR_VALUE), 0) and not glIsEnabled(GL_BLEND)),
    ("GL_LIGHTING_BIT", lambda: (glLightfv(GL_LIGHT0, GL_DIFFUSE, (0.5, 0.25, 0, 1)), glShadeModel(GL_FLAT),
                                 glEnable(GL_LIGHTING), glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1)),
     lambda: np.allclose(glGetLightfv(GL_LIGHT0, GL_DIFFUSE), [1, 1, 1, 1])
     and glGetIntegerv(GL_SHADE_MODEL) == GL_SMOOTH and not glIsEnabled(GL_LIGHTING)
     and not glGetBooleanv(GL_LIGHT_MODEL_TWO_SIDE)),
    ("GL_CURRENT_BIT", lambda: (glColor3f(0.5, 0, 0), glNormal3f(1, 0, 0), glEdgeFlag(GL_FALSE)),
     lambda: np.allclose(glGetFloatv(GL_CURRENT_COLOR), 1) and np.allclose(glGetFloatv(GL_CURRENT_NORMAL), [0, 0, 1])
     and glGetBooleanv(GL_EDGE_FLAG)),
    ("GL_POLYGON_BIT", lambda: (glPolygonMode(GL_FRONT_AND_BACK, GL_LINE), glCullFace(GL_FRONT),
                                glFrontFace(GL_CW), glPolygonOffset(1, 2), glEnable(GL_CULL_FACE),
                                glEnable(GL_POLYGON_OFFSET_FILL)),
     lambda: list(glGetIntegerv(GL_POLYGON_MODE)) == [GL_FILL, GL_FILL] and glGetIntegerv(GL_CULL_FACE_MODE) == GL_BACK
     and glGetIntegerv(GL_FRONT_FACE) == GL_CCW and glGetFloatv(GL_POLYGON_OFFSET_UNITS) == 0
     and not glIsEnabled(GL_CULL_FACE) and not glIsEnabled(GL_POLYGON_OFFSET_FILL)),
    ("GL_SCISSOR_BIT", lambda: (glScissor(1, 1, 2, 2), glEnable(GL_SCISSOR_TEST)),
     lambda: list(glGetIntegerv(GL_SCISSOR_BOX)) == [0, 0, 16, 16] and not glIsEnabled(GL_SCISSOR_TEST)),
    ("GL_TRANSFORM_BIT", lambda: (glMatrixMode(GL_PROJECTION), glClipPlane(GL_CLIP_PLANE1, (1, 2, 3, 4)),
                                  glEnable(GL_CLIP_PLANE1), glEnable(GL_NORMALIZE)),
     lambda: glGetIntegerv(GL_MATRIX_MODE) == GL_MODELVIEW and np.allclose(glGetClipPlane(GL_CLIP_PLANE1), 0)
     and not glIsEnabled(GL_CLIP_PLANE1) and not glIsEnabled(GL_NORMALIZE)),
    ("GL_TEXTURE_BIT", lambda: (glEnable(GL_TEXTURE_1D), glEnable(GL_TEXTURE_GEN_Q), glBindTexture(GL_TEXTURE_2D, 7),
                                glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL),
                                glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)),
     lambda: not glIsEnabled(GL_TEXTURE_1D) and not glIsEnabled(GL_TEXTURE_GEN_Q)
     and glGetIntegerv(GL_TEXTURE_BINDING_2D) == 0
     and glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE) == GL_MODULATE
     and glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE) == GL_EYE_LINEAR),
])
@pytest.mark.parametrize("all_bits", [False, True])
def test_group_restored(bit, change, check, all_bits):
    new_ctx()
    glPushAttrib(GL_ALL_ATTRIB_BITS if all_bits else globals()[bit])
    change()
    assert not check()
    glPopAttrib()
    assert check()


def test_matrices_are_not_attributes():
    new_ctx()
    glPushAttrib(GL_ALL_ATTRIB_BITS)
    glTranslatef(1, 2, 3)
    glPopAttrib()
    assert np.allclose(np.asarray(glGetFloatv(GL_MODELVIEW_MATRIX)).reshape(4, 4)[3, :3], [1, 2, 3])


def test_errors_leave_stack_and_inside_begin():
    new_ctx()
    with c_errors():
        glBegin(GL_POINTS)
        glPushAttrib(GL_ALL_ATTRIB_BITS)
        glEnd()
        assert glGetError() == GL_INVALID_OPERATION
    assert glGetIntegerv(GL_ATTRIB_STACK_DEPTH) == 0


def test_texture_bit_saves_bound_objects_parameters_not_images():
    """Table 6.15/6.16: the bindings and the bound objects' filters, wraps, border colour
    and priority are saved, as are texgen planes; images are not."""
    new_ctx(2, 2)
    glBindTexture(GL_TEXTURE_2D, 3)
    glBindTexture(GL_TEXTURE_1D, 4)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP)
    glTexGenfv(GL_T, GL_OBJECT_PLANE, (1, 2, 3, 4))
    glPushAttrib(GL_TEXTURE_BIT)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, (1, 0, 1, 0))
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, 0.5)
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, bytes(4))
    glTexGenfv(GL_T, GL_OBJECT_PLANE, (0, 0, 0, 1))
    glBindTexture(GL_TEXTURE_2D, 5)
    glBindTexture(GL_TEXTURE_1D, 0)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP)     # texture 5: not saved
    glPopAttrib()
    assert glGetIntegerv(GL_TEXTURE_BINDING_2D) == 3
    assert glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S) == GL_CLAMP
    assert glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER) == GL_LINEAR
    assert np.allclose(glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR), 0)
    assert glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY) == 1.0
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH) == 1      # the image stays
    assert glGetTexParameteriv(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER) == GL_NEAREST_MIPMAP_LINEAR
    assert np.allclose(glGetTexGenfv(GL_T, GL_OBJECT_PLANE), (1, 2, 3, 4))
    glBindTexture(GL_TEXTURE_2D, 5)
    assert glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T) == GL_CLAMP
    # a texture deleted after the push is not brought back
    glPushAttrib(GL_TEXTURE_BIT)
    glDeleteTextures([5])
    glPopAttrib()
    assert glGetIntegerv(GL_TEXTURE_BINDING_2D) == 0 and not glIsTexture(5)
