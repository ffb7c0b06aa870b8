"""glutInitDisplayMode / glutInitDisplayString -> the planes of the window's context."""
import pytest

from glemu import glut
from glemu.glut import *  # noqa: F401,F403


def make_window(mode=None, string=None, size=(32, 24)):
    glutInit(["test_display_mode"])
    if mode is not None:
        glutInitDisplayMode(mode)
    if string is not None:
        glutInitDisplayString(string)
    glutInitWindowSize(*size)
    glutCreateWindow("planes")
    return glut._state.current.ctx


def planes():
    """What glutGet reports for the current window."""
    return dict(depth=glutGet(GLUT_WINDOW_DEPTH_SIZE), stencil=glutGet(GLUT_WINDOW_STENCIL_SIZE),
                alpha=glutGet(GLUT_WINDOW_ALPHA_SIZE), accum=glutGet(GLUT_WINDOW_ACCUM_RED_SIZE),
                accum_alpha=glutGet(GLUT_WINDOW_ACCUM_ALPHA_SIZE),
                double=glutGet(GLUT_WINDOW_DOUBLEBUFFER))


@pytest.mark.parametrize("mode, ds, depth, stencil", [
    (GLUT_RGB | GLUT_SINGLE, "NONE", 0, 0),
    (GLUT_RGB | GLUT_DEPTH, "D24X8", 24, 0),
    (GLUT_RGB | GLUT_DEPTH | GLUT_STENCIL, "D24S8", 24, 8),
    (GLUT_RGB | GLUT_STENCIL, "S8", 0, 8),  # no depth asked, none given
    (GLUT_DOUBLE | GLUT_RGB | GLUT_STENCIL | GLUT_MULTISAMPLE, "S8", 0, 8),
])
def test_mode_depth_stencil_policy(mode, ds, depth, stencil):
    ctx = make_window(mode)
    assert ctx.fb.ds_format.name == ds
    assert (ctx.fb.depth_bits, ctx.fb.stencil_bits) == (depth, stencil)
    got = planes()
    assert (got["depth"], got["stencil"]) == (depth, stencil)
    assert glutGet(GLUT_WINDOW_NUM_SAMPLES) == 0  # GLUT_MULTISAMPLE dropped, as GLUT does


def test_default_mode_is_glut_37s_rgb_single_depth():
    ctx = make_window()
    assert glutGet(GLUT_INIT_DISPLAY_MODE) == GLUT_RGB | GLUT_SINGLE | GLUT_DEPTH
    assert ctx.fb.ds_format.name == "D24X8" and not ctx.double and len(ctx.fb.colors) == 1


@pytest.mark.parametrize("mode, alpha, accum, accum_alpha, double", [
    (GLUT_RGB, 0, 0, 0, 0),
    (GLUT_RGBA | GLUT_ALPHA, 8, 0, 0, 0),
    (GLUT_RGB | GLUT_ACCUM, 0, 16, 0, 0),
    (GLUT_RGB | GLUT_ACCUM | GLUT_ALPHA | GLUT_DOUBLE, 8, 16, 16, 1),
])
def test_mode_alpha_accum_double(mode, alpha, accum, accum_alpha, double):
    ctx = make_window(mode)
    assert planes() == dict(depth=0, stencil=0, alpha=alpha, accum=accum,
                            accum_alpha=accum_alpha, double=double)
    assert ctx.fb.alpha_bits == alpha
    assert (ctx.fb.accum is not None) == bool(accum)
    assert len(ctx.fb.colors) == (2 if double else 1) and ctx.double == bool(double)
    assert glutGet(GLUT_WINDOW_BUFFER_SIZE) == 24 + alpha
    assert glutGet(GLUT_WINDOW_RGBA) == 1
    assert glutGet(GLUT_WINDOW_RED_SIZE) == 8


@pytest.mark.parametrize("mode", [GLUT_INDEX, GLUT_RGB | GLUT_STEREO, GLUT_LUMINANCE])
def test_mode_nothing_satisfies_is_a_fatal_error(mode):
    glutInit(["prog"])
    glutInitDisplayMode(mode)
    assert glutGet(GLUT_DISPLAY_MODE_POSSIBLE) == 0
    with pytest.raises(glut.GLUTError, match=r"^GLUT: Fatal Error in prog: visual with "
                                             r"necessary capabilities not found\.$"):
        glutCreateWindow("none")
    assert glutGetWindow() == 0


@pytest.mark.parametrize("string, ds", [
    ("stencil~1 depth", "D15S1"),     # fewest stencil bits >= 1, among formats with depth
    ("depth stencil~1", "D24X4S4"),   # words compare in order: most depth first
    ("stencil>=4", "S8"),             # most stencil bits, no depth asked
    ("stencil>=4 depth", "D24S8"),
    ("stencil=4", "D24X4S4"),         # exactly 4 bits, then fewest depth bits
    ("stencil", "D15S1"),             # "stencil" alone means stencil~1
    ("depth", "D32"),                 # "depth" alone means depth>=12: most bits
    ("depth~16", "D16"),
    ("depth=16", "D16"),
    ("depth>=16 stencil~1", "D24X4S4"),
    ("rgb double", "NONE"),           # no depth or stencil asked: none given
])
def test_display_string_picks_format(string, ds):
    ctx = make_window(string=string)
    assert ctx.fb.ds_format.name == ds
    assert glutGet(GLUT_WINDOW_STENCIL_SIZE) == ctx.fb.stencil_bits
    assert glutGet(GLUT_WINDOW_DEPTH_SIZE) == ctx.fb.depth_bits


@pytest.mark.parametrize("string, expect", [
    ("rgb", dict(alpha=0, double=0, accum=0, accum_alpha=0)),
    ("rgba", dict(alpha=8)),
    ("rgb alpha", dict(alpha=8)),
    ("double", dict(double=1)),
    ("single", dict(double=0)),
    ("acc", dict(accum=16, accum_alpha=0)),
    ("acca alpha", dict(accum=16, accum_alpha=16)),
    ("accum", dict(accum=16)),        # not a GLUT 3.7 word; accepted as "acc"
    ("samples", dict(double=0)),      # samples<=4 is met by no multisampling
])
def test_display_string_other_planes(string, expect):
    ctx = make_window(string=string)
    got = planes()
    assert {k: got[k] for k in expect} == expect
    assert ctx.fb.alpha_bits == got["alpha"] and len(ctx.fb.colors) == 1 + got["double"]


@pytest.mark.parametrize("string", ["stencil=2", "samples>=2", "index", "stereo", "auxbufs",
                                    "depth>32", "red>=9"])
def test_display_string_nothing_satisfies_is_a_fatal_error(string):
    glutInit(["prog"])
    glutInitDisplayString(string)
    assert glutGet(GLUT_DISPLAY_MODE_POSSIBLE) == 0
    with pytest.raises(RuntimeError, match="visual with necessary capabilities not found"):
        glutCreateWindow("none")


def test_unknown_display_string_word_warns_and_is_ignored(capsys):
    ctx = make_window(string="stencil>=8 frobnicate")
    assert ctx.fb.ds_format.name == "S8"
    err = capsys.readouterr().err
    assert "GLUT: Warning in test_display_mode: Unrecognized display string word: frobnicate" in err


def test_display_string_overrides_mode_until_cleared():
    glutInitDisplayMode(GLUT_RGB | GLUT_DEPTH)
    glutInitDisplayString("stencil>=8")
    glutCreateWindow("a")
    assert glut._state.current.ctx.fb.ds_format.name == "S8"
    glutInitDisplayString(None)
    glutCreateWindow("b")
    assert glut._state.current.ctx.fb.ds_format.name == "D24X8"


def test_match_breaks_ties_by_list_order_and_num_counts_acceptable_visuals():
    # All visuals with 8 stencil bits and no depth, single buffered, no alpha, no
    # accumulation: S8 first in the list; "num=2" skips to the second acceptable one.
    criteria, _ = glut._parse_mode_string("stencil=8")
    first = glut.find_match(glut.VISUALS, criteria)
    assert first.ds_format.name == "S8" and first.accum == 0 and first.double == 0
    criteria, _ = glut._parse_mode_string("stencil=8 num=2")
    second = glut.find_match(glut.VISUALS, criteria)
    assert second is not None and second != first
    assert second.ds_format.stencil_bits == 8


def test_window_ids_and_current_window():
    glutInitDisplayMode(GLUT_RGB)
    assert glutCreateWindow("one") == 1
    assert glutCreateWindow(b"two") == 2  # bytes titles as PyOpenGL accepts
    assert glutGetWindow() == 2
    glutSetWindow(1)
    assert glutGetWindow() == 1
    glutDestroyWindow(1)
    assert glutGetWindow() == 0
    assert glutCreateWindow("three") == 1  # GLUT reuses the free slot
