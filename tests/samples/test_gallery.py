"""samples/gallery.py: a fresh run reproduces the committed pictures of docs/gallery/ pixel
for pixel (so they show what the samples draw today), and README.md's gallery table is the
one the entries give."""
import importlib.util
import pathlib

import numpy as np
import pytest
from PIL import Image

from samplehelp import SAMPLES

REPO = SAMPLES.parent
COMMITTED = REPO / "docs" / "gallery"


@pytest.fixture(scope="module")
def gallery():
    spec = importlib.util.spec_from_file_location("gallery_under_test", SAMPLES / "gallery.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def pixels(path):
    return np.asarray(Image.open(path).convert("RGB"))


def test_fresh_run_reproduces_the_committed_pictures(gallery, tmp_path):
    written = gallery.build(tmp_path / "gallery")
    names = sorted(p.name for p in written)
    assert names == sorted(p.name for p in COMMITTED.glob("*.png")), \
        "docs/gallery/ is not what samples/gallery.py writes: run it and commit the pictures"
    differ = [name for name in names
              if pixels(tmp_path / "gallery" / name).shape != pixels(COMMITTED / name).shape
              or (pixels(tmp_path / "gallery" / name) != pixels(COMMITTED / name)).any()]
    assert not differ, f"run samples/gallery.py and commit docs/gallery/: {differ}"
    # Each comparison's bad variant shows something else than its good view, and each
    # view has the gallery's size.
    for entry in gallery.ENTRIES:
        for c in entry.comparisons:
            good = pixels(tmp_path / "gallery" / f"{entry.sample}_{c.name}_good.png")
            assert good.shape == (gallery.SIZE, gallery.SIZE, 3), (entry.sample, c.name)
            if c.bad is not None:
                bad = pixels(tmp_path / "gallery" / f"{entry.sample}_{c.name}_bad.png")
                assert (good != bad).any(axis=-1).sum() > 50, (entry.sample, c.name)


def test_every_entry_names_a_sample(gallery):
    samples = [e.sample for e in gallery.ENTRIES]
    assert len(samples) == len(set(samples))
    for name in samples:
        assert (SAMPLES / f"{name}.py").is_file(), name


def test_readme_shows_the_gallery_table(gallery):
    readme = (REPO / "README.md").read_text()
    assert gallery.readme_table() in readme, \
        "README.md's gallery table is not `python samples/gallery.py --table`"
