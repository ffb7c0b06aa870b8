"""gallery.py: every sample's telling views, the stencil technique on and (where the seed
compares them) off, side by side, written to docs/gallery/.

Each sample runs as a program, in this process, through the headless GLUT (GL samples)
or d3demu's headless presentation (DX6 samples), scripted with the events and command
line its docstring gives (GLEMU_KEYS tokens, see docs/glut.md), with the stencil plane
written beside each frame (GLEMU_PLANES, core/planes.py: each value its own colour, 0
black). The gallery keeps the last frame of each run. Every GL run starts with the event
`reshape:SxS`, so samples with a fixed window size draw their telling frame at the
gallery's size; DX6 samples get `-geometry SxS`.

For each comparison of an entry it writes
  <sample>_<name>_good.png     the technique as the program draws it
  <sample>_<name>_bad.png      the bad variant (stencil or offset switched off), if any
  <sample>_<name>_stencil.png  the stencil plane of the good view, if asked for
  <sample>_<name>.png          those side by side (good, bad, stencil), for the README

Adding a sample is one Entry in ENTRIES: its file name in samples/, one line on the
technique, one on what the stencil buffer does in it, and its comparisons (the events or
command line that reach each view). tests/samples/test_gallery.py renders the whole
gallery again and compares it pixel for pixel with the committed pictures, so after
changing an entry or a sample run this script and commit docs/gallery/.

Run: python samples/gallery.py [--out DIR] [--size S] [NAME ...]
(NAME: only those samples; default out docs/gallery, size 256).
"""
import argparse
import contextlib
import io
import math
import os
import pathlib
import runpy
import sys
import tempfile
from dataclasses import dataclass, field

import numpy as np
from PIL import Image

from glemu import glut
from d3demu import present

SAMPLES = pathlib.Path(__file__).resolve().parent
OUT = SAMPLES.parent / "docs" / "gallery"
SIZE = 256
GAP = 4                     # pixels between the pictures of a sheet
GAP_COLOUR = (128, 128, 128)


@dataclass(frozen=True)
class Run:
    """How one view is reached: scripted events (GL), command line arguments, and how many
    frames to run (0: GLUT's default, one per event plus the first; DX6: 1)."""
    keys: tuple = ()
    argv: tuple = ()
    frames: int = 0


@dataclass(frozen=True)
class Comparison:
    name: str
    caption: str              # what the pictures show, left to right
    good: Run
    bad: Run = None
    stencil: bool = False     # show the good view's stencil plane too


@dataclass(frozen=True)
class Entry:
    sample: str               # samples/<sample>.py
    technique: str
    stencil: str              # what the stencil buffer does in it
    comparisons: tuple = field(default_factory=tuple)


def keys(text):
    return tuple(text.split())


# dinoshade's menu (values of its C enum): 1 motion, 4 shadows, 7 reflection stenciling,
# 8 shadow stenciling, 9 shadow offset, 13 shadow depth writes (an addition). A left drag
# upwards lowers the eye, downwards raises it; a middle drag turns the light (as in
# tests/samples/test_dinoshade.py; halomagic's mouse is the same).
STOP = keys("menu:1")
LOW_VIEW = keys("mouse:left:down:75:75 motion:75:48 mouse:left:up:75:48")
SIDE_LIGHT = keys("mouse:left:down:75:75 motion:75:115 mouse:left:up:75:115 "
                  "mouse:middle:down:75:75 motion:138:75 mouse:middle:up:138:75")

ENTRIES = (
    Entry("stencil",
          "a stencil mask (SGI's Stencil Test)",
          "the triangle REPLACEs it with 1; the square, drawn where it EQUALs 1, DECRs it where "
          "it passes and INCRs it where it fails, so the last square shows only outside the "
          "triangle",
          (Comparison("mask", "scene; stencil", Run(), stencil=True),)),
    Entry("dinoshade",
          "planar reflection and projected shadow on a textured floor (the seed's "
          "everything at once)",
          "the floor marks 1 so the mirrored dinosaur draws only there; the floor top marks 3 "
          "and each shadow fragment that passes replaces it with 2, so no pixel blends twice",
          (Comparison("reflection",
                      "reflection stenciled to the floor; reflection stenciling off (menu 7): "
                      "the mirrored dinosaur hangs below the floor's edge; stencil",
                      Run(STOP + LOW_VIEW), Run(STOP + LOW_VIEW + keys("menu:7")), stencil=True),
           Comparison("shadow",
                      "texture off (menu 3), shadow without depth writes (13), stenciled: "
                      "blended once; shadow stenciling off (8): dark spots where parts "
                      "overlap; stencil",
                      Run(STOP + SIDE_LIGHT + keys("menu:3 menu:13")),
                      Run(STOP + SIDE_LIGHT + keys("menu:3 menu:13 menu:8")), stencil=True),
           Comparison("offset",
                      "shadow lifted by polygon offset; offset off (menu 9): it loses the depth "
                      "test to the coplanar floor",
                      Run(STOP + SIDE_LIGHT), Run(STOP + SIDE_LIGHT + keys("menu:9"))))),
    Entry("halomagic",
          "a halo around an object (dinoshade with a magic halo)",
          "bit planes (glStencilMask 1, 2, 4): one for the reflection's floor, one where the "
          "object is, so that the enlarged halo draws only around it (NOTEQUAL), one for the "
          "shadow",
          (Comparison("halo", "halo after the space bar; stencil",
                      Run(keys("SPACE"), frames=16), stencil=True),
           Comparison("shadow",
                      "reflection (menu 8) and shadow (7) without depth writes (16), stenciled: "
                      "blended once; shadow stenciling off (11): dark spots; stencil",
                      Run(SIDE_LIGHT + keys("menu:8 menu:16 menu:7")),
                      Run(SIDE_LIGHT + keys("menu:8 menu:16 menu:7 menu:11")), stencil=True))),
    Entry("multimirror",
          "recursive reflections between two facing mirrors",
          "each mirror INCRements the level it is seen at, and the room reflected in it draws "
          "where the stencil EQUALs the next level",
          (Comparison("mirrors",
                      "the room in its mirrors; heads-up view ('h', stencil test off): the "
                      "reflected rooms are drawn everywhere; stencil levels",
                      Run(frames=3), Run(keys("h"), frames=4), stencil=True),)),
    Entry("shadowfun",
          "a shadow volume from the silhouette seen from the light, by parity",
          "the volume's front and back faces INVERT it: pixels left at 1 lie inside the volume "
          "and are drawn again unlit",
          (Comparison("volume",
                      "shadowed; without shadow (menu 7); stencil",
                      Run(keys("menu:16")), Run(keys("menu:16 menu:7")), stencil=True),)),
    Entry("shadowvol",
          "shadow volumes by counting",
          "front faces of the volume INCRement, back faces DECRement: nonzero is in shadow",
          (Comparison("shadows",
                      "shadows (menu 3); the volume shown (menu 2); stencil counts",
                      Run(keys("menu:3")), Run(keys("menu:2")), stencil=True),)),
    Entry("softshadow",
          "soft shadows, hard shadows from jittered lights averaged in the accumulation buffer",
          "the left wall writes 1, and each pass's shadow of the cone projected onto that wall "
          "draws only where it is 1, so it stays on the wall",
          (Comparison("soft", "soft shadows (menu Shadows); no shadows, the program's start",
                      Run(keys("menu:Shadows")), Run()),)),
    Entry("dissolve",
          "a dissolve between three layers through a stencil pattern",
          "it starts at 2; the eraser writes 1 where its alpha is not 0; each pixel shows the "
          "layer its stencil value names",
          (Comparison("erase", "a left drag erases to the room layer; stencil",
                      Run(keys("mouse:left:down:30:128 " + " ".join(
                          f"motion:{30 + 7 * i}:{128 + round(60 * math.sin(i / 4))}"
                          for i in range(1, 29)) + " mouse:left:up:226:168")), stencil=True),)),
    Entry("decal",
          "a coplanar decal",
          "the base writes 1 where it is drawn; the decal, depth test passing always, draws "
          "only there",
          (Comparison("decal", "frame 123, the decal laid in its face's plane ('c', an "
                      "addition: decal.c's floats 0.38 in front); drawn without the stencil "
                      "('s'), depth-tested: the face wins much of it; stencil",
                      Run(keys("c"), frames=123), Run(keys("c s"), frames=123), stencil=True),)),
    Entry("csg",
          "constructive solid geometry of a cone and a sphere",
          "the other solid's front faces INCR it and its back faces DECR it in front of a "
          "surface: an odd count means that surface lies inside the other solid",
          (Comparison("difference", "A sub B (menu 4); A and B (menu 3); stencil of A sub B",
                      Run(keys("menu:4")), Run(keys("menu:3")), stencil=True),)),
    Entry("complexity",
          "depth complexity",
          "every fragment INCRements its pixel; each count is then shown in its colour",
          (Comparison("count", "the lit scene; the depth complexity of all its surfaces (menus "
                      "2, 1); stencil counts",
                      Run(), Run(keys("menu:2 menu:1")), stencil=True),)),
    Entry("reflectdino",
          "planar reflection (GLUT 3.7's reflectdino, which starts unstenciled)",
          "the floor REPLACEs it with 1, and the mirrored dinosaur draws only where it EQUALs 1",
          (Comparison("reflection",
                      "seen from below, stenciling on (menu 3); the program's start, stenciling "
                      "off: the mirrored dinosaur hangs below the floor; stencil",
                      Run(keys("mouse:left:down:64:64 motion:64:24 mouse:left:up:64:24 menu:3")),
                      Run(keys("mouse:left:down:64:64 motion:64:24 mouse:left:up:64:24")),
                      stencil=True),)),
    Entry("dinodraw",
          "depth complexity beside the lit scene (GLUT 3.7's dinodraw)",
          "every fragment of the right half INCRements its pixel; the count's bits are then "
          "copied into the colour planes (bit 0 blue, bit 1 red, bit 2 green)",
          (Comparison("count", "the lit dinosaur and its overdraw count; stencil",
                      Run(), stencil=True),)),
    Entry("robustvol",
          "robust shadow volumes (Everitt and Kilgard 2002): depth-fail counting, capped "
          "volumes, an infinite far plane, two-sided stencil",
          "back faces behind the scene INCR_WRAP it and front faces behind it DECR_WRAP it in "
          "one two-sided pass: nonzero is in shadow, wherever the eye is",
          (Comparison("inside",
                      "eye inside the volume, depth-fail; the seed's depth-pass ('z'): the "
                      "shadow inside out; stencil",
                      Run(), Run(keys("z")), stencil=True),)),
    Entry("multilight",
          "shadow volumes per light, lit passes added (three lights, three boxes)",
          "cleared and counted again for each light, so each additive pass lights only what "
          "that light reaches",
          (Comparison("lights",
                      "overlapping coloured shadows; stencil not cleared between lights ('c'): "
                      "light 1's shadows black out the others; stencil of the last light",
                      Run(), Run(keys("c")), stencil=True),)),
    Entry("hybrid",
          "hybrid shadows: a projected planar shadow on the floor, shadow volumes on the rest",
          "the top bit marks the visible floor, where the planar shadow blends once and "
          "clears it; the low seven bits count the volumes elsewhere",
          (Comparison("shadows",
                      "floor shadow continuing as a volume shadow; planar shadow without "
                      "stencil ('s'): blended twice where it overlaps; stencil",
                      Run(), Run(keys("s")), stencil=True),)),
    Entry("d3d_reflect_shadow",
          "DX6: dinoshade's reflection and once-blended shadow",
          "as dinoshade: the floor marks where the reflection may be, the shadow replaces the "
          "floor's value as it blends",
          (Comparison("reflection",
                      "reflection stenciled; -nostencilreflection: it falls off the floor; stencil",
                      Run(argv=("-noshadow",)), Run(argv=("-noshadow", "-nostencilreflection")),
                      stencil=True),
           Comparison("shadow",
                      "shadow blended once; -nostencilshadow: darker where the table's parts "
                      "overlap; stencil",
                      Run(), Run(argv=("-nostencilshadow",)), stencil=True))),
    Entry("d3d_shadowvol",
          "DX6: shadow volumes counted with the wrapping INCR / DECR",
          "front faces count up, back faces down: 2 where two volumes overlap",
          (Comparison("counting",
                      "counting; -parity (INVERT): lit again where two volumes overlap; stencil",
                      Run(), Run(argv=("-parity",)), stencil=True),)),
    Entry("d3d_complexity",
          "DX6: depth complexity with INCRSAT",
          "every fragment counted, then each level drawn where the stencil EQUALs it",
          (Comparison("count",
                      "the counts in colour; -nostenciltest: the last level covers all; stencil",
                      Run(), Run(argv=("-nostenciltest",)), stencil=True),)),
    Entry("d3d_dissolve",
          "DX6: a dissolve through a stencil pattern written by Lock",
          "the pattern's values against a rising reference pick the scene per pixel",
          (Comparison("dissolve",
                      "the dissolve (-mode 2, a wipe); -nostenciltest: the second scene covers "
                      "all; stencil",
                      Run(argv=("-mode", "2")), Run(argv=("-mode", "2", "-nostenciltest")),
                      stencil=True),)),
)


@contextlib.contextmanager
def _program(sample):
    """sys.argv, os.environ and the current directory as they were, after a sample ran
    (some set GLEMU_* defaults in their __main__ block); samples/ importable (d3dutil).
    The run sees no GLEMU_* variables and the default precision profile, so the pictures
    are the same whatever the caller's environment."""
    saved = sys.argv[:], dict(os.environ), os.getcwd(), sys.path[:]
    sys.path.insert(0, str(SAMPLES))
    for name in [n for n in os.environ if n.startswith("GLEMU_")]:
        del os.environ[name]
    os.environ["STENCILEMU_PROFILE"] = "exact"
    try:
        yield SAMPLES / f"{sample}.py"
    finally:
        sys.argv[:], environ, cwd, sys.path[:] = saved
        os.environ.clear()
        os.environ.update(environ)
        os.chdir(cwd)


def render(sample, run, size, workdir):
    """(colour (h, w, 3), stencil picture (h, w, 3)) of the last frame of one run."""
    stem = pathlib.Path(workdir) / "frame"
    for old in pathlib.Path(workdir).glob("frame_*"):
        old.unlink()
    settings = dict(output=f"{stem}_%03d.png", planes="stencil", quiet=True)
    # Some samples print (as their C originals do); the gallery's own output is the PNGs.
    with _program(sample) as path, contextlib.redirect_stdout(io.StringIO()):
        if sample.startswith("d3d_"):
            present.reset()
            present.configure_headless(frames=run.frames or 1, **settings)
            sys.argv = [str(path), "-geometry", f"{size}x{size}", *run.argv]
        else:
            glut.reset()
            events = [f"reshape:{size}x{size}", *run.keys]
            glut.configure_headless(keys=events, frames=run.frames or 1 + len(events), **settings)
            sys.argv = [str(path), *run.argv]
        try:
            runpy.run_path(str(path), run_name="__main__")
        except SystemExit as exit_:
            if exit_.code:
                raise RuntimeError(f"{sample} {' '.join(run.argv)} exited with {exit_.code}") from None
        finally:
            present.reset()
            glut.reset()
    frames = sorted(p for p in pathlib.Path(workdir).glob("frame_*.png") if "_stencil" not in p.name)
    if not frames:
        raise RuntimeError(f"{sample} {run} presented no frame")
    last = frames[-1]
    colour = np.asarray(Image.open(last).convert("RGB"))
    stencil = np.asarray(Image.open(last.with_name(last.stem + "_stencil.png")).convert("RGB"))
    if colour.shape[:2] != (size, size):
        raise RuntimeError(f"{sample} {run}: last frame is {colour.shape[1]}x{colour.shape[0]}, "
                           f"not the gallery's {size}x{size}")
    return colour, stencil


def sheet(pictures):
    """The pictures side by side, GAP pixels apart, top-aligned."""
    h = max(p.shape[0] for p in pictures)
    w = sum(p.shape[1] for p in pictures) + GAP * (len(pictures) - 1)
    out = np.empty((h, w, 3), np.uint8)
    out[:] = GAP_COLOUR
    x = 0
    for p in pictures:
        out[:p.shape[0], x:x + p.shape[1]] = p
        x += p.shape[1] + GAP
    return out


def save(picture, path):
    Image.fromarray(picture).save(path, optimize=True)


def build(out=OUT, size=SIZE, only=None, log=None):
    """Render the entries (all, or those named in `only`) into `out`; returns the paths."""
    out = pathlib.Path(out)
    out.mkdir(parents=True, exist_ok=True)
    written = []
    with tempfile.TemporaryDirectory() as workdir:
        for entry in ENTRIES:
            if only and entry.sample not in only:
                continue
            for c in entry.comparisons:
                base = out / f"{entry.sample}_{c.name}"
                good, stencil = render(entry.sample, c.good, size, workdir)
                pictures = {"good": good}
                if c.bad is not None:
                    pictures["bad"], _ = render(entry.sample, c.bad, size, workdir)
                if c.stencil:
                    pictures["stencil"] = stencil
                for what, picture in pictures.items():
                    save(picture, f"{base}_{what}.png")
                    written.append(pathlib.Path(f"{base}_{what}.png"))
                save(sheet(list(pictures.values())), f"{base}.png")
                written.append(pathlib.Path(f"{base}.png"))
                if log:
                    log(f"gallery: wrote {base}.png")
    return written


def readme_table():
    """The README's gallery table, one line per comparison."""
    lines = ["| sample | good, bad, stencil | technique | what the stencil buffer does |",
             "|---|---|---|---|"]
    for entry in ENTRIES:
        for i, c in enumerate(entry.comparisons):
            # the technique and its stencil once per sample, on its first row
            technique, stencil = (entry.technique, entry.stencil) if i == 0 else ("", "")
            lines.append(f"| `{entry.sample}` {c.name} | ![{entry.sample} {c.name}]"
                         f"(docs/gallery/{entry.sample}_{c.name}.png)<br>{c.caption} "
                         f"| {technique} | {stencil} |")
    return "\n".join(lines)


def main(argv):
    parser = argparse.ArgumentParser(description="Render the samples' gallery.")
    parser.add_argument("names", nargs="*", help="only these samples")
    parser.add_argument("--out", default=str(OUT))
    parser.add_argument("--size", type=int, default=SIZE)
    parser.add_argument("--table", action="store_true", help="print the README table and stop")
    args = parser.parse_args(argv[1:])
    if args.table:
        print(readme_table())
        return 0
    unknown = set(args.names) - {e.sample for e in ENTRIES}
    if unknown:
        parser.error(f"no gallery entry for {sorted(unknown)}")
    build(args.out, args.size, args.names, log=lambda text: print(text, file=sys.stderr))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
