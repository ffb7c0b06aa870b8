"""GLUT enum values are GLUT 3.7's glut.h, and the names reach `from glemu import *`."""
import pytest

from glemu import glut

# Values as written in GLUT 3.7's include/GL/glut.h.
GLUT_H = {
    "GLUT_RGB": 0, "GLUT_RGBA": 0, "GLUT_INDEX": 1, "GLUT_SINGLE": 0, "GLUT_DOUBLE": 2,
    "GLUT_ACCUM": 4, "GLUT_ALPHA": 8, "GLUT_DEPTH": 16, "GLUT_STENCIL": 32,
    "GLUT_MULTISAMPLE": 128, "GLUT_STEREO": 256, "GLUT_LUMINANCE": 512,
    "GLUT_LEFT_BUTTON": 0, "GLUT_MIDDLE_BUTTON": 1, "GLUT_RIGHT_BUTTON": 2,
    "GLUT_DOWN": 0, "GLUT_UP": 1,
    "GLUT_KEY_F1": 1, "GLUT_KEY_F12": 12, "GLUT_KEY_LEFT": 100, "GLUT_KEY_UP": 101,
    "GLUT_KEY_RIGHT": 102, "GLUT_KEY_DOWN": 103, "GLUT_KEY_PAGE_UP": 104,
    "GLUT_KEY_PAGE_DOWN": 105, "GLUT_KEY_HOME": 106, "GLUT_KEY_END": 107, "GLUT_KEY_INSERT": 108,
    "GLUT_NOT_VISIBLE": 0, "GLUT_VISIBLE": 1, "GLUT_HIDDEN": 0, "GLUT_FULLY_RETAINED": 1,
    "GLUT_PARTIALLY_RETAINED": 2, "GLUT_FULLY_COVERED": 3, "GLUT_MENU_NOT_IN_USE": 0,
    "GLUT_MENU_IN_USE": 1, "GLUT_LEFT": 0, "GLUT_ENTERED": 1,
    "GLUT_WINDOW_X": 100, "GLUT_WINDOW_Y": 101, "GLUT_WINDOW_WIDTH": 102,
    "GLUT_WINDOW_HEIGHT": 103, "GLUT_WINDOW_BUFFER_SIZE": 104, "GLUT_WINDOW_STENCIL_SIZE": 105,
    "GLUT_WINDOW_DEPTH_SIZE": 106, "GLUT_WINDOW_RED_SIZE": 107, "GLUT_WINDOW_GREEN_SIZE": 108,
    "GLUT_WINDOW_BLUE_SIZE": 109, "GLUT_WINDOW_ALPHA_SIZE": 110,
    "GLUT_WINDOW_ACCUM_RED_SIZE": 111, "GLUT_WINDOW_ACCUM_GREEN_SIZE": 112,
    "GLUT_WINDOW_ACCUM_BLUE_SIZE": 113, "GLUT_WINDOW_ACCUM_ALPHA_SIZE": 114,
    "GLUT_WINDOW_DOUBLEBUFFER": 115, "GLUT_WINDOW_RGBA": 116, "GLUT_WINDOW_PARENT": 117,
    "GLUT_WINDOW_NUM_CHILDREN": 118, "GLUT_WINDOW_COLORMAP_SIZE": 119,
    "GLUT_WINDOW_NUM_SAMPLES": 120, "GLUT_WINDOW_STEREO": 121, "GLUT_WINDOW_CURSOR": 122,
    "GLUT_WINDOW_FORMAT_ID": 123, "GLUT_SCREEN_WIDTH": 200, "GLUT_SCREEN_HEIGHT": 201,
    "GLUT_SCREEN_WIDTH_MM": 202, "GLUT_SCREEN_HEIGHT_MM": 203, "GLUT_MENU_NUM_ITEMS": 300,
    "GLUT_DISPLAY_MODE_POSSIBLE": 400, "GLUT_INIT_WINDOW_X": 500, "GLUT_INIT_WINDOW_Y": 501,
    "GLUT_INIT_WINDOW_WIDTH": 502, "GLUT_INIT_WINDOW_HEIGHT": 503, "GLUT_INIT_DISPLAY_MODE": 504,
    "GLUT_ELAPSED_TIME": 700, "GLUT_HAS_KEYBOARD": 600, "GLUT_NUM_MOUSE_BUTTONS": 605,
    "GLUT_OVERLAY_POSSIBLE": 800, "GLUT_NORMAL_DAMAGED": 804, "GLUT_ACTIVE_SHIFT": 1,
    "GLUT_ACTIVE_CTRL": 2, "GLUT_ACTIVE_ALT": 4, "GLUT_CURSOR_INHERIT": 100,
    "GLUT_CURSOR_NONE": 101, "GLUT_CURSOR_FULL_CROSSHAIR": 102,
}


@pytest.mark.parametrize("name", sorted(GLUT_H))
def test_value_is_glut_h(name):
    assert getattr(glut, name) == GLUT_H[name]


def test_values_agree_with_pyopengl_constants():
    constants = pytest.importorskip("OpenGL.raw.GLUT.constants")
    names = [n for n in glut.__all__ if n.startswith("GLUT_") and hasattr(constants, n)]
    assert len(names) > 130
    wrong = {n: (getattr(glut, n), int(getattr(constants, n))) for n in names
             if getattr(glut, n) != int(getattr(constants, n))}
    assert not wrong


def test_all_lists_the_public_names_and_star_import_exports_them():
    assert {"glutInit", "glutMainLoop", "glutTimerFunc", "glutLeaveMainLoop",
            "GLUT_STENCIL", "GLUT_KEY_LEFT"} <= set(glut.__all__)
    assert all(n.startswith(("glut", "GLUT_")) for n in glut.__all__)
    namespace = {}
    exec("from glemu import *", namespace)
    missing = [n for n in glut.__all__ if namespace.get(n) is not getattr(glut, n)]
    assert not missing
    # Helpers of the headless loop are not GLUT names and stay out of the star import.
    assert "configure_headless" not in namespace and "reset" not in glut.__all__
