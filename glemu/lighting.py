"""GL lighting: glLight, glLightModel, glMaterial, glColorMaterial, and per-vertex colours.

The state lives in `LightingState`, with the initial values of the spec's summary of lighting
parameters (GL 1.5 section 2.14.1).
Light positions and spot directions are stored in eye coordinates, transformed by the
modelview current at the glLight call (the mirror trick of planar reflections relies on
it). The maths is core/lighting.py; this file validates and translates.

`light_vertices(st, v, normals, colors, groups)` is called at each flush while
GL_LIGHTING is enabled. v are object-space positions (n, 4), normals (n, 3), colors the
current colours (n, 4); groups lists (start, end, mvp, modelview) runs of vertices drawn
under one matrix pair. It returns the per-vertex colours (n, 4), or (n, 8) with the back
colour in columns 4..7 with two-sided lighting (GLState sets st.two_sided_color then).

glMaterial between glBegin and glEnd changes the material of the vertices that follow it
(spec 2.13.2, 2.13.3: it is a current vertex attribute there). Outside glBegin/glEnd it is
a state change, which flushes the pending batch first, so a batch is lit with one material
except where such changes were recorded: `note_material_in_begin` keeps, per primitive,
runs of vertices (first vertex index, front and back material) and glEnd hands them to
the flush, which lights each run with its own material.
"""
import numbers

import numpy as np

from core import lighting as CL

from . import enums as E
from ._call import Fail, check_enum, gl_call, pad_vector

MAX_LIGHTS = 8
_LIGHTS = range(E.GL_LIGHT0, E.GL_LIGHT0 + MAX_LIGHTS)


class Light:
    def __init__(self, index):
        one = (1.0, 1.0, 1.0, 1.0) if index == 0 else (0.0, 0.0, 0.0, 1.0)
        self.ambient = np.array([0.0, 0.0, 0.0, 1.0])
        self.diffuse = np.array(one)
        self.specular = np.array(one)
        self.position = np.array([0.0, 0.0, 1.0, 0.0])     # eye coordinates
        self.spot_direction = np.array([0.0, 0.0, -1.0])   # eye coordinates
        self.spot_exponent = 0.0
        self.spot_cutoff = 180.0
        self.attenuation = np.array([1.0, 0.0, 0.0])      # constant, linear, quadratic


def _material():
    m = np.zeros((5, 4))
    m[CL.EMISSION] = (0.0, 0.0, 0.0, 1.0)
    m[CL.AMBIENT] = (0.2, 0.2, 0.2, 1.0)
    m[CL.DIFFUSE] = (0.8, 0.8, 0.8, 1.0)
    m[CL.SPECULAR] = (0.0, 0.0, 0.0, 1.0)
    return m


class LightingState:
    def __init__(self):
        self.lights = [Light(i) for i in range(MAX_LIGHTS)]
        self.model_ambient = np.array([0.2, 0.2, 0.2, 1.0])
        self.local_viewer = False
        self.two_side = False
        self.materials = [_material(), _material()]       # front, back
        self.color_indexes = [(0.0, 1.0, 1.0), (0.0, 1.0, 1.0)]
        self.color_material_face = E.GL_FRONT_AND_BACK
        self.color_material_mode = E.GL_AMBIENT_AND_DIFFUSE


_FACES = {E.GL_FRONT: (0,), E.GL_BACK: (1,), E.GL_FRONT_AND_BACK: (0, 1)}
_MATERIAL_ROWS = {E.GL_EMISSION: (CL.EMISSION,), E.GL_AMBIENT: (CL.AMBIENT,), E.GL_DIFFUSE: (CL.DIFFUSE,),
                  E.GL_SPECULAR: (CL.SPECULAR,), E.GL_AMBIENT_AND_DIFFUSE: (CL.AMBIENT, CL.DIFFUSE)}


def _int_to_unit(c):
    # Integer colour components map linearly onto [-1, 1] (GL 1.x table 2.6).
    return (2.0 * float(c) + 1.0) / (2.0 ** 32 - 1)


def _values(params, count, integer_colour=False, initial=None):
    """params (a number or a sequence, as PyOpenGL accepts them) as `count` floats. A shorter
    vector is completed from `initial` (see _call.pad_vector) when given, else it is
    GL_INVALID_VALUE."""
    # Through a float array, not a list of the items: a ctypes scalar such as GLfloat(50.0)
    # (which PyOpenGL accepts for a pointer argument) then reads as its value.
    vals = [float(x) for x in np.asarray(params, np.float64).reshape(-1)[:count]]
    if integer_colour:
        vals = [_int_to_unit(x) for x in vals]
    if len(vals) < count:
        if initial is None:
            raise Fail(E.GL_INVALID_VALUE)
        vals = pad_vector(vals, initial)
    return vals


def _light(st, light):
    if light not in _LIGHTS:
        raise Fail(E.GL_INVALID_ENUM)
    return st.lighting.lights[light - E.GL_LIGHT0]


# --- glLight -----------------------------------------------------------------------------
_LIGHT_COLOURS = (E.GL_AMBIENT, E.GL_DIFFUSE, E.GL_SPECULAR)
_LIGHT_SCALARS = (E.GL_SPOT_EXPONENT, E.GL_SPOT_CUTOFF, E.GL_CONSTANT_ATTENUATION,
                  E.GL_LINEAR_ATTENUATION, E.GL_QUADRATIC_ATTENUATION)
_LIGHT_SIZE = {E.GL_AMBIENT: 4, E.GL_DIFFUSE: 4, E.GL_SPECULAR: 4, E.GL_POSITION: 4,
               E.GL_SPOT_DIRECTION: 3, **{p: 1 for p in _LIGHT_SCALARS}}


def _light_initial(light, pname):
    """The initial value of a vector parameter (completes a shorter one; colours: alpha 1)."""
    if pname == E.GL_POSITION:
        return (0.0, 0.0, 1.0, 0.0)
    if pname == E.GL_SPOT_DIRECTION:
        return (0.0, 0.0, -1.0)
    if pname in (E.GL_DIFFUSE, E.GL_SPECULAR) and light == E.GL_LIGHT0:
        return (1.0, 1.0, 1.0, 1.0)
    return (0.0, 0.0, 0.0, 1.0) if pname in _LIGHT_COLOURS else None


def _set_light(st, light, pname, params, integer=False):
    lt = _light(st, light)
    check_enum(pname, _LIGHT_SIZE)
    v = _values(params, _LIGHT_SIZE[pname], integer and pname in _LIGHT_COLOURS,
                _light_initial(light, pname))
    mv = st.stacks[E.GL_MODELVIEW][-1]
    if pname == E.GL_AMBIENT:
        lt.ambient = np.array(v)
    elif pname == E.GL_DIFFUSE:
        lt.diffuse = np.array(v)
    elif pname == E.GL_SPECULAR:
        lt.specular = np.array(v)
    elif pname == E.GL_POSITION:
        lt.position = mv @ np.array(v)
    elif pname == E.GL_SPOT_DIRECTION:
        # A direction: the upper 3x3 of the modelview, not renormalised (as the spec keeps it).
        lt.spot_direction = mv[:3, :3] @ np.array(v)
    elif pname == E.GL_SPOT_EXPONENT:
        if not 0.0 <= v[0] <= 128.0:
            raise Fail(E.GL_INVALID_VALUE)
        lt.spot_exponent = v[0]
    elif pname == E.GL_SPOT_CUTOFF:
        if not (0.0 <= v[0] <= 90.0 or v[0] == 180.0):
            raise Fail(E.GL_INVALID_VALUE)
        lt.spot_cutoff = v[0]
    else:
        if v[0] < 0.0:
            raise Fail(E.GL_INVALID_VALUE)
        lt.attenuation = lt.attenuation.copy()
        lt.attenuation[pname - E.GL_CONSTANT_ATTENUATION] = v[0]


@gl_call()
def glLightf(st, light, pname, param):
    _light(st, light)
    check_enum(pname, _LIGHT_SCALARS)
    _set_light(st, light, pname, param)


@gl_call()
def glLightfv(st, light, pname, params):
    _set_light(st, light, pname, params)


@gl_call()
def glLighti(st, light, pname, param):
    _light(st, light)
    check_enum(pname, _LIGHT_SCALARS)
    _set_light(st, light, pname, param)


@gl_call()
def glLightiv(st, light, pname, params):
    _set_light(st, light, pname, params, integer=True)


def _get_light(st, light, pname):
    lt = _light(st, light)
    check_enum(pname, _LIGHT_SIZE)
    return {E.GL_AMBIENT: lt.ambient, E.GL_DIFFUSE: lt.diffuse, E.GL_SPECULAR: lt.specular,
            E.GL_POSITION: lt.position, E.GL_SPOT_DIRECTION: lt.spot_direction,
            E.GL_SPOT_EXPONENT: [lt.spot_exponent], E.GL_SPOT_CUTOFF: [lt.spot_cutoff],
            E.GL_CONSTANT_ATTENUATION: lt.attenuation[0:1], E.GL_LINEAR_ATTENUATION: lt.attenuation[1:2],
            E.GL_QUADRATIC_ATTENUATION: lt.attenuation[2:3]}[pname]


def _as_returned(values, kind):
    """PyOpenGL's shape: an array, or a scalar for one value; kind 'f', 'i' or 'n' (colour)."""
    from .conversions import _to_int
    if kind == "f":
        arr = np.array(values, np.float32)
    else:
        # GL keeps this state in single precision; converting from it matches Mesa.
        arr = np.array(_to_int("n" if kind == "n" else "f", [float(np.float32(x)) for x in values]), np.int32)
    return arr[0] if arr.size == 1 else arr


@gl_call(kind="read", immediate=True)
def glGetLightfv(st, light, pname):
    return _as_returned(_get_light(st, light, pname), "f")


@gl_call(kind="read", immediate=True)
def glGetLightiv(st, light, pname):
    return _as_returned(_get_light(st, light, pname), "n" if pname in _LIGHT_COLOURS else "i")


# --- glLightModel ------------------------------------------------------------------------
_MODEL_SCALARS = (E.GL_LIGHT_MODEL_LOCAL_VIEWER, E.GL_LIGHT_MODEL_TWO_SIDE)
_MODEL_PNAMES = (E.GL_LIGHT_MODEL_AMBIENT,) + _MODEL_SCALARS


def _set_model(st, pname, params, integer=False):
    check_enum(pname, _MODEL_PNAMES)
    lm = st.lighting
    if pname == E.GL_LIGHT_MODEL_AMBIENT:
        lm.model_ambient = np.array(_values(params, 4, integer, (0.2, 0.2, 0.2, 1.0)))
    elif pname == E.GL_LIGHT_MODEL_LOCAL_VIEWER:
        lm.local_viewer = _values(params, 1)[0] != 0.0
    else:
        lm.two_side = _values(params, 1)[0] != 0.0


@gl_call()
def glLightModelf(st, pname, param):
    check_enum(pname, _MODEL_SCALARS)
    _set_model(st, pname, param)


@gl_call()
def glLightModelfv(st, pname, params):
    _set_model(st, pname, params)


glLightModeli = glLightModelf


@gl_call()
def glLightModeliv(st, pname, params):
    _set_model(st, pname, params, integer=True)


# --- glMaterial --------------------------------------------------------------------------
_MATERIAL_PNAMES = (E.GL_AMBIENT, E.GL_DIFFUSE, E.GL_SPECULAR, E.GL_EMISSION, E.GL_SHININESS,
                    E.GL_AMBIENT_AND_DIFFUSE, E.GL_COLOR_INDEXES)


def _snapshot(lm):
    return [lm.materials[0].copy(), lm.materials[1].copy()]


def _set_material(st, face, pname, params, integer=False):
    check_enum(face, _FACES)
    check_enum(pname, _MATERIAL_PNAMES)
    lm = st.lighting
    if st.begin_mode is not None:
        runs = st.material_runs
        if runs is None:
            # The primitive's vertices so far keep the material current until now.
            runs = st.material_runs = [(0, _snapshot(lm))]
        _apply_material(lm, face, pname, params, integer)
        n = len(st.vcolors) - st.vstart      # vertices of this primitive so far (glemu/immediate.py)
        if runs[-1][0] == n:
            runs[-1] = (n, _snapshot(lm))
        else:
            runs.append((n, _snapshot(lm)))
        return
    _apply_material(lm, face, pname, params, integer)


# Initial values that complete a shorter colour (GL_AMBIENT_AND_DIFFUSE: the diffuse one).
_MATERIAL_INITIAL = {E.GL_EMISSION: (0.0, 0.0, 0.0, 1.0), E.GL_AMBIENT: (0.2, 0.2, 0.2, 1.0),
                     E.GL_DIFFUSE: (0.8, 0.8, 0.8, 1.0), E.GL_SPECULAR: (0.0, 0.0, 0.0, 1.0),
                     E.GL_AMBIENT_AND_DIFFUSE: (0.8, 0.8, 0.8, 1.0)}


def _apply_material(lm, face, pname, params, integer):
    if pname == E.GL_SHININESS:
        s = _values(params, 1)[0]
        if not 0.0 <= s <= 128.0:
            raise Fail(E.GL_INVALID_VALUE)
        for f in _FACES[face]:
            lm.materials[f][CL.SHININESS, 0] = s
    elif pname == E.GL_COLOR_INDEXES:
        v = tuple(_values(params, 3, initial=(0.0, 1.0, 1.0)))
        for f in _FACES[face]:
            lm.color_indexes[f] = v
    else:
        v = _values(params, 4, integer, _MATERIAL_INITIAL[pname])
        for f in _FACES[face]:
            for row in _MATERIAL_ROWS[pname]:
                lm.materials[f][row] = v


# glMaterial is one of the calls allowed between glBegin and glEnd (see the module note).
@gl_call(in_begin=True)
def glMaterialf(st, face, pname, param):
    check_enum(face, _FACES)
    check_enum(pname, (E.GL_SHININESS,))
    _set_material(st, face, pname, param)


@gl_call(in_begin=True)
def glMaterialfv(st, face, pname, params):
    _set_material(st, face, pname, params)


glMateriali = glMaterialf


@gl_call(in_begin=True)
def glMaterialiv(st, face, pname, params):
    _set_material(st, face, pname, params, integer=True)


def _tracked(st):
    """(faces, rows) that follow the current colour under GL_COLOR_MATERIAL, or ((), ())."""
    lm = st.lighting
    if not st.enabled[E.GL_COLOR_MATERIAL]:
        return (), ()
    return _FACES[lm.color_material_face], _MATERIAL_ROWS[lm.color_material_mode]


def _get_material(st, face, pname):
    check_enum(face, (E.GL_FRONT, E.GL_BACK))
    check_enum(pname, (E.GL_AMBIENT, E.GL_DIFFUSE, E.GL_SPECULAR, E.GL_EMISSION, E.GL_SHININESS,
                       E.GL_COLOR_INDEXES))
    f = _FACES[face][0]
    lm = st.lighting
    if pname == E.GL_SHININESS:
        return [lm.materials[f][CL.SHININESS, 0]]
    if pname == E.GL_COLOR_INDEXES:
        return lm.color_indexes[f]
    row = _MATERIAL_ROWS[pname][0]
    faces, rows = _tracked(st)
    if f in faces and row in rows:
        return st.color       # the tracked property is the current colour
    return lm.materials[f][row]


@gl_call(kind="read", immediate=True)
def glGetMaterialfv(st, face, pname):
    return _as_returned(_get_material(st, face, pname), "f")


@gl_call(kind="read", immediate=True)
def glGetMaterialiv(st, face, pname):
    kind = "i" if pname in (E.GL_SHININESS, E.GL_COLOR_INDEXES) else "n"
    return _as_returned(_get_material(st, face, pname), kind)


def _polymorphic(scalar_fn, vector_fn):
    def call(a, pname, params):
        if isinstance(params, numbers.Number) or np.ndim(params) == 0:
            return scalar_fn(a, pname, params)
        return vector_fn(a, pname, params)
    return call


# PyOpenGL's glLight and glMaterial: the f form for a number, the fv form for a sequence.
glLight = _polymorphic(glLightf, glLightfv)
glMaterial = _polymorphic(glMaterialf, glMaterialfv)


# --- glColorMaterial ---------------------------------------------------------------------
@gl_call()
def glColorMaterial(st, face, mode):
    check_enum(face, _FACES)
    check_enum(mode, _MATERIAL_ROWS)
    st.lighting.color_material_face = face
    st.lighting.color_material_mode = mode


# --- per-vertex colours at flush -----------------------------------------------------------
def _inverse3(m):
    """Inverse of a 3x3 matrix by cofactors (no LAPACK call: see state.transform); a
    singular matrix gives its adjugate, which keeps the directions of the normals."""
    r0 = m[0]
    (a0, a1, a2), (b0, b1, b2), (c0, c1, c2) = m.tolist()
    # Rows: columns of M^-1; np.cross's products and differences, in Python floats (a numpy
    # call per row cost more than the whole flush of a small batch).
    adj_t = np.array([[b1 * c2 - b2 * c1, b2 * c0 - b0 * c2, b0 * c1 - b1 * c0],
                      [c1 * a2 - c2 * a1, c2 * a0 - c0 * a2, c0 * a1 - c1 * a0],
                      [a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0]])
    det = float(r0 @ adj_t[0])
    inv = adj_t.T
    return inv / det if det != 0.0 else inv


def eye_normals(st, normals, modelview):
    """Normals into eye coordinates: n' = n M^-1 (row vector; M the modelview's upper 3x3),
    then GL_RESCALE_NORMAL's factor or GL_NORMALIZE (spec 2.11.3)."""
    inv = _inverse3(modelview[:3, :3])
    n = normals[:, 0:1] * inv[0] + normals[:, 1:2] * inv[1] + normals[:, 2:3] * inv[2]
    if st.enabled[E.GL_NORMALIZE]:
        return CL.unit_rows(n)
    if st.enabled[E.GL_RESCALE_NORMAL]:
        n = n / np.sqrt((inv[2] * inv[2]).sum())
    return n


def light_vertices(st, v, normals, colors, groups, material_runs=None):
    """material_runs: None (the current material for all vertices) or [(first vertex,
    [front, back] material)] in vertex order from 0, each run lit with its material."""
    from .state import transform
    lm = st.lighting
    eye = np.empty((len(v), 3))
    nrm = np.empty((len(v), 3))
    for a, b, _, mv in groups:
        e = transform(v[a:b], mv)
        w = e[:, 3:4]
        eye[a:b] = np.divide(e[:, :3], w, out=e[:, :3].copy(), where=w != 0)
        nrm[a:b] = eye_normals(st, normals[a:b], mv)
    lights = [lt for i, lt in enumerate(lm.lights) if st.enabled[E.GL_LIGHT0 + i]]

    def rows(name, width):
        return np.array([getattr(lt, name) for lt in lights], np.float64).reshape(len(lights), width)

    geometry = CL.light_geometry(eye, rows("position", 4), rows("spot_direction", 3),
                                 rows("spot_exponent", 1)[:, 0], rows("spot_cutoff", 1)[:, 0],
                                 rows("attenuation", 3), lm.local_viewer)
    colours = rows("ambient", 4), rows("diffuse", 4), rows("specular", 4)
    faces, tracked_rows = _tracked(st)
    if not material_runs:
        material_runs = [(0, lm.materials)]
    ends = [r[0] for r in material_runs[1:]] + [len(v)]
    out = []
    for f in ((0, 1) if lm.two_side else (0,)):
        tracked = tracked_rows if f in faces else ()
        parts = []
        for (a, materials), b in zip(material_runs, ends):
            if b <= a:
                continue
            geo = [(L[a:b], h[a:b], k[a:b]) for L, h, k in geometry]
            parts.append(CL.shade(nrm[a:b], 1.0 if f == 0 else -1.0, materials[f], tracked, colors[a:b],
                                  geo, *colours, lm.model_ambient))
        out.append(np.concatenate(parts) if len(parts) > 1 else parts[0])
    # The tracked material properties keep the last colour they followed.
    for f in faces:
        for row in tracked_rows:
            lm.materials[f][row] = colors[-1]
    return out[0] if len(out) == 1 else np.hstack(out)


__all__ = [n for n in dir() if n.startswith("gl")]
