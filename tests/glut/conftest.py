import pytest

from glemu import glut


@pytest.fixture(autouse=True)
def fresh_glut(monkeypatch, tmp_path):
    """Every GLUT test starts from glutInit-less state, no GLEMU_* settings, quiet output."""
    for name in ("GLEMU_FRAMES", "GLEMU_KEYS", "GLEMU_OUTPUT", "GLEMU_TICK_MS",
                 "GLEMU_MAX_TICKS", "GLEMU_SCREEN", "GLEMU_QUIET", "GLEMU_PLANES", "GLEMU_STEPS",
                 "GLEMU_WINDOW", "GLEMU_CLOCK"):
        monkeypatch.delenv(name, raising=False)
    monkeypatch.chdir(tmp_path)  # default outputs (out/<program>.png) land in tmp_path
    glut.reset()
    glut.configure_headless(quiet=True)
    yield
    glut.reset()


@pytest.fixture(scope="module")
def xserver():
    """A private Xvfb for one module's real-window tests (tests/glut/xdisplay.py)."""
    from xdisplay import XServer, missing_tools
    if missing_tools():
        pytest.skip(f"needs Xvfb, xdotool and xwd (missing: {' '.join(missing_tools())})")
    server = XServer()
    yield server
    server.stop()
