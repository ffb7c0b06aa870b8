"""Precision profiles: named trades of accuracy for speed, the same in both façades.

A profile is one code in the state vector (state.I_PROFILE); the kernels branch on it
once per span, never per pixel. What each profile changes is listed in its description
and measured by benchmarks/bench_profiles.py.

The process default comes from the environment variable STENCILEMU_PROFILE (read when a
context or device is created); each façade lets a program choose per context.
"""
import os
import sys

EXACT = 0
FAST = 1

DESCRIPTIONS = {
    "exact": (
        "The reference, and the default. Geometry and plane set-up in float64; vertices "
        "snapped to 1/256 pixel; coverage from exact 64-bit integer edge functions. Each "
        "fragment's depth is evaluated from its plane in float64 and converted to the "
        "depth buffer's integer as llvmpipe converts it (the product in float32, rounded "
        "to nearest even). No fastmath anywhere."),
    "fast": (
        "Coverage, set-up and colour exactly as in exact. On the span path of filled "
        "triangles (every state but the alpha test and the polygon stipple, which go one "
        "fragment at a time as in exact), depth is stepped in 64-bit fixed point (32 "
        "fraction bits) from the plane's value at the span's start and rounded to nearest: "
        "integer adds per pixel instead of a float product and conversion. Each pixel then "
        "gets the depth unit nearest to the plane, which is within one unit of exact's "
        "(exact follows llvmpipe's float32 product). Planes wider than 24 bits, points and "
        "lines keep exact's path. Stencil results differ only where such a one-unit depth "
        "difference flips a depth test."),
}
CODES = {"exact": EXACT, "fast": FAST}
NAMES = {code: name for name, code in CODES.items()}
ENV = "STENCILEMU_PROFILE"


def code(name):
    """The profile's code; ValueError for a name that is not a profile."""
    try:
        return CODES[name]
    except (KeyError, TypeError):
        raise ValueError(f"unknown profile {name!r}; profiles: {', '.join(CODES)}") from None


_warned = set()


def default_name():
    """The process default: STENCILEMU_PROFILE when it names a profile, else exact (with
    one line on stderr, once, for a value that names no profile)."""
    raw = os.environ.get(ENV, "")
    name = raw.strip().lower()
    if name in CODES:
        return name
    if name and raw not in _warned:
        _warned.add(raw)
        print(f"{ENV}={raw!r} is not a profile ({', '.join(CODES)}); using exact", file=sys.stderr)
    return "exact"
