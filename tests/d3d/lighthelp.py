"""Materials and lights for device tests."""
from d3demu import *  # noqa: F401,F403


def material(s, diffuse=(1, 1, 1, 1), ambient=(0, 0, 0, 0), specular=(0, 0, 0, 0), emissive=(0, 0, 0, 0),
             power=0.0):
    hr, mat = s.d3d.CreateMaterial(None)
    assert hr == D3D_OK
    m = D3DMATERIAL()
    m.dwSize = sizeof(m)
    for name, value in (("diffuse", diffuse), ("ambient", ambient), ("specular", specular),
                        ("emissive", emissive)):
        c = getattr(m, name)
        c.r, c.g, c.b, c.a = value
    m.power = power
    assert mat.SetMaterial(m) == D3D_OK
    hr, handle = mat.GetHandle(s.dev)
    assert hr == D3D_OK and handle
    return mat, handle


def light(s, kind, color=(1, 1, 1), position=(0, 0, 0), direction=(0, 0, 1), attenuation=(1, 0, 0),
          light_range=1000.0, theta=0.5, phi=1.0, falloff=1.0, flags=None):
    hr, lt = s.d3d.CreateLight(None)
    assert hr == D3D_OK
    d = D3DLIGHT2()
    d.dwSize = sizeof(d)
    d.dltType = kind
    d.dcvColor.r, d.dcvColor.g, d.dcvColor.b, d.dcvColor.a = *color, 1.0
    d.dvPosition.x, d.dvPosition.y, d.dvPosition.z = position
    d.dvDirection.x, d.dvDirection.y, d.dvDirection.z = direction
    d.dvAttenuation0, d.dvAttenuation1, d.dvAttenuation2 = attenuation
    d.dvRange, d.dvTheta, d.dvPhi, d.dvFalloff = light_range, theta, phi, falloff
    d.dwFlags = D3DLIGHT_ACTIVE if flags is None else flags
    assert lt.SetLight(d) == D3D_OK
    assert s.vp.AddLight(lt) == D3D_OK
    return lt
