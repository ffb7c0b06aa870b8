"""glutStrokeCharacter / glutStrokeWidth / glutStrokeLength (and freeglut's glutStrokeHeight,
glutStrokeString) as GLUT 3.7 does them: one GL_LINE_STRIP per stroke, then
glTranslatef(right, 0, 0); widths are `right` truncated to an int.

The strips are read back through feedback mode and compared with the font table; a frame
of stroked text is compared with Mesa drawing the same strips through PyOpenGL."""
import numpy as np
import pytest

import glemu
from glemu import *  # noqa: F401,F403
from glemu import context as _context

from fonthelp import lit, pixel_window, strips
from oracle import requires_mesa, run_mesa

STROKE_FONTS = [GLUT_STROKE_ROMAN, GLUT_STROKE_MONO_ROMAN]


@pytest.fixture(autouse=True)
def no_context():
    yield
    _context.make_current(None)


def modelview_x():
    return float(np.asarray(glGetFloatv(GL_MODELVIEW_MATRIX))[3][0])


# ----------------------------------------------------------------------- widths and lengths
def test_widths_are_glut_37_truncated_rights():
    # GLUT 3.7's glut_roman.c: 'M' right 97.2105, 'A' 80.4905; the mono font is 104.762 wide.
    assert glutStrokeWidth(GLUT_STROKE_ROMAN, "M") == 97
    assert glutStrokeWidth(GLUT_STROKE_ROMAN, ord("A")) == 80
    assert glutStrokeWidth(GLUT_STROKE_ROMAN, b"A") == 80
    assert {glutStrokeWidth(GLUT_STROKE_MONO_ROMAN, c) for c in range(32, 128)} == {104}
    for font in STROKE_FONTS:
        # 128 codes; 0..31 have no strokes and no width.
        assert all(glutStrokeWidth(font, c) == 0 for c in (*range(32), 128, 200, -1, "\u20ac"))
        assert glutStrokeHeight(font) == pytest.approx(152.381, abs=1e-3)


def test_length_is_the_sum_of_the_truncated_widths():
    text = "Depth complexity"
    for font in STROKE_FONTS:
        total = sum(glutStrokeWidth(font, ch) for ch in text)
        assert glutStrokeLength(font, text) == glutStrokeLength(font, text.encode()) == total
        assert glutStrokeLength(font, text + "\0more\xe9") == total
    # Truncation per character, as GLUT 3.7 accumulates (freeglut would round the float sum).
    assert glutStrokeLength(GLUT_STROKE_MONO_ROMAN, "MMMMMMMMMM") == 1040


# ------------------------------------------------------------------------------ drawing
def line_records(draw):
    """The feedback line records draw() makes in a 400x400 window whose object units are
    window pixels, as (token, (x0, y0), (x1, y1))."""
    glViewport(0, 0, 400, 400)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, 400, 0, 400, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glFeedbackBuffer(20000, GL_2D)
    glRenderMode(GL_FEEDBACK)
    draw()
    recs = glRenderMode(GL_RENDER)
    return [(r[0], tuple(r[1].vertex[:2]), tuple(r[2].vertex[:2])) for r in recs]


@pytest.mark.parametrize("font", STROKE_FONTS, ids=lambda f: f.name)
def test_each_stroke_is_one_line_strip_then_the_pen_moves(font):
    pixel_window()
    for ch in "AQ@8%g":
        c = ord(ch)

        def draw():
            glTranslatef(100, 100, 0)
            glutStrokeCharacter(font, ch)
        got = line_records(draw)
        # Every segment of every strip, in order. Feedback writes GL_LINE_TOKEN for each,
        # also the first of a strip: Mesa writes no reset token for plain lines, and glemu
        # follows it (tests/mesa/test_diff_feedback_streams.py).
        want = []
        for points in strips(font, c):
            for i in range(len(points) - 1):
                want.append((GL_LINE_TOKEN, tuple(points[i] + 100), tuple(points[i + 1] + 100)))
        assert len(got) == len(want) > 0, ch
        for (tg, ag, bg), (tw, aw, bw) in zip(got, want):
            assert tg == tw
            assert ag == pytest.approx(aw, abs=1e-3) and bg == pytest.approx(bw, abs=1e-3)
        assert modelview_x() == pytest.approx(100 + float(font.data["right"][c]), abs=1e-4)


def test_characters_without_strokes_draw_nothing_and_do_not_move():
    pixel_window()
    for font in STROKE_FONTS:
        assert line_records(lambda: [glutStrokeCharacter(font, c) for c in (5, 128, -3, 300)]) == []
        assert modelview_x() == 0.0
    # The space has no strokes but a width: the pen moves.
    glutStrokeCharacter(GLUT_STROKE_ROMAN, " ")
    assert modelview_x() == pytest.approx(float(GLUT_STROKE_ROMAN.data["right"][32]))


def test_display_list_replays_the_strokes():
    def draw_list():
        glTranslatef(50, 50, 0)
        glCallList(lst)
    pixel_window()
    lst = glGenLists(1)
    glNewList(lst, GL_COMPILE)
    glutStrokeCharacter(GLUT_STROKE_ROMAN, "K")
    glEndList()
    direct = line_records(lambda: (glTranslatef(50, 50, 0), glutStrokeCharacter(GLUT_STROKE_ROMAN, "K")))
    assert line_records(draw_list) == direct and len(direct) == 3


def test_a_bitmap_or_unknown_font_warns_and_draws_nothing(capsys):
    pixel_window()
    for bad in (GLUT_BITMAP_8_BY_13, None, 0):
        assert line_records(lambda: glutStrokeCharacter(bad, "A")) == []
        assert glutStrokeWidth(bad, "A") == 0
        assert glutStrokeLength(bad, "AB") == 0
        assert glutStrokeHeight(bad) == 0.0
    err = capsys.readouterr().err
    assert err.count("glutStrokeCharacter: stroke font") == 3
    assert "Make sure you're not passing a bitmap font." in err
    assert modelview_x() == 0.0 and glGetError() == GL_NO_ERROR


def test_stroke_string_newline_goes_back_and_down():
    pixel_window()
    got = line_records(lambda: (glTranslatef(0, 200, 0), glutStrokeString(GLUT_STROKE_ROMAN, "I\nI")))
    d = GLUT_STROKE_ROMAN.data
    x = float(strips(GLUT_STROKE_ROMAN, ord("I"))[0][0][0])
    assert [(round(a[0], 3), round(a[1], 3)) for _, a, _ in got] == [
        (round(x, 3), 300.0), (round(x, 3), round(300.0 - float(d["height"]), 3))]
    assert modelview_x() == pytest.approx(float(d["right"][ord("I")]), abs=1e-4)


# -------------------------------------------------------------------------------- Mesa
@requires_mesa
def test_stroked_text_matches_mesa_drawing_the_same_strips():
    text = "Stencil 8!"

    def setup(gl):
        gl.glViewport(0, 0, 128, 48)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glOrtho(0, 128, 0, 48, -1, 1)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glClearColor(0, 0, 0, 0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glColor3f(1, 1, 0)
        gl.glTranslatef(3.3, 12.7, 0)
        gl.glScalef(0.12, 0.2, 1)

    def scene_mesa(gl):
        setup(gl)
        for ch in text:
            for points in strips(GLUT_STROKE_ROMAN, ord(ch)):
                gl.glBegin(gl.GL_LINE_STRIP)
                for x, y in points.tolist():
                    gl.glVertex2f(x, y)
                gl.glEnd()
            gl.glTranslatef(float(GLUT_STROKE_ROMAN.data["right"][ord(ch)]), 0, 0)

    def scene_glemu(gl):
        setup(gl)
        for ch in text:
            gl.glutStrokeCharacter(GLUT_STROKE_ROMAN, ch)

    mesa = run_mesa(scene_mesa, width=128, height=48, depth_bits=0, stencil_bits=0)
    c = _context.create_context(128, 48, alpha_bits=8, depth_bits=0, stencil_bits=0)
    _context.make_current(c)
    scene_glemu(glemu)
    ours = np.asarray(glReadPixels(0, 0, 128, 48, GL_RGBA, GL_UNSIGNED_BYTE), np.uint8).reshape(48, 128, 4)
    on_mesa, on_ours = mesa.color[..., 0] > 0, ours[..., 0] > 0
    assert on_mesa.sum() > 200
    assert (on_mesa == on_ours).all(), f"{int((on_mesa != on_ours).sum())} pixels differ"
