"""Which diagonal splits a GL_QUADS quad, as Mesa's llvmpipe chooses it.

The spec leaves the split to the implementation; Mesa's choice shows in every smooth or
lit quad whose vertex colours differ. Measured on Mesa 22 (llvmpipe): a draw whose
vertices all lie inside the view volume reaches the rasterizer as quads, split along
0-2, (v0 v1 v2)(v0 v2 v3); a draw with any vertex outside goes through the draw module's
clipping pipeline, which splits every quad of that draw along 1-3, (v0 v1 v3)(v1 v2 v3).
A draw is a run of consecutive glBegin(GL_QUADS)..glEnd pairs with no state change
between them (Mesa merges those into one), or one glDrawArrays/glDrawElements. Quads
compiled into a display list are always split along 1-3 (Mesa converts them to
triangles when it compiles the list).
decompose() (immediate.py) splits along 0-2; flush() calls resplit() to turn the quads
of clipped draws to 1-3. Provoking vertex (v3) and facing are the same either way.
"""
import numpy as np


def resplit(batches, field, offsets, idx, clip):
    """idx with the quads of draws that reach outside the view volume split along 1-3.

    batches[k][field]: None, or the (first triangle, end triangle, first vertex, end
    vertex, always) of each GL_QUADS primitive in batch k, batch-local, always: split along
    1-3 whether clipped or not; offsets[k]: batch k's first vertex in clip."""
    draws = []          # [tri0, tri1, v0, v1, mvp, always] flush-global, merged when adjacent
    tri_base = 0
    for k, b in enumerate(batches):
        for t0, t1, v0, v1, always in b[field] or ():
            g = [tri_base + t0, tri_base + t1, offsets[k] + v0, offsets[k] + v1, b[4], always]
            d = draws[-1] if draws else None
            if d is not None and d[1] == g[0] and d[3] == g[2] and d[4] is g[4] and not (always or d[5]):
                d[1], d[3] = g[1], g[3]
            else:
                draws.append(g)
        tri_base += len(b[6])
    if not draws:
        return idx
    out = None
    for t0, t1, v0, v1, _, always in draws:
        c = clip[v0:v1]
        if not always and not (np.abs(c[:, :3]) > c[:, 3:4]).any():
            continue
        if out is None:
            out = np.array(idx, copy=True)
        pair = out[t0:t1].reshape(-1, 6)       # (a b c)(a c d) per quad
        a, b_, c_, d = pair[:, 0].copy(), pair[:, 1].copy(), pair[:, 2].copy(), pair[:, 5].copy()
        pair[:, 0], pair[:, 1], pair[:, 2] = a, b_, d
        pair[:, 3], pair[:, 4], pair[:, 5] = b_, c_, d
        out[t0:t1] = pair.reshape(-1, 3)
    return idx if out is None else out
