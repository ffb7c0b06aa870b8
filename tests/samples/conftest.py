import pytest

from glemu import glut


@pytest.fixture(autouse=True)
def fresh_glut(monkeypatch, tmp_path):
    """Every sample run starts from glutInit-less state, no GLEMU_* settings, quiet output."""
    for name in ("GLEMU_FRAMES", "GLEMU_KEYS", "GLEMU_OUTPUT", "GLEMU_TICK_MS",
                 "GLEMU_MAX_TICKS", "GLEMU_SCREEN", "GLEMU_QUIET", "GLEMU_PLANES", "GLEMU_STEPS",
                 "GLEMU_WINDOW", "GLEMU_CLOCK"):
        monkeypatch.delenv(name, raising=False)
    monkeypatch.chdir(tmp_path)  # default outputs (out/<program>.png) land in tmp_path
    glut.reset()
    glut.configure_headless(quiet=True)
    yield
    glut.reset()
