"""glemu gives a GL 1.x program every name PyOpenGL's star imports give it.

A program ported with only its imports changed (`from OpenGL.GL import *`, `from OpenGL.GLU
import *`, `from OpenGL.GLUT import *` -> `from glemu import *`) must find each name it used.
The names compared are what those star imports bind: of OpenGL.GL, those of GL 1.0 and 1.1
(the names PyOpenGL's GL 1.2 ... 4.6 modules bring are not asked for, though glemu has some);
of OpenGL.GLU and OpenGL.GLUT, all. Names glemu lacks on purpose are listed below with the
reason. Every integer constant both have must have PyOpenGL's value.

Skipped only when PyOpenGL cannot be imported (it is a test dependency: see pyproject.toml).
"""
import ctypes
import importlib
import re
import types

import pytest

import glemu

GL = pytest.importorskip("OpenGL.GL", reason="PyOpenGL cannot be imported: nothing to compare with")
GLU = pytest.importorskip("OpenGL.GLU")
GLUT = pytest.importorskip("OpenGL.GLUT")

LATER_VERSIONS = ("1_2", "1_3", "1_4", "1_5", "2_0", "2_1", "3_0", "3_1", "3_2", "3_3",
                  "4_0", "4_1", "4_2", "4_3", "4_4", "4_5", "4_6")

# --- deliberate exceptions ------------------------------------------------------------------
# Names bound to modules (OpenGL.GL.exceptional, ctypes, os, sys, ...) are PyOpenGL's own
# imports, not API: they are left out without being listed.
EXCEPTIONS = {
    # PyOpenGL's machinery: platform binding, array handlers, context data, error-checking
    # hooks, wrapper classes, extension loaders, its Python-2/3 helpers and ctypes re-exports.
    "ARRAY_TYPE_TO_CONSTANT", "ArgumentError", "Constant", "Error", "bytes", "c_int",
    "c_ubyte", "c_void_p", "int32_t", "int64_t", "long", "size_t", "sizeof", "unicode",
    "FUNCTION_TYPE", "PLATFORM", "CurrentContextIsValid", "INITIALIZED", "HAVE_FREEGLUT",
    "GLUTCallback", "GLUTMenuCallback", "GLUTTimerCallback", "glutGetProcAddress",
    "cleanupWindowContext", "fgDeinitialize", "GLUT", "c_char_p", "integer_types", "void",
    # ctypes callback types of GL 4.3 / vendor debug and Vulkan-interop extensions.
    "GLDEBUGPROC", "GLDEBUGPROCAMD", "GLDEBUGPROCARB", "GLDEBUGPROCKHR", "GLVULKANPROCNV",
    # PyOpenGL's array-type tokens (not GL enums: GL_CHAR is `bytes`, GL_VOID_P an object)
    # and a pseudo-enum of its own; GL_FIXED / GL_HALF_FLOAT / GL_HALF_NV / GL_INT64 /
    # GL_UNSIGNED_INT64 name data types of OpenGL ES, GL 3.0 and extensions.
    "GL_CHAR", "GL_VOID_P", "GL_INTERLEAVED_ARRAY_POINTER", "GL_FIXED", "GL_HALF_FLOAT",
    "GL_HALF_NV", "GL_INT64", "GL_UNSIGNED_INT64",
    # GLU NURBS: glemu has no NURBS renderer (its constants are defined, the calls are not).
    "GLUnurbs", "GLUnurbsObj", "gluNewNurbsRenderer", "gluDeleteNurbsRenderer", "gluBeginCurve",
    "gluEndCurve", "gluBeginSurface", "gluEndSurface", "gluBeginTrim", "gluEndTrim",
    "gluNurbsCurve", "gluNurbsSurface", "gluPwlCurve", "gluNurbsProperty", "gluGetNurbsProperty",
    "gluLoadSamplingMatrices", "gluNurbsCallback", "gluNurbsCallbackData",
    "gluNurbsCallbackDataEXT",
    # GLU 1.3 mipmap calls for GL 1.2 features (3D textures, level ranges).
    "gluBuild1DMipmapLevels", "gluBuild2DMipmapLevels", "gluBuild3DMipmapLevels", "gluBuild3DMipmaps",
    # GLU 1.0 spellings of the tessellator object type (glemu has GLUtesselator).
    "GLUtesselatorObj", "GLUtriangulatorObj",
    # GLUT windows glemu's headless window system does not model: subwindows, overlays,
    # colour-index colormaps, game mode, video resizing, forced joystick polls.
    "glutCreateSubWindow", "glutEstablishOverlay", "glutRemoveOverlay", "glutShowOverlay",
    "glutHideOverlay", "glutPostOverlayRedisplay", "glutPostWindowOverlayRedisplay",
    "glutSetColor", "glutGetColor", "glutCopyColormap", "glutGameModeString", "glutEnterGameMode",
    "glutLeaveGameMode", "glutGameModeGet", "glutVideoResizeGet", "glutSetupVideoResizing",
    "glutStopVideoResizing", "glutVideoResize", "glutVideoPan", "glutForceJoystickFunc",
    # freeglut-only calls (glemu's GLUT is GLUT 3.7, plus glutLeaveMainLoop/glutSetOption).
    "glutMainLoopEvent", "glutCheckLoop", "glutCloseFunc", "glutWMCloseFunc", "glutMenuDestroyFunc",
    "glutMouseWheelFunc", "glutFullScreenToggle", "glutInitContextFlags", "glutInitContextProfile",
    "glutInitContextVersion", "glutGetMenuData", "glutSetMenuData", "glutGetWindowData",
    "glutSetWindowData", "glutGetModeValues", "glutSolidCylinder", "glutWireCylinder",
    "glutSolidRhombicDodecahedron", "glutWireRhombicDodecahedron", "glutSolidSierpinskiSponge",
    "glutWireSierpinskiSponge", "GLUT_GUARD_CALLBACKS",
    # freeglut keys whose PyOpenGL value (6) is wrong (freeglut: 0x6E..0x6F, and 6 is GLUT_KEY_F6).
    "GLUT_KEY_BEGIN", "GLUT_KEY_DELETE", "GLUT_KEY_NUM_LOCK",
}
# Whole groups by name: PyOpenGL's per-extension availability checks of GL 1.2+ (glInitXxx
# for GL 1.0 and 1.1 are provided), its GLU/GLUT object holders.
EXCEPTION_PATTERNS = [re.compile(p) for p in (
    r"^glInit(?!Gl1[01]VERSION$)\w+$",
    r"^(GLUstruct|glustruct|glunurbs|projection|special|fonts|lazy|logs|available)$",
)]


def star_names(module):
    names = getattr(module, "__all__", None)
    if names is None:
        names = [n for n in dir(module) if not n.startswith("_")]
    return [n for n in names if not isinstance(getattr(module, n, None), types.ModuleType)]


def gl_1x_names():
    later = set()
    for v in LATER_VERSIONS:
        later |= set(dir(importlib.import_module("OpenGL.GL.VERSION.GL_" + v)))
    base = set(dir(importlib.import_module("OpenGL.GL.VERSION.GL_1_1")))
    return [n for n in star_names(GL) if n not in later or n in base]


def excepted(name):
    return name in EXCEPTIONS or any(p.match(name) for p in EXCEPTION_PATTERNS)


def required():
    return sorted(set(gl_1x_names()) | set(star_names(GLU)) | set(star_names(GLUT)))


def test_every_name_of_a_gl_1x_program_exists():
    have = set(dir(glemu))
    missing = [n for n in required() if n not in have and not excepted(n)]
    assert missing == []


def test_the_exceptions_are_still_needed():
    """An exception glemu now provides, or that PyOpenGL no longer has, leaves the list."""
    have = set(dir(glemu))
    names = set(required())
    stale = sorted(n for n in EXCEPTIONS if n in have or n not in names)
    assert stale == []


def test_constants_have_pyopengl_values():
    wrong = []
    for module in (GL, GLU, GLUT):
        for n in star_names(module):
            if not n.startswith(("GL_", "GLU_", "GLUT_")) or not hasattr(glemu, n):
                continue
            v = getattr(module, n)
            if isinstance(v, int) and not isinstance(v, bool) and int(getattr(glemu, n)) != int(v):
                wrong.append((n, getattr(glemu, n), int(v)))
    assert wrong == []


def test_type_names_are_pyopengl_ctypes_types():
    for n in star_names(GL):
        v = getattr(GL, n)
        if re.match(r"^GL[a-z]\w*$", n) and isinstance(v, type) and issubclass(v, ctypes._SimpleCData):
            assert getattr(glemu, n) is v, n
    assert glemu.GLvoid is None
    for n in ("GLfloat_2", "GLfloat_3", "GLfloat_4", "GLdouble_2", "GLdouble_3", "GLdouble_4", "GLubyte_3"):
        mine, theirs = getattr(glemu, n), getattr(GL, n)
        assert issubclass(mine, ctypes.Array), n
        assert (mine._type_, mine._length_) == (theirs._type_, theirs._length_), n
