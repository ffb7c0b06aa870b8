"""The shipped glyph tables (glemu/glut/fontdata/*.npz): declared as package data, and what
tools/extract_glut_fonts.py reads out of the installed freeglut today (skipped where no
libglut is installed)."""
import ctypes.util
import fnmatch
import importlib.util
import pathlib
import tomllib

import numpy as np
import pytest

from glemu.glut import fonts

ROOT = pathlib.Path(__file__).resolve().parents[2]
FONTS = [f for f in vars(fonts).values() if isinstance(f, fonts._Font)]


def test_every_font_has_its_table_and_it_is_package_data():
    data = fonts._DATA
    files = sorted(p.name for p in data.glob("*.npz"))
    assert files == sorted(f"{f.kind}_{f.name.lower()}.npz" for f in FONTS) and len(files) == 9
    globs = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]["package-data"]["glemu.glut"]
    assert all(any(fnmatch.fnmatch(f"fontdata/{n}", g) for g in globs) for n in files)


def test_tables_are_consistent():
    for f in FONTS:
        d = f.data
        if f.kind == "bitmap":
            rows = d["height"] * ((d["advance"] + 7) // 8)
            assert (np.diff(d["offset"]) == np.where(d["present"], rows, 0)).all(), f
            assert d["offset"][-1] == len(d["bits"])
        else:
            assert d["char_strips"][-1] == len(d["strip_vertices"]) - 1
            assert d["strip_vertices"][-1] == len(d["vertices"])
            assert (np.diff(d["strip_vertices"]) >= 2).all()   # every strip is a line


@pytest.mark.skipif(not ctypes.util.find_library("glut"), reason="no libglut installed to extract from")
def test_tables_are_what_the_generator_extracts_from_libglut():
    spec = importlib.util.spec_from_file_location("extract_glut_fonts", ROOT / "tools" / "extract_glut_fonts.py")
    tool = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(tool)
    lib = ctypes.CDLL(ctypes.util.find_library("glut"))
    for name, symbol in tool.BITMAP_FONTS.items():
        fresh, shipped = tool.bitmap_font(lib, name, symbol), fonts.BitmapFont(name).data
        assert all(np.array_equal(fresh[k], shipped[k]) for k in fresh), name
    for name, symbol in tool.STROKE_FONTS.items():
        fresh, shipped = tool.stroke_font(lib, symbol), fonts.StrokeFont(name).data
        assert all(np.array_equal(fresh[k], shipped[k]) for k in fresh), name
