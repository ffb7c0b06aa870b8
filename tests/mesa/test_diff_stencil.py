"""Stencil test and stencil ops against Mesa llvmpipe, and against the spec's own arithmetic.

Each scene is a grid of 4x4-pixel cells. Columns are preset stored stencil values (by
scissored clears) in three groups: depth test passes, depth test fails, depth test off.
Rows set one glStencilFunc / glStencilOp / glStencilMask state and draw one quad per
group. Besides matching Mesa, the buffers must match a plain Python model of the GL 1.5
rules (section 4.1.5), so a Mesa bug would show up as a failure against the model.
"""
import numpy as np
import pytest

from diffutil import compare, ortho_window

GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS = range(0x0200, 0x0208)
GL_ZERO, GL_KEEP, GL_REPLACE, GL_INCR, GL_DECR, GL_INVERT, GL_INCR_WRAP, GL_DECR_WRAP = (
    0, 0x1E00, 0x1E01, 0x1E02, 0x1E03, 0x150A, 0x8507, 0x8508)
FUNCS = [GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS]
OPS = [GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR, GL_DECR, GL_INVERT, GL_INCR_WRAP, GL_DECR_WRAP]
FUNC_NAMES = dict(zip(FUNCS, "NEVER LESS EQUAL LEQUAL GREATER NOTEQUAL GEQUAL ALWAYS".split()))
OP_NAMES = dict(zip(OPS, "KEEP ZERO REPLACE INCR DECR INVERT INCR_WRAP DECR_WRAP".split()))

CELL = 4
BITS = 8
SMAX = (1 << BITS) - 1
CLEAR_DEPTH = 0.5
Z_NEAR_QUAD = 0.5     # window depth 0.25: passes GL_LESS against 0.5
Z_FAR_QUAD = -0.5     # window depth 0.75: fails


# ---- the spec's rules, written once -------------------------------------------------
def spec_compare(func, ref, stored, mask):
    """Stencil test: (ref & mask) FUNC (stored & mask), ref on the left (GL 1.5 4.1.5)."""
    a, b = ref & mask, stored & mask
    return {GL_NEVER: False, GL_LESS: a < b, GL_EQUAL: a == b, GL_LEQUAL: a <= b,
            GL_GREATER: a > b, GL_NOTEQUAL: a != b, GL_GEQUAL: a >= b, GL_ALWAYS: True}[func]


def spec_op(op, stored, ref):
    """The value an op computes (before the write mask); INCR/DECR saturate, WRAP ops wrap."""
    return {GL_KEEP: stored, GL_ZERO: 0, GL_REPLACE: ref, GL_INCR: min(stored + 1, SMAX),
            GL_DECR: max(stored - 1, 0), GL_INVERT: ~stored & SMAX,
            GL_INCR_WRAP: (stored + 1) & SMAX, GL_DECR_WRAP: (stored - 1) & SMAX}[op]


def spec_clamp_ref(ref):
    """glStencilFunc: ref is clamped to [0, 2^s - 1] (a negative ref becomes 0)."""
    return min(max(ref, 0), SMAX)


def spec_fragment(func, ref, vmask, wmask, ops, stored, depth_test, depth_pass):
    """(new stored stencil, colour written?) for one fragment."""
    ref = spec_clamp_ref(ref)
    vmask &= 0xFFFFFFFF
    wmask &= SMAX
    sfail, zfail, zpass = ops
    if not spec_compare(func, ref, stored, vmask):
        op, alive = sfail, False
    elif depth_test and not depth_pass:
        op, alive = zfail, False
    else:
        op, alive = zpass, True
    new = spec_op(op, stored, ref)
    return (stored & ~wmask) | (new & wmask), alive


# ---- the grid scene -------------------------------------------------------------------
GROUPS = [(True, True), (True, False), (False, False)]   # (depth test on, depth passes)


def row_color(i):
    return (40 + (i * 53) % 200, 30 + (i * 97) % 220, 20 + (i * 31) % 230)


def grid_scene(rows, stored_values):
    """rows: list of (func, ref, vmask, wmask, (sfail, zfail, zpass)); returns (scene, w, h)."""
    n = len(stored_values)
    w, h = CELL * n * len(GROUPS), CELL * len(rows)

    def scene(gl):
        ortho_window(gl, w, h)
        gl.glClearColor(0, 0, 0, 0)
        gl.glClearDepth(CLEAR_DEPTH)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_SCISSOR_TEST)
        for g in range(len(GROUPS)):
            for j, v in enumerate(stored_values):
                gl.glScissor((g * n + j) * CELL, 0, CELL, h)
                gl.glClearStencil(v)
                gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
        gl.glDisable(gl.GL_SCISSOR_TEST)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glDepthFunc(gl.GL_LESS)
        for i, (func, ref, vmask, wmask, ops) in enumerate(rows):
            gl.glStencilFunc(func, ref, vmask)
            gl.glStencilOp(*ops)
            gl.glStencilMask(wmask)
            gl.glColor3ub(*row_color(i))
            for g, (depth_test, depth_pass) in enumerate(GROUPS):
                if depth_test:
                    gl.glEnable(gl.GL_DEPTH_TEST)
                else:
                    gl.glDisable(gl.GL_DEPTH_TEST)
                z = Z_NEAR_QUAD if depth_pass else Z_FAR_QUAD
                x0, x1, y0, y1 = g * n * CELL, (g + 1) * n * CELL, i * CELL, (i + 1) * CELL
                gl.glBegin(gl.GL_QUADS)
                gl.glVertex3f(x0, y0, z)
                gl.glVertex3f(x1, y0, z)
                gl.glVertex3f(x1, y1, z)
                gl.glVertex3f(x0, y1, z)
                gl.glEnd()
        gl.glStencilMask(0xFF)   # leave state tidy (reads are not masked anyway)

    return scene, w, h


def expected_grid(rows, stored_values):
    n = len(stored_values)
    w, h = CELL * n * len(GROUPS), CELL * len(rows)
    st = np.zeros((h, w), np.uint32)
    col = np.zeros((h, w, 4), np.uint8)
    for i, (func, ref, vmask, wmask, ops) in enumerate(rows):
        for g, (depth_test, depth_pass) in enumerate(GROUPS):
            for j, v in enumerate(stored_values):
                new, alive = spec_fragment(func, ref, vmask, wmask, ops, v, depth_test, depth_pass)
                ys, xs = slice(i * CELL, (i + 1) * CELL), slice((g * n + j) * CELL, (g * n + j + 1) * CELL)
                st[ys, xs] = new
                if alive:
                    col[ys, xs, :3] = row_color(i)
                    col[ys, xs, 3] = 255
    return st, col


def check_grid(rows, stored_values):
    scene, w, h = grid_scene(rows, stored_values)
    st, col = expected_grid(rows, stored_values)
    # GL_NEVER draws no colour at all: then only the stencil plane must be non-trivial.
    has_colour = bool(col.any())
    mesa, ours = compare(scene, width=w, height=h, stencil_levels=3, color_levels=2 if has_colour else 1)
    for name, buf in (("mesa", mesa), ("glemu", ours)):
        if buf is None:
            continue
        bad = np.argwhere(buf.stencil != st)
        if len(bad):
            y, x = bad[0]
            i, k = y // CELL, x // CELL
            func, ref, vmask, wmask, ops = rows[i]
            raise AssertionError(
                f"{name} stencil differs from the spec model at {len(bad)} pixels; first: row {i} "
                f"func {FUNC_NAMES[func]} ref {ref} vmask {vmask:#x} wmask {wmask:#x} ops "
                f"{[OP_NAMES[o] for o in ops]}, group {GROUPS[k // len(stored_values)]}, stored "
                f"{stored_values[k % len(stored_values)]}: got {buf.stencil[y, x]}, spec {st[y, x]}")
        bad = np.argwhere((buf.color != col).any(axis=2))
        assert len(bad) == 0, f"{name} colour differs from the spec model at {len(bad)} pixels, first {bad[0]}"


def op_triples():
    """Each op in each of the sfail, zfail, zpass places, next to two different ops."""
    return [(OPS[i], OPS[(i + 3) % 8], OPS[(i + 5) % 8]) for i in range(8)]


STORED = [0, 1, 0x54, 0x55, 0x56, 0xFE, 0xFF]


@pytest.mark.parametrize("func", FUNCS, ids=[FUNC_NAMES[f] for f in FUNCS])
def test_stencil_funcs_by_ops(func):
    """Every func with every op in every outcome place, refs below, at and above the stored values."""
    rows = [(func, ref, 0xFF, 0xFF, ops) for ops in op_triples() for ref in (0, 0x55, 0xFF)]
    check_grid(rows, STORED)


MASK_STORED = [0x00, 0x0F, 0x10, 0x5A, 0xA5, 0xF0, 0xFF]
MASKS = [  # (value mask, write mask)
    (0x0F, 0xFF), (0xF0, 0x0F), (0x01, 0xAA), (0x00, 0xFF), (-1, 0x3C), (0xFFFFFFFF, 0x81),
    (0x3C, 0x00), (0x100, 0xF0), (0x1FF, 0x7F),
]


def test_stencil_value_and_write_masks():
    rows = []
    for k, (vmask, wmask) in enumerate(MASKS):
        for j, func in enumerate(FUNCS):
            ops = op_triples()[(k + j) % 8]
            ref = (0x1F, 0xA5, 0x5A, 0xF0)[(k + 2 * j) % 4]
            rows.append((func, ref, vmask, wmask, ops))
    check_grid(rows, MASK_STORED)


def test_stencil_ref_clamping():
    """ref outside [0, 255] is clamped for both the test and REPLACE; -1 (a C port's ~0) becomes 0."""
    rows = []
    for ref in (-1, -5, 256, 300, 0x10000, 255, 0):
        for func in (GL_EQUAL, GL_LESS, GL_GEQUAL, GL_NOTEQUAL):
            rows.append((func, ref, 0xFF, 0xFF, (GL_INVERT, GL_INCR, GL_REPLACE)))
        rows.append((GL_ALWAYS, ref, 0xFF, 0x0F, (GL_KEEP, GL_KEEP, GL_REPLACE)))
    check_grid(rows, [0, 1, 0x7F, 0xFE, 0xFF])


def test_stencil_repeated_ops_saturate_and_wrap():
    """Several passes of the same op over the same pixels: INCR stops at 255, INCR_WRAP wraps."""
    w, h = 64, 48

    def scene(gl):
        ortho_window(gl, w, h)
        gl.glClearStencil(0xFD)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
        gl.glEnable(gl.GL_SCISSOR_TEST)
        gl.glScissor(0, 24, 64, 24)
        gl.glClearStencil(2)
        gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
        gl.glDisable(gl.GL_SCISSOR_TEST)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilFunc(gl.GL_ALWAYS, 0, 0xFF)
        for k, op in enumerate([gl.GL_INCR, gl.GL_INCR_WRAP, gl.GL_DECR, gl.GL_DECR_WRAP]):
            gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, op)
            for rep in range(5):
                gl.glColor3ub(50 * k + 10 * rep, 200 - 30 * k, 10 * rep)
                gl.glRecti(16 * k, 0, 16 * k + 16, 48)
    mesa, ours = compare(scene, width=w, height=h, stencil_levels=6)
    # spec: 0xFD +5 INCR -> 255, INCR_WRAP -> 2, 2 -5 DECR -> 0, DECR_WRAP -> 253
    assert mesa.stencil[0, 0] == 255 and mesa.stencil[0, 16] == 2
    assert mesa.stencil[47, 32] == 0 and mesa.stencil[47, 48] == 253


def test_stencil_disabled_and_missing_buffer():
    """Stencil test off: ops are not applied. No stencil buffer: the test always passes."""
    def scene(gl):
        ortho_window(gl, 64, 48)
        gl.glClearStencil(9)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glStencilFunc(gl.GL_NEVER, 3, 0xFF)
        gl.glStencilOp(gl.GL_REPLACE, gl.GL_REPLACE, gl.GL_REPLACE)
        gl.glColor3f(1, 0.5, 0)
        gl.glRecti(0, 0, 32, 48)          # stencil test disabled: drawn, stencil untouched
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glColor3f(0, 0.5, 1)
        gl.glRecti(32, 0, 64, 24)         # NEVER: not drawn (with a stencil buffer), sfail REPLACE
    mesa, _ = compare(scene, stencil_levels=2)
    assert mesa.stencil[0, 0] == 9 and mesa.stencil[0, 40] == 3
    assert tuple(mesa.color[0, 40]) == (0, 0, 0, 0)
    mesa, _ = compare(scene, stencil_bits=0, color_levels=3)
    assert tuple(mesa.color[0, 40]) != (0, 0, 0, 0)
