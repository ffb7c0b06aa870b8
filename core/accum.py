"""The accumulation buffer's operations, on whole rectangles (numpy; no per-pixel Python).

The plane holds signed 16-bit fixed-point values in [-1, 1], kept as float32 multiples of
1/32767: each operation's result is truncated to that grid, as Mesa's 16-bit
accumulation buffer stores it (measured: LOAD 0.5 of 0.2 returns 25, not 26). Results
beyond [-1, 1] are undefined in the spec; we clamp them (Mesa wraps around). Colour
planes are read and written as unsigned 8-bit values mapped to [0, 1].
"""
import numpy as np

ACCUM, LOAD, RETURN, MULT, ADD = range(5)
SCALE = np.float32(32767.0)


def _region(fb, rect):
    x0, y0, x1, y1 = rect
    x0, y0 = max(int(x0), 0), max(int(y0), 0)
    x1, y1 = min(int(x1), fb.width), min(int(y1), fb.height)
    return (slice(y0, y1), slice(x0, x1)) if x0 < x1 and y0 < y1 else None


def accumulate(fb, op, value, rect, read_color, draw_color, color_write):
    """Apply one accumulation op inside rect = (x0, y0, x1, y1).

    read_color: the colour plane ACCUM and LOAD read; draw_color: the plane RETURN writes,
    through color_write (WRITE_* bits); destination alpha is read as 1 without alpha bits.
    """
    region = _region(fb, rect)
    if region is None:
        return
    acc = fb.accum[region]
    value = np.float32(value)
    if op in (ACCUM, LOAD):
        src = read_color[region].astype(np.float32) / np.float32(255.0)
        if op == ACCUM:
            acc += value * src
        else:
            acc[...] = value * src
    elif op == MULT:
        acc *= value
    elif op == ADD:
        acc += value
    elif op == RETURN:
        out = np.rint(np.clip(acc * value, 0.0, 1.0) * np.float32(255.0)).astype(np.uint8)
        dst = draw_color[region]
        for c in range(4):
            if color_write & (1 << c) and not (c == 3 and fb.alpha_bits == 0):
                dst[..., c] = out[..., c]
        return
    np.clip(acc, -1.0, 1.0, out=acc)
    acc[...] = np.trunc(acc * SCALE) / SCALE


def clear_accum(fb, rect, rgba):
    region = _region(fb, rect)
    if region is not None and fb.accum is not None:
        fb.accum[region] = np.trunc(np.clip(np.asarray(rgba, np.float32), -1.0, 1.0) * SCALE) / SCALE
