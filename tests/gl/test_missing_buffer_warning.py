"""Enabling GL_DEPTH_TEST / GL_STENCIL_TEST without the buffer: one warning line per context."""
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import new_ctx


@pytest.mark.parametrize("cap, name, flag", [(GL_DEPTH_TEST, "GL_DEPTH_TEST", "GLUT_DEPTH"),
                                             (GL_STENCIL_TEST, "GL_STENCIL_TEST", "GLUT_STENCIL")])
def test_warns_once_per_context(capsys, cap, name, flag):
    new_ctx(4, 4, depth_bits=0, stencil_bits=0)
    glEnable(cap)
    glDisable(cap)
    glEnable(cap)
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and name in err and flag in err
    new_ctx(4, 4, depth_bits=0, stencil_bits=0)
    glEnable(cap)
    assert name in capsys.readouterr().err


def test_no_warning_with_the_buffer(capsys):
    new_ctx(4, 4, depth_bits=24, stencil_bits=8)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_STENCIL_TEST)
    assert capsys.readouterr().err == ""


def test_depth_only_context_warns_for_stencil_only(capsys):
    new_ctx(4, 4, depth_bits=24, stencil_bits=0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_STENCIL_TEST)
    err = capsys.readouterr().err
    assert "GL_STENCIL_TEST" in err and "GL_DEPTH_TEST" not in err


def test_glut_single_rgb_window_gets_no_depth_and_a_warning(capsys):
    from glemu import glut
    glut.reset()
    glut.configure_headless(quiet=True, output="none")
    glutInit(["nodepth"])
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
    glutCreateWindow("nodepth")
    assert glutGet(GLUT_WINDOW_DEPTH_SIZE) == 0
    glEnable(GL_DEPTH_TEST)
    assert "GL_DEPTH_TEST" in capsys.readouterr().err
    glut.reset()
