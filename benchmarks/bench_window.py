"""What showing a frame in a real window costs next to rendering it, one run.

    python benchmarks/bench_window.py            # on $DISPLAY, or on a private Xvfb
    python benchmarks/bench_window.py --frames 30

(a) dinoshade animated in a window at 300x300 and 640x480 (-geometry), GLEMU_FRAMES frames
    on the virtual clock, each in its own process: the run's own frame-time summary gives
    the time per frame (from the start of the display callback to the picture on the
    screen) and the part of it spent showing the picture (PPM bytes from the colour
    buffer, PhotoImage decode, X repaint); rendering is the rest.
(b) showing alone: random frames shown through the same window code at 300x300, 640x480
    and 1024x768, best of several repetitions.
Without $DISPLAY it starts `Xvfb :N -screen 0 1024x768x24` for the run (Debian: xvfb).
"""
import argparse
import os
import pathlib
import re
import shutil
import subprocess
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
SUMMARY = re.compile(r"(\d+) frames?, ([\d.]+) ms per frame \(min ([\d.]+), max ([\d.]+)\)"
                     r", showing ([\d.]+) ms per frame")


def private_display():
    if shutil.which("Xvfb") is None:
        sys.exit("no $DISPLAY and no Xvfb: install xvfb or run on a desktop")
    for n in range(90, 190):
        if not os.path.exists(f"/tmp/.X11-unix/X{n}") and not os.path.exists(f"/tmp/.X{n}-lock"):
            break
    proc = subprocess.Popen(["Xvfb", f":{n}", "-screen", "0", "1024x768x24", "-nolisten", "tcp"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    while not os.path.exists(f"/tmp/.X11-unix/X{n}"):
        time.sleep(0.05)
    time.sleep(0.2)
    return f":{n}", proc


def sample_in_window(display, frames, geometry):
    env = dict(os.environ, DISPLAY=display, PYTHONPATH=str(ROOT), GLEMU_WINDOW="1",
               GLEMU_FRAMES=str(frames), GLEMU_CLOCK="virtual")
    for name in ("GLEMU_HEADLESS", "GLEMU_QUIET", "GLEMU_KEYS", "GLEMU_OUTPUT"):
        env.pop(name, None)
    proc = subprocess.run([sys.executable, str(ROOT / "samples" / "dinoshade.py"),
                           "-geometry", geometry], env=env, capture_output=True, text=True,
                          timeout=900)
    match = SUMMARY.search(proc.stderr)
    if proc.returncode != 0 or match is None:
        sys.exit(f"dinoshade {geometry} failed:\n{proc.stderr}")
    n, mean, _lo, _hi, show = match.groups()
    return int(n), float(mean), float(show)


def show_alone(display, sizes, repeats):
    os.environ["DISPLAY"] = display
    sys.path.insert(0, str(ROOT))
    import numpy as np
    from glemu.glut.tk_window import open_window_system

    class Win:  # what TkWindowSystem reads of a GLUT window
        def __init__(self, num, w, h):
            self.num, self.title, self.icon_title = num, f"bench {w}x{h}", "bench"
            self.width, self.height, self.x, self.y = w, h, 0, 0

    system, why = open_window_system()
    if system is None:
        sys.exit(f"cannot open {display}: {why}")
    rng = np.random.default_rng(1)
    results = []
    for num, (w, h) in enumerate(sizes, 1):
        win = Win(num, w, h)
        system.create(win)
        system.map(win, "normal")
        system.pump()
        frames = [rng.integers(0, 256, (h, w, 4), np.uint8) for _ in range(4)]
        system.present(win, frames[0])
        best = min(system.present(win, frames[i % 4]) for i in range(repeats))
        results.append((w, h, best * 1000))
        system.destroy(win)
    system.close()
    return results


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=60)
    parser.add_argument("--repeats", type=int, default=30)
    args = parser.parse_args()
    display, server = os.environ.get("DISPLAY"), None
    if not display:
        display, server = private_display()
    try:
        print(f"showing frames in a Tk window against rendering them, display {display}")
        print(f"{'scene':<24}{'frames':>7}{'ms/frame':>10}{'render':>9}{'show':>8}{'show %':>8}")
        for geometry in ("300x300", "640x480"):
            n, mean, show = sample_in_window(display, args.frames, geometry)
            print(f"{'dinoshade ' + geometry:<24}{n:>7}{mean:>10.2f}{mean - show:>9.2f}"
                  f"{show:>8.2f}{100 * show / mean:>7.1f}%")
        print(f"\n{'show alone':<24}{'best ms':>10}{'Mpixel/s':>10}")
        for w, h, ms in show_alone(display, [(300, 300), (640, 480), (1024, 768)], args.repeats):
            print(f"{f'{w}x{h}':<24}{ms:>10.2f}{w * h / ms / 1000:>10.1f}")
        print("\nms/frame: display callback start to picture shown (the run's own summary);"
              " show: PPM bytes + PhotoImage + repaint; render = ms/frame - show.")
    finally:
        if server is not None:
            server.terminate()
            server.wait()


if __name__ == "__main__":
    main()
