"""core/planes.py: pictures of the stencil and depth planes."""
import numpy as np
import pytest

from core.planes import (CLEARED_DEPTH_COLOR, PALETTE, depth_picture, parse_planes, stencil_color,
                         stencil_picture)


def same_partition(a, b):
    """True when a and b split the pixels into the same groups (equal in a <=> equal in b)."""
    pairs = np.unique(np.stack([a.reshape(-1), b.reshape(-1)]), axis=1).shape[1]
    return pairs == len(np.unique(a)) == len(np.unique(b))


def test_every_value_has_its_own_colour_and_zero_is_black():
    colours = {tuple(c) for c in PALETTE}
    assert len(colours) == 256
    assert tuple(PALETTE[0]) == (0, 0, 0)
    assert stencil_color(70000) != (0, 0, 0)


def test_the_colours_partition_the_plane_as_the_values_do():
    rng = np.random.default_rng(5)
    s = rng.integers(0, 256, (40, 50))
    rgb, legend = stencil_picture(s)
    # Two pixels share a colour exactly when they share a value.
    codes = rgb[..., 0].astype(np.int64) << 16 | rgb[..., 1].astype(np.int64) << 8 | rgb[..., 2]
    assert same_partition(codes, s)
    assert sum(n for _, _, n in legend) == s.size
    assert all(np.count_nonzero(s == v) == n for v, _, n in legend)


def test_depth_is_grey_near_bright_and_cleared_pixels_stand_apart():
    d = np.array([[0, 0xFFFFFF // 2, 0xFFFFFF]])
    rgb = depth_picture(d, 0xFFFFFF, cleared=0xFFFFFF)
    assert tuple(rgb[0, 0]) == (255, 255, 255)
    assert rgb[0, 1, 0] == rgb[0, 1, 1] == rgb[0, 1, 2] and 120 < rgb[0, 1, 0] < 135
    assert tuple(rgb[0, 2]) == CLEARED_DEPTH_COLOR


def test_plane_names():
    assert parse_planes("stencil, depth") == ("stencil", "depth")
    assert parse_planes(None) == ()
    with pytest.raises(ValueError):
        parse_planes("stencil,colour")
