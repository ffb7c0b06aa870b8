"""OpenGL 1.x immediate mode, GLU and headless GLUT on the software core.

`from glemu import *` brings the gl*, glu* and glut* names, as PyOpenGL's
`from OpenGL.GL import *` etc. would.
"""
from .context import get_profile, set_profile  # noqa: F401
from .errors import GLError, GLerror, GLUError, GLUerror, set_raise_errors  # noqa: F401
from .gl import *  # noqa: F401,F403
from .glu import *  # noqa: F401,F403
from .glut import *  # noqa: F401,F403
from .glut import GLUTError, GLUTerror  # noqa: F401  (PyOpenGL's OpenGL.GLUT has them)
