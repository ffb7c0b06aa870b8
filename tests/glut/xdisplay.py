"""Helpers for the real-window tests: a private Xvfb display, programs run in a window on it,
input sent with xdotool and screenshots taken with xwd (the XWD format parsed here)."""
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import time

import numpy as np
import pytest
from PIL import Image

ROOT = pathlib.Path(__file__).resolve().parents[2]
SAMPLES = ROOT / "samples"
TOOLS = ("Xvfb", "xdotool", "xwd")


def missing_tools():
    missing = [t for t in TOOLS if shutil.which(t) is None]
    try:
        import tkinter  # noqa: F401
    except ImportError:
        missing.append("tkinter (Debian: python3-tk)")
    return missing


requires_x = pytest.mark.skipif(
    bool(missing_tools()),
    reason=f"the real-window tests need Xvfb, xdotool and xwd (Debian: xvfb xdotool x11-apps); "
           f"missing: {' '.join(missing_tools())}")


def _free_display_number():
    for n in range(90, 190):
        if not os.path.exists(f"/tmp/.X{n}-lock") and not os.path.exists(f"/tmp/.X11-unix/X{n}"):
            return n
    raise RuntimeError("no free X display number between :90 and :189")


class XServer:
    """An Xvfb on a free display number, without a window manager (so a window gets the
    size and place it asks for, and keyboard focus follows the pointer)."""

    def __init__(self):
        self.number = _free_display_number()
        self.display = f":{self.number}"
        self.proc = subprocess.Popen(
            ["Xvfb", self.display, "-screen", "0", "1024x768x24", "-nolisten", "tcp"],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        deadline = time.monotonic() + 10
        while not os.path.exists(f"/tmp/.X11-unix/X{self.number}"):
            if self.proc.poll() is not None or time.monotonic() > deadline:
                raise RuntimeError(f"Xvfb {self.display} did not start")
            time.sleep(0.05)
        time.sleep(0.2)

    def env(self, **extra):
        env = dict(os.environ, DISPLAY=self.display, PYTHONPATH=str(ROOT), GLEMU_WINDOW="1",
                   GLEMU_QUIET="1")
        for name in ("GLEMU_HEADLESS", "GLEMU_FRAMES", "GLEMU_KEYS", "GLEMU_OUTPUT",
                     "GLEMU_CLOCK", "GLEMU_PLANES", "GLEMU_STEPS"):
            env.pop(name, None)
        env.update({k: str(v) for k, v in extra.items()})
        return env

    def xdotool(self, *args):
        return subprocess.run(["xdotool", *map(str, args)], env=self.env(), check=True,
                              capture_output=True, text=True, timeout=20).stdout

    def stop(self):
        self.proc.terminate()
        try:
            self.proc.wait(5)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()


class WindowedProgram:
    """A Python program running in a real window on `server`, its window found by title."""

    def __init__(self, server, script, title, args=(), cwd=None, **env):
        self.server = server
        # Output to a file, not a pipe nobody reads while the program runs (a full pipe
        # would stop it).
        self.stderr = tempfile.TemporaryFile("w+")
        self.proc = subprocess.Popen([sys.executable, str(script), *map(str, args)],
                                     cwd=cwd, env=server.env(**env), stdout=subprocess.DEVNULL,
                                     stderr=self.stderr, text=True)
        self.window = self._find_window(title)

    def errors(self):
        self.stderr.seek(0)
        return self.stderr.read()

    def _find_window(self, title, timeout=120):
        deadline = time.monotonic() + timeout  # the first run of a tree compiles kernels
        while time.monotonic() < deadline:
            if self.proc.poll() is not None:
                raise AssertionError(f"program ended before its window appeared:\n"
                                     f"{self.errors()}")
            run = subprocess.run(["xdotool", "search", "--onlyvisible", "--name", f"^{title}$"],
                                 env=self.server.env(), capture_output=True, text=True)
            if run.returncode == 0 and run.stdout.split():
                return int(run.stdout.split()[0])
            time.sleep(0.2)
        raise AssertionError(f"no window titled {title!r} after {timeout} s")

    def screenshot(self):
        """The window's client area as (h, w, 3) uint8, top row first."""
        run = subprocess.run(["xwd", "-id", str(self.window), "-silent"], env=self.server.env(),
                             capture_output=True, timeout=20, check=True)
        return parse_xwd(run.stdout)

    def wait_for_picture(self, expected, timeout=30):
        """Screenshots until one equals `expected` pixel for pixel; the last one."""
        deadline = time.monotonic() + timeout
        while True:
            shot = self.screenshot()
            if shot.shape == expected.shape and np.array_equal(shot, expected):
                return shot
            if time.monotonic() > deadline or self.proc.poll() is not None:
                return shot
            time.sleep(0.2)

    def wait(self, timeout=15):
        """Exit code once the program has ended (killed after `timeout` seconds)."""
        try:
            return self.proc.wait(timeout)
        except subprocess.TimeoutExpired:
            self.kill()
            raise AssertionError(f"program still running {timeout} s later")

    def kill(self):
        if self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait()


def parse_xwd(data):
    """An XWD (X Window Dump, version 7) ZPixmap of depth 24 in 32-bit pixels -> RGB array."""
    header = np.frombuffer(data[:100], ">u4")
    (header_size, version, pixmap_format, depth, width, height, _xoffset, byte_order,
     _unit, _bit_order, _pad, bits_per_pixel, bytes_per_line, _visual_class,
     red_mask, green_mask, blue_mask, _bits_per_rgb, _cmap_entries, ncolors) = header[:20]
    assert version == 7 and pixmap_format == 2 and bits_per_pixel == 32, header[:12]
    assert depth == 24, depth
    start = int(header_size) + 12 * int(ncolors)
    rows = np.frombuffer(data[start:start + int(bytes_per_line) * int(height)], np.uint8)
    rows = rows.reshape(int(height), int(bytes_per_line))[:, :4 * int(width)]
    pixels = rows.reshape(int(height), int(width), 4).copy().view("<u4" if byte_order == 0 else ">u4")
    pixels = pixels[..., 0]
    rgb = np.empty((int(height), int(width), 3), np.uint8)
    for i, mask in enumerate((red_mask, green_mask, blue_mask)):
        shift = (int(mask) & -int(mask)).bit_length() - 1
        rgb[..., i] = (pixels >> shift) & 0xFF
    return rgb


def headless_frames(script, tmp_path, keys="", args=(), frames=None, **env):
    """The frames the same program draws headless with the same input, as RGB arrays."""
    out = tmp_path / "headless"
    out.mkdir(exist_ok=True)
    run_env = dict(os.environ, PYTHONPATH=str(ROOT), GLEMU_HEADLESS="1", GLEMU_QUIET="1",
                   GLEMU_KEYS=keys, GLEMU_OUTPUT=str(out / "frame_%03d.png"))
    run_env.pop("GLEMU_WINDOW", None)
    if frames is not None:
        run_env["GLEMU_FRAMES"] = str(frames)
    run_env.update({k: str(v) for k, v in env.items()})
    for old in out.glob("frame_*.png"):
        old.unlink()
    proc = subprocess.run([sys.executable, str(script), *map(str, args)], cwd=tmp_path,
                          env=run_env, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    return [np.asarray(Image.open(p).convert("RGB")) for p in sorted(out.glob("frame_*.png"))]


def send_wm_delete(display, window):
    """What a window manager's close button sends: a WM_PROTOCOLS client message carrying
    WM_DELETE_WINDOW (xdotool has no such command), through libX11 with ctypes."""
    import ctypes
    import ctypes.util

    class ClientMessage(ctypes.Structure):
        _fields_ = [("type", ctypes.c_int), ("serial", ctypes.c_ulong),
                    ("send_event", ctypes.c_int), ("display", ctypes.c_void_p),
                    ("window", ctypes.c_ulong), ("message_type", ctypes.c_ulong),
                    ("format", ctypes.c_int), ("data", ctypes.c_long * 5)]

    class XEvent(ctypes.Union):
        _fields_ = [("xclient", ClientMessage), ("pad", ctypes.c_long * 24)]

    x11 = ctypes.CDLL(ctypes.util.find_library("X11") or "libX11.so.6")
    x11.XOpenDisplay.restype = ctypes.c_void_p
    x11.XOpenDisplay.argtypes = [ctypes.c_char_p]
    x11.XInternAtom.restype = ctypes.c_ulong
    x11.XInternAtom.argtypes = [ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int]
    x11.XSendEvent.argtypes = [ctypes.c_void_p, ctypes.c_ulong, ctypes.c_int, ctypes.c_long,
                               ctypes.POINTER(XEvent)]
    x11.XFlush.argtypes = x11.XCloseDisplay.argtypes = [ctypes.c_void_p]
    dpy = x11.XOpenDisplay(display.encode())
    assert dpy, f"cannot open {display}"
    event = XEvent()
    event.xclient.type = 33  # ClientMessage
    event.xclient.window = window
    event.xclient.message_type = x11.XInternAtom(dpy, b"WM_PROTOCOLS", 0)
    event.xclient.format = 32
    event.xclient.data[0] = x11.XInternAtom(dpy, b"WM_DELETE_WINDOW", 0)
    event.xclient.data[1] = 0  # CurrentTime
    x11.XSendEvent(dpy, window, 0, 0, ctypes.byref(event))
    x11.XFlush(dpy)
    x11.XCloseDisplay(dpy)
