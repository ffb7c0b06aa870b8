"""GL's conversions of state values for the integer queries (GL 1.x 6.1.2), shared by
glGet* and the per-feature queries (glGetLight, glGetMaterial, ...)."""
import numpy as np

_INT_MAX = 2 ** 31 - 1


def _to_int(kind, values):
    if kind == "n":
        # Colour-like values map [-1, 1] linearly onto the integer range.
        return [int(np.clip(np.rint(((2.0 ** 32 - 1) * v - 1) / 2), -_INT_MAX - 1, _INT_MAX)) for v in values]
    if kind in ("f", "m"):
        return [int(np.clip(np.rint(v), -_INT_MAX - 1, _INT_MAX)) for v in values]
    return [int(v) for v in values]
