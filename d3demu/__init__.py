"""DirectX 6 (DirectDraw 4 + Direct3D 3) façade: not written yet."""
