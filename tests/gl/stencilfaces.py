"""Helpers for the two-sided stencil tests: one front-facing and one back-facing quad."""
from glemu import *  # noqa: F401,F403

from glhelpers import quad, size


def front_and_back_quads():
    """The left half of the window drawn by a counter-clockwise (front) quad, the right
    half by a clockwise (back) one."""
    w, h = size()
    quad(0, 0, w // 2, h)
    glBegin(GL_QUADS)
    for x, y in ((w // 2, 0), (w // 2, h), (w, h), (w, 0)):
        glVertex3f(x, y, 0.0)
    glEnd()


def halves(stencil):
    """(front half values, back half values) of a read_stencil() array."""
    w = stencil.shape[1]
    return set(stencil[:, :w // 2].ravel().tolist()), set(stencil[:, w // 2:].ravel().tolist())
