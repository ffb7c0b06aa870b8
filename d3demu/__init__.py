"""DirectX 6 (DirectDraw 4 + Direct3D 3) on core, for ports of the C++ of the time.

    from d3demu import *
    hr, lpDD = DirectDrawCreate(None, None)
    hr, lpDD4 = lpDD.QueryInterface(IID_IDirectDraw4)

Methods keep their C++ names and return their HRESULT; a C out-pointer becomes a second
return value (`hr, lpZ = lpDD4.CreateSurface(ddsd, None)`); in/out structures are ctypes
structures with the C layout, filled in place. Nothing raises for API misuse.
"""
from . import constants, guids, hresults, structs
from .constants import *  # noqa: F401,F403
from .guids import *  # noqa: F401,F403
from .hresults import *  # noqa: F401,F403
from .structs import *  # noqa: F401,F403
from .ddraw import DirectDrawCreate
from .present import configure_headless
from .profile import get_profile, set_profile

# What `from d3demu import *` gives: the C names, not the package's modules.
__all__ = sorted({name for m in (constants, guids, hresults, structs) for name, value in vars(m).items()
                  if not name.startswith("_") and not isinstance(value, type(constants))}
                 | {"DirectDrawCreate", "configure_headless"})
# d3demu.set_profile / get_profile stay out of the star import: they are not DX6 names.
