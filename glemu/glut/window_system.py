"""The window system glutMainLoop simulates: window work (map, configure, redisplay) and
the events the window system answers with (visibility, expose, resize)."""
from .capture import _capture
from .enums import GLUT_FULLY_RETAINED, GLUT_HIDDEN
from .state import _call, _fatal, _set_window, _stop_if_asked, _warning
from .windows import _post_redisplay


def _process_window_work(st):
    batch, st.work_list = st.work_list, []
    for win in batch:
        if not win.alive:
            continue
        work, win.work = win.work, set()
        if "configure" in work:
            _configure(st, win)
        if "map" in work:
            _map(st, win)
        if work & {"redisplay", "repair"}:
            _display(st, win, work)


def _configure(st, win):
    d, win.desired = win.desired, {}
    win.x, win.y = d.get("x", win.x), d.get("y", win.y)
    if st.window_system is not None:
        st.window_system.configure(win, d)  # its Configure event brings the reshape
    elif "width" in d:
        _configure_notify(st, win, d["width"], d["height"])


def _configure_notify(st, win, width, height):
    # The window system answers a resize with a ConfigureNotify, handled in the events step.
    st.system_events.append(("configure", win, max(1, width), max(1, height)))


def _map(st, win):
    # A real window is mapped too, but its first status and expose are the ones simulated
    # here, in the same pass as headless, so a window run draws the same frames.
    if st.window_system is not None:
        st.window_system.map(win, win.desired_map)
    if win.desired_map == "normal":
        if not win.shown:
            win.shown = True
            st.system_events.append(("status", win, GLUT_FULLY_RETAINED))
            st.system_events.append(("expose", win))
    else:
        win.shown = False
        st.system_events.append(("status", win, GLUT_HIDDEN))


def _process_system_events(st):
    events, st.system_events = st.system_events, []
    for event in events:
        kind, win = event[0], event[1]
        if not win.alive:
            continue
        if kind == "status":
            status = win.callbacks.get("window_status")
            if status is not None and event[2] != win.vis_state:
                win.vis_state = event[2]
                _call(win, status, event[2])
        elif kind == "expose":
            _post_redisplay(win, "repair")
        elif kind == "configure":
            width, height = event[2], event[3]
            if (width, height) != (win.width, win.height):
                _resize_framebuffer(win.ctx, width, height)
                win.width, win.height = width, height
                win.force_reshape = False
                _call(win, _reshape_callback(win), width, height)
                _post_redisplay(win, "repair")


def _resize_framebuffer(ctx, width, height):
    if hasattr(ctx, "resize"):
        ctx.resize(width, height)
        return
    from core.framebuffer import Framebuffer
    fb = ctx.fb
    ctx.fb = Framebuffer(width, height, color_buffers=len(fb.colors), alpha_bits=fb.alpha_bits,
                         ds_format=fb.ds_format, accum_bits=fb.accum_bits)


def _default_reshape(width, height):
    from ..gl import glViewport  # the GL façade, imported when first needed
    glViewport(0, 0, width, height)


def _reshape_callback(win):
    return win.callbacks.get("reshape") or _default_reshape


def _display(st, win, work):
    if win.force_reshape:
        # GLUT guarantees a reshape before the first display of a window.
        win.force_reshape = False
        _call(win, _reshape_callback(win), win.width, win.height)
    display = win.callbacks.get("display")
    if display is None:
        _warning("The following is a new check for GLUT 3.0; update your code.")
        _fatal(f"redisplay needed for window {win.num}, but no display callback.")
    _set_window(win)
    st.in_display, st.damaged = win, "repair" in work
    if st.frame_clock is not None:
        st.frame_clock.callback_started()
    try:
        display()
    finally:
        st.in_display, st.damaged = None, 0
    if win.alive:
        _capture(win)
    _stop_if_asked()
