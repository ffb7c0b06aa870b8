"""The precision profile of Direct3D devices (core/profiles.py): d3demu's own call, as DX6
has no such thing. A device that never chose one follows the process default."""
from core import profiles

_default = None


def set_profile(name, device=None):
    """Choose "exact" or "fast" for `device` (an IDirect3DDevice3), or with no device the
    default of every device that has not chosen its own. Unknown names raise ValueError."""
    global _default
    profiles.code(name)
    if device is None:
        _default = name
    else:
        device.profile = name


def get_profile(device=None):
    if device is not None and device.profile is not None:
        return device.profile
    return _default or profiles.default_name()


def profile_code(device):
    return profiles.code(get_profile(device))
