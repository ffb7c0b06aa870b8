"""State retrieval: glutGet, glutDeviceGet, glutLayerGet, modifiers, GL extensions."""
from .enums import *  # noqa: F403,F405  (the glutGet tables name most of glut.h)
from .settings import _screen_size
from .state import (_current_menu, _current_window, _elapsed_ms, _fatal, _state, _text,
                    _warning)
from .visuals import _determine_visual


def glutGet(param):
    param = int(param)
    st = _state
    simple = {
        GLUT_INIT_WINDOW_X: lambda: st.init_x, GLUT_INIT_WINDOW_Y: lambda: st.init_y,
        GLUT_INIT_WINDOW_WIDTH: lambda: st.init_width,
        GLUT_INIT_WINDOW_HEIGHT: lambda: st.init_height,
        GLUT_INIT_DISPLAY_MODE: lambda: st.display_mode,
        GLUT_SCREEN_WIDTH: lambda: _screen_size()[0],
        GLUT_SCREEN_HEIGHT: lambda: _screen_size()[1],
        # A 96 dpi screen.
        GLUT_SCREEN_WIDTH_MM: lambda: round(_screen_size()[0] * 25.4 / 96),
        GLUT_SCREEN_HEIGHT_MM: lambda: round(_screen_size()[1] * 25.4 / 96),
        GLUT_MENU_NUM_ITEMS: lambda: len(_current_menu("glutGet(GLUT_MENU_NUM_ITEMS)").items),
        GLUT_DISPLAY_MODE_POSSIBLE: lambda: int(_determine_visual()[0] is not None),
        GLUT_ELAPSED_TIME: _elapsed_ms,
    }
    if param in simple:
        return simple[param]()
    window_caps = {
        GLUT_WINDOW_BUFFER_SIZE: "bufsize", GLUT_WINDOW_STENCIL_SIZE: "stencil",
        GLUT_WINDOW_DEPTH_SIZE: "depth", GLUT_WINDOW_RED_SIZE: "red",
        GLUT_WINDOW_GREEN_SIZE: "green", GLUT_WINDOW_BLUE_SIZE: "blue",
        GLUT_WINDOW_ALPHA_SIZE: "alpha", GLUT_WINDOW_ACCUM_RED_SIZE: "acred",
        GLUT_WINDOW_ACCUM_GREEN_SIZE: "acgreen", GLUT_WINDOW_ACCUM_BLUE_SIZE: "acblue",
        GLUT_WINDOW_ACCUM_ALPHA_SIZE: "acalpha", GLUT_WINDOW_DOUBLEBUFFER: "double",
        GLUT_WINDOW_RGBA: "rgba", GLUT_WINDOW_NUM_SAMPLES: "samples",
        GLUT_WINDOW_STEREO: "stereo", GLUT_WINDOW_FORMAT_ID: "xvisual",
    }
    window_other = {
        GLUT_WINDOW_X: lambda w: w.x, GLUT_WINDOW_Y: lambda w: w.y,
        GLUT_WINDOW_WIDTH: lambda w: w.width, GLUT_WINDOW_HEIGHT: lambda w: w.height,
        GLUT_WINDOW_PARENT: lambda w: 0, GLUT_WINDOW_NUM_CHILDREN: lambda w: 0,
        GLUT_WINDOW_COLORMAP_SIZE: lambda w: 0,  # RGBA windows have no colormap
        GLUT_WINDOW_CURSOR: lambda w: w.cursor,
    }
    if param in window_caps or param in window_other:
        win = _current_window(f"glutGet({param})")
        if param in window_other:
            return window_other[param](win)
        return win.visual.cap(window_caps[param])
    _warning(f"invalid glutGet parameter: {param}")
    return -1


def glutDeviceGet(param):
    param = int(param)
    values = {GLUT_HAS_KEYBOARD: 1, GLUT_HAS_MOUSE: 1, GLUT_HAS_SPACEBALL: 0,
              GLUT_HAS_DIAL_AND_BUTTON_BOX: 0, GLUT_HAS_TABLET: 0, GLUT_NUM_MOUSE_BUTTONS: 3,
              GLUT_NUM_SPACEBALL_BUTTONS: 0, GLUT_NUM_BUTTON_BOX_BUTTONS: 0, GLUT_NUM_DIALS: 0,
              GLUT_NUM_TABLET_BUTTONS: 0, GLUT_HAS_JOYSTICK: 0, GLUT_OWNS_JOYSTICK: 0,
              GLUT_JOYSTICK_BUTTONS: 0, GLUT_JOYSTICK_AXES: 0, GLUT_JOYSTICK_POLL_RATE: 0,
              GLUT_DEVICE_KEY_REPEAT: _state.options.get("key_repeat", GLUT_KEY_REPEAT_DEFAULT)}
    if param == GLUT_DEVICE_IGNORE_KEY_REPEAT:
        return _current_window("glutDeviceGet").ignore_key_repeat
    if param in values:
        return values[param]
    _warning(f"invalid glutDeviceGet parameter: {param}")
    return -1


def glutLayerGet(param):
    param = int(param)
    values = {GLUT_OVERLAY_POSSIBLE: 0, GLUT_LAYER_IN_USE: GLUT_NORMAL, GLUT_HAS_OVERLAY: 0,
              GLUT_TRANSPARENT_INDEX: -1, GLUT_OVERLAY_DAMAGED: -1}
    if param == GLUT_NORMAL_DAMAGED:
        return int(bool(_state.damaged))
    if param in values:
        return values[param]
    _warning(f"invalid glutLayerGet param: {param}")
    return -1


def glutUseLayer(layer):
    if int(layer) != GLUT_NORMAL:
        _fatal("glutUseLayer: window has no overlay established")


def glutGetModifiers():
    if _state.modifiers is None:
        _warning("glutCurrentModifiers: do not call outside core input callback.")
        return 0
    return _state.modifiers


def glutExtensionSupported(extension):
    """1 if the current window's GL_EXTENSIONS names `extension` (GLUT 3.7 glut_ext.c)."""
    name = _text(extension)
    if not name or " " in name:
        return 0
    from .. import gl  # the GL façade, imported when first needed
    exts = gl.glGetString(gl.GL_EXTENSIONS) or b""
    return int(name in _text(exts).split())


def glutReportErrors():
    from .. import gl
    while True:
        err = gl.glGetError()
        if not err:
            return
        _warning(f"GL error: 0x{int(err):04X}")


__all__ = [n for n in dir() if n.startswith("glut")]
