"""Helpers for the evaluator tests: a reference Bezier evaluation and the points an
evaluator draws, read back through feedback mode."""
import numpy as np

from glemu import (GL_4D_COLOR_TEXTURE, GL_FEEDBACK, GL_POINT_TOKEN, GL_RENDER, glFeedbackBuffer,
                   glRenderMode, glViewport)


def de_casteljau(points, t):
    p = np.array(points, np.float64)
    while len(p) > 1:
        p = (1 - t) * p[:-1] + t * p[1:]
    return p[0]


def feedback_points(draw):
    """The vertices of the point records draw() makes, in a 2x2 viewport (window x, y = object
    x, y + 1)."""
    glViewport(0, 0, 2, 2)
    glFeedbackBuffer(4000, GL_4D_COLOR_TEXTURE)
    glRenderMode(GL_FEEDBACK)
    draw()
    recs = glRenderMode(GL_RENDER)
    return [r[1] for r in recs if r[0] == GL_POINT_TOKEN]


def object_xyz(v):
    x, y, z = np.asarray(v.vertex[:3], np.float64)
    return np.array([x - 1, y - 1, 2 * z - 1])
