"""samples/d3d_reflect_shadow.py (the DX6 twin of dinoshade): its own code run headless,
and the seed's promises checked on the buffers read back with Lock: the reflection only
inside the floor's stencil region, and every shadow pixel blended exactly once (50% of the
floor's colour there, never 25%); the bad variants (stencil off) show the artifacts."""
import re

import numpy as np
from PIL import Image

from d3demu import (D3DCMP_LESS, D3DCULL_CW, D3DCULL_NONE, D3DMATRIX, D3DRENDERSTATE_CULLMODE,
                    D3DRENDERSTATE_ZFUNC, D3DTRANSFORMSTATE_WORLD,
                    DDSCAPS2, DDSCAPS_ZBUFFER, DDPF_STENCILBUFFER, DD_OK, present)
from d3dsamplehelp import (fresh_present, frame, inside_convex, load, matrix_array, run_frame,  # noqa: F401
                           run_program, screen_positions, start)

NAME = "d3d_reflect_shadow"
SIZE = 150


def run(**settings):
    app, rgb, stencil, _ = run_frame(NAME, SIZE, SIZE, **settings)
    return app, rgb, stencil


def changed(a, b):
    return (a != b).any(axis=-1)


def blended(after, before, alpha, tol=1):
    """Per pixel: is `after` = (1 - alpha) * before (alpha black over it), within tol steps?"""
    return (np.abs(after - (1 - alpha) * before) <= tol).all(axis=-1)


def test_program_writes_its_png(tmp_path):
    stdout, stderr = run_program(NAME, tmp_path)
    assert stdout == ""
    png = np.asarray(Image.open(tmp_path / "out" / f"{NAME}.png"))
    assert png.shape == (300, 300, 3)
    frames, wrote = stderr.strip().split("\n")
    assert wrote == f"d3demu: wrote out/{NAME}.png"
    assert re.fullmatch(rf"{NAME}: 1 frame, [0-9.]+ ms per frame \(min [0-9.]+, max [0-9.]+\)", frames)


def test_main_presents_the_render_target(tmp_path):
    app = load(NAME)
    present.configure_headless(output=str(tmp_path / "f.png"), frames=1)
    assert app.main([NAME, "-geometry", f"{SIZE}x{SIZE}"]) == 0
    assert present.done()
    (picture,) = present.captured()
    png = np.asarray(Image.open(tmp_path / "f.png"))
    assert png.shape == (SIZE, SIZE, 3) and (png == picture[..., :3]).all()
    # The picture is the whole frame: floor, table, shadow, reflection all in it.
    assert len(np.unique(png.reshape(-1, 3), axis=0)) > 10


def test_setup_is_the_seeds():
    """A device whose caps have the stencil ops, a Z format from EnumZBufferFormats with at
    least 2 stencil bits, attached to the render target."""
    app, _, _ = run()
    pf = app.g_ddpfZBuffer
    assert pf.dwFlags & DDPF_STENCILBUFFER and pf.dwStencilBitDepth >= 2
    caps = DDSCAPS2()
    caps.dwCaps = DDSCAPS_ZBUFFER
    hr, z = app.g_pddsBackBuffer.GetAttachedSurface(caps)
    assert hr == DD_OK and z is app.g_pddsZBuffer
    hr, target = app.g_pd3dDevice.GetRenderTarget()
    assert hr == DD_OK and target is app.g_pddsBackBuffer


def test_floor_stencil_is_the_floor_polygon():
    """The stencil pass marks exactly the floor's projection: checked against the floor's
    corners projected here with the sample's own view and projection matrices."""
    app, _, stencil = run(g_bRenderShadow=0)
    corners, w = screen_positions(app, app.floorVertices)
    assert (w > 0).all()
    inside, robust = inside_convex(corners, SIZE, SIZE, margin=0.01)
    assert set(np.unique(stencil)) == {0, 1}
    assert ((stencil == 1) == inside)[robust].all()
    assert 2000 < inside.sum() < SIZE * SIZE * 3 // 4


def test_reflection_stays_inside_the_floor():
    # Shadows off, so that only the reflection's stencil pass writes stencil.
    _, plain, _ = run(g_bRenderShadow=0, g_bRenderReflection=0)
    _, refl, stencil = run(g_bRenderShadow=0)
    _, loose, _ = run(g_bRenderShadow=0, g_bStencilReflection=0)
    floor = stencil == 1
    seen = changed(refl, plain)
    assert seen.sum() > 300              # the reflection shows ...
    assert not (seen & ~floor).any()     # ... only on the floor
    # The seed's "bad" version: without the stencil the reflection falls off the floor ...
    leak = changed(loose, plain) & ~floor
    assert leak.sum() > 300
    # ... while on the floor the picture is the same (depth test and the blended floor top).
    assert (loose[floor] == refl[floor]).all()


def test_shadow_is_blended_once():
    _, base, _ = run(g_bRenderShadow=0)
    _, good, stencil = run()
    _, bad, _ = run(g_bStencilShadow=0)
    shadow = changed(good, base)
    assert shadow.sum() > 300
    # 50% black, blended exactly once everywhere: uniform darkening, no darker spots.
    assert blended(good[shadow], base[shadow], 0.5).all()
    # The floor's top set 3; the shadow pass (LESS 2, REPLACE) set 2 wherever a shadow
    # fragment reached, drawing only where the stencil was 3 before.
    assert set(np.unique(stencil)) <= {0, 1, 2, 3}
    assert (stencil[shadow] == 2).all()
    assert (stencil == 3).sum() > 2000
    # Without the stencil the same pixels are darkened, but where the projected table's
    # parts overlap (legs over top) some are darkened twice (25%) or more: the seed's
    # "dark spots on the planar shadow".
    spots = changed(bad, base)
    assert (spots == shadow).all()
    once = blended(bad, base, 0.5)
    twice = blended(bad, base, 0.75)
    assert (once | twice | ~blended(bad, base, 0.0))[spots].all()
    assert (twice & spots & ~once).sum() > 50
    assert (bad[shadow & ~once] < good[shadow & ~once]).all()


def test_shadow_only_on_the_floor_top():
    """With stenciling, no shadow pixel lies outside the floor's top (stencil 0 or 1)."""
    _, base, _ = run(g_bRenderShadow=0)
    _, good, stencil = run()
    shadow = changed(good, base)
    assert not (shadow & (stencil < 2)).any()


def test_mirrored_pass_keeps_the_faces_a_mirror_shows():
    """The mirror (a world matrix scaled by -1 in y) turns the winding round, so the
    mirrored pass culls with CW: it must keep the reflected table's outer faces, which for
    closed boxes under the depth test is the picture drawn with no culling at all. Drawn
    with the default CCW it would show the boxes' insides."""
    app = start(load(NAME, g_bRenderShadow=0, g_bStencilReflection=0), SIZE, SIZE)
    culled, _, _ = frame(app)
    dev = app.g_pd3dDevice
    draw = dev.DrawPrimitive

    def draw_mirrored_without_culling(ptype, fvf, vertices, count, flags):
        world = D3DMATRIX()
        assert dev.GetTransform(D3DTRANSFORMSTATE_WORLD, world) == DD_OK
        if np.linalg.det(matrix_array(world)[:3, :3]) > 0:
            return draw(ptype, fvf, vertices, count, flags)
        _, cull = dev.GetRenderState(D3DRENDERSTATE_CULLMODE)
        mirrored_cull.append(cull)
        dev.SetRenderState(D3DRENDERSTATE_CULLMODE, D3DCULL_NONE)
        hr = draw(ptype, fvf, vertices, count, flags)
        dev.SetRenderState(D3DRENDERSTATE_CULLMODE, cull)
        return hr

    mirrored_cull = []
    dev.DrawPrimitive = draw_mirrored_without_culling
    unculled, _, _ = frame(app)
    assert mirrored_cull == [D3DCULL_CW]
    assert changed(culled, unculled).sum() <= 5


def test_zbias_lifts_the_shadow_off_the_floor():
    """The seed's "Note Quite So Easy (2)": the projected shadow lies in the floor's plane
    and fights with it. Under Direct3D's default ZFUNC (LESSEQUAL, the sample's) equal
    depths pass, and on d3demu the two triangles' depths are equal at every pixel; under
    the LESS of dinoshade's GL (set here on the sample's device) they fail, and only the
    ZBIAS, pulling the shadow towards the eye, lets it show."""
    def with_less(**settings):
        app = start(load(NAME, **settings), SIZE, SIZE)
        assert app.g_pd3dDevice.SetRenderState(D3DRENDERSTATE_ZFUNC, D3DCMP_LESS) == DD_OK
        rgb, _, _ = frame(app)
        return rgb

    _, base, _ = run(g_bRenderShadow=0)
    _, good, _ = run()
    shadow = changed(good, base)
    assert shadow.sum() > 1000
    _, equal_ok, _ = run(g_bOffsetShadow=0)
    assert (changed(equal_ok, base) == shadow).all()
    assert (changed(with_less(), base) == shadow).all()
    lost = shadow & ~changed(with_less(g_bOffsetShadow=0), base)
    assert lost.sum() > 0.9 * shadow.sum()
