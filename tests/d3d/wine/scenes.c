/*
 * scenes.c -- reference data from a real DirectX 6 implementation (Wine's ddraw).
 *
 * Draws a list of small scenes through IDirectDraw4 / IDirect3D3 / IDirect3DDevice3
 * on a 64x48 XRGB8888 offscreen render target with an attached D24S8 Z buffer and
 * writes, per scene, <scene>_stencil.bin (uint8), <scene>_depth.bin (uint32, 24-bit
 * depth) and <scene>_color.bin (uint32 0x00RRGGBB), row 0 = top row, into the folder
 * given as argv[1].  It also writes hresults.txt (HRESULTs of error paths and the
 * default render states), info.txt (Z formats, Lock layout probe, matrices) there.
 *
 * Build: x86_64-w64-mingw32-gcc scenes.c -o scenes.exe -lddraw -ldxguid -luser32 -lgdi32
 * Written for this project; see README.md beside it for the scene descriptions.
 */
#include <windows.h>
#include <ddraw.h>
#include <d3d.h>
#include <stdio.h>
#include <string.h>
#include <math.h>

#define W 64
#define H 48

/* Our own vertex layouts (same memory layout as D3DTLVERTEX / D3DLVERTEX). */
typedef struct { float sx, sy, sz, rhw; DWORD color, specular; float tu, tv; } TLV;
typedef struct { float x, y, z; DWORD reserved, color, specular; float tu, tv; } LV;

static HWND hwnd;
static IDirectDraw4 *dd;
static IDirect3D3 *d3d;
static IDirectDrawSurface4 *rt, *zs;
static IDirect3DDevice3 *dev;
static IDirect3DViewport3 *vp;
static char outdir[MAX_PATH];
static FILE *hrf, *infof;

/* Z formats found by EnumZBufferFormats */
static DDPIXELFORMAT zfmts[32];
static int nzfmts;
static int pf_d24s8 = -1, pf_d16 = -1;

/* Lock layout of the D24S8 surface: 1 = GL order (depth << 8 | stencil),
   2 = the masks' order (stencil << 24 | depth). */
static int zlayout;

static void die(const char *what, HRESULT hr)
{
    fprintf(stderr, "FATAL: %s failed, hr 0x%08lx\n", what, (unsigned long)hr);
    if (hrf) fflush(hrf);
    if (infof) fflush(infof);
    ExitProcess(1);
}

#define CHECK(call) do { HRESULT hr_ = (call); if (FAILED(hr_)) die(#call, hr_); } while (0)

static void rec(const char *name, HRESULT hr)
{
    fprintf(hrf, "%s 0x%08lx\n", name, (unsigned long)hr);
    fflush(hrf);
}

static HRESULT WINAPI zenum_cb(DDPIXELFORMAT *pf, void *ctx)
{
    (void)ctx;
    if (nzfmts < 32) zfmts[nzfmts++] = *pf;
    return D3DENUMRET_OK;
}

static IDirectDrawSurface4 *make_rt(DWORD caps)
{
    DDSURFACEDESC2 sd;
    IDirectDrawSurface4 *s = NULL;
    memset(&sd, 0, sizeof(sd));
    sd.dwSize = sizeof(sd);
    sd.dwFlags = DDSD_CAPS | DDSD_WIDTH | DDSD_HEIGHT | DDSD_PIXELFORMAT;
    sd.dwWidth = W;
    sd.dwHeight = H;
    sd.ddsCaps.dwCaps = caps;
    sd.ddpfPixelFormat.dwSize = sizeof(DDPIXELFORMAT);
    sd.ddpfPixelFormat.dwFlags = DDPF_RGB;
    sd.ddpfPixelFormat.dwRGBBitCount = 32;
    sd.ddpfPixelFormat.dwRBitMask = 0xFF0000;
    sd.ddpfPixelFormat.dwGBitMask = 0x00FF00;
    sd.ddpfPixelFormat.dwBBitMask = 0x0000FF;
    CHECK(IDirectDraw4_CreateSurface(dd, &sd, &s, NULL));
    return s;
}

static IDirectDrawSurface4 *make_z(int fmt)
{
    DDSURFACEDESC2 sd;
    IDirectDrawSurface4 *s = NULL;
    memset(&sd, 0, sizeof(sd));
    sd.dwSize = sizeof(sd);
    sd.dwFlags = DDSD_CAPS | DDSD_WIDTH | DDSD_HEIGHT | DDSD_PIXELFORMAT;
    sd.dwWidth = W;
    sd.dwHeight = H;
    sd.ddsCaps.dwCaps = DDSCAPS_ZBUFFER;
    sd.ddpfPixelFormat = zfmts[fmt];
    CHECK(IDirectDraw4_CreateSurface(dd, &sd, &s, NULL));
    return s;
}

static void set_viewport(IDirect3DViewport3 *v, DWORD x, DWORD y, DWORD w, DWORD h)
{
    D3DVIEWPORT2 v2;
    memset(&v2, 0, sizeof(v2));
    v2.dwSize = sizeof(v2);
    v2.dwX = x; v2.dwY = y; v2.dwWidth = w; v2.dwHeight = h;
    v2.dvClipX = -1.0f; v2.dvClipY = 1.0f;
    v2.dvClipWidth = 2.0f; v2.dvClipHeight = 2.0f;
    v2.dvMinZ = 0.0f; v2.dvMaxZ = 1.0f;
    CHECK(IDirect3DViewport3_SetViewport2(v, &v2));
}

/* A device on a new render target; zfmt < 0 means no Z buffer attached. */
static void make_device(int zfmt, IDirectDrawSurface4 **prt, IDirectDrawSurface4 **pz,
                        IDirect3DDevice3 **pdev, IDirect3DViewport3 **pvp)
{
    IDirectDrawSurface4 *r = make_rt(DDSCAPS_OFFSCREENPLAIN | DDSCAPS_3DDEVICE);
    IDirectDrawSurface4 *z = NULL;
    IDirect3DDevice3 *d = NULL;
    IDirect3DViewport3 *v = NULL;
    if (zfmt >= 0) {
        z = make_z(zfmt);
        CHECK(IDirectDrawSurface4_AddAttachedSurface(r, z));
    }
    CHECK(IDirect3D3_CreateDevice(d3d, &IID_IDirect3DHALDevice, r, &d, NULL));
    CHECK(IDirect3D3_CreateViewport(d3d, &v, NULL));
    CHECK(IDirect3DDevice3_AddViewport(d, v));
    set_viewport(v, 0, 0, W, H);
    CHECK(IDirect3DDevice3_SetCurrentViewport(d, v));
    *prt = r; *pz = z; *pdev = d; *pvp = v;
}

/* A fresh DirectDraw object (and IDirect3D3) per device: Wine allows only one
   Direct3D device per DirectDraw object at a time. */
static void open_ddraw(void)
{
    IDirectDraw *dd1 = NULL;
    CHECK(DirectDrawCreate(NULL, &dd1, NULL));
    CHECK(IDirectDraw_QueryInterface(dd1, &IID_IDirectDraw4, (void **)&dd));
    IDirectDraw_Release(dd1);
    CHECK(IDirectDraw4_SetCooperativeLevel(dd, hwnd, DDSCL_NORMAL));
    CHECK(IDirectDraw4_QueryInterface(dd, &IID_IDirect3D3, (void **)&d3d));
}

static void close_ddraw(void)
{
    IDirect3D3_Release(d3d); d3d = NULL;
    IDirectDraw4_Release(dd); dd = NULL;
}

static void release_device(IDirectDrawSurface4 *r, IDirectDrawSurface4 *z,
                           IDirect3DDevice3 *d, IDirect3DViewport3 *v)
{
    if (v) { if (d) IDirect3DDevice3_DeleteViewport(d, v); IDirect3DViewport3_Release(v); }
    if (d) IDirect3DDevice3_Release(d);
    if (z) IDirectDrawSurface4_Release(z);
    if (r) IDirectDrawSurface4_Release(r);
}

/* Every scene runs on new objects: a new DirectDraw, target, D24S8 Z buffer, device
   and viewport, so that no Lock happens before a scene's clears (under Wine 8 a
   Clear2 of ZBUFFER|STENCIL that follows a Lock of the Z surface writes stencil 0,
   and a later STENCIL-only Clear2 then works on a stale copy; see README). */
static void open_context(void)
{
    open_ddraw();
    make_device(pf_d24s8, &rt, &zs, &dev, &vp);
}

static void close_context(void)
{
    release_device(rt, zs, dev, vp);
    rt = zs = NULL; dev = NULL; vp = NULL;
    close_ddraw();
}

/* ---------------------------------------------------------------- state */

static void rs(D3DRENDERSTATETYPE s, DWORD v)
{
    HRESULT hr = IDirect3DDevice3_SetRenderState(dev, s, v);
    if (FAILED(hr)) die("SetRenderState", hr);
}

/* The defaults every scene starts from (set explicitly, not relying on the device). */
static void reset_states(void)
{
    rs(D3DRENDERSTATE_ZENABLE, D3DZB_TRUE);
    rs(D3DRENDERSTATE_ZFUNC, D3DCMP_LESSEQUAL);
    rs(D3DRENDERSTATE_ZWRITEENABLE, TRUE);
    rs(D3DRENDERSTATE_ZBIAS, 0);
    rs(D3DRENDERSTATE_CULLMODE, D3DCULL_NONE);
    rs(D3DRENDERSTATE_SHADEMODE, D3DSHADE_GOURAUD);
    rs(D3DRENDERSTATE_FILLMODE, D3DFILL_SOLID);
    rs(D3DRENDERSTATE_ALPHABLENDENABLE, FALSE);
    rs(D3DRENDERSTATE_SRCBLEND, D3DBLEND_ONE);
    rs(D3DRENDERSTATE_DESTBLEND, D3DBLEND_ZERO);
    rs(D3DRENDERSTATE_ALPHATESTENABLE, FALSE);
    rs(D3DRENDERSTATE_FOGENABLE, FALSE);
    rs(D3DRENDERSTATE_DITHERENABLE, FALSE);
    rs(D3DRENDERSTATE_SPECULARENABLE, FALSE);
    rs(D3DRENDERSTATE_STENCILENABLE, FALSE);
    rs(D3DRENDERSTATE_STENCILFAIL, D3DSTENCILOP_KEEP);
    rs(D3DRENDERSTATE_STENCILZFAIL, D3DSTENCILOP_KEEP);
    rs(D3DRENDERSTATE_STENCILPASS, D3DSTENCILOP_KEEP);
    rs(D3DRENDERSTATE_STENCILFUNC, D3DCMP_ALWAYS);
    rs(D3DRENDERSTATE_STENCILREF, 0);
    rs(D3DRENDERSTATE_STENCILMASK, 0xFFFFFFFF);
    rs(D3DRENDERSTATE_STENCILWRITEMASK, 0xFFFFFFFF);
    CHECK(IDirect3DDevice3_SetTexture(dev, 0, NULL));
}

/* "counting": the stencil counts how often each pixel was covered */
static void counting(void)
{
    rs(D3DRENDERSTATE_STENCILENABLE, TRUE);
    rs(D3DRENDERSTATE_STENCILFUNC, D3DCMP_ALWAYS);
    rs(D3DRENDERSTATE_STENCILPASS, D3DSTENCILOP_INCR);
    rs(D3DRENDERSTATE_STENCILZFAIL, D3DSTENCILOP_KEEP);
    rs(D3DRENDERSTATE_ZFUNC, D3DCMP_ALWAYS);
    rs(D3DRENDERSTATE_ZWRITEENABLE, FALSE);
}

static HRESULT clear_rect(DWORD flags, LONG x1, LONG y1, LONG x2, LONG y2,
                          DWORD color, float z, DWORD stencil)
{
    D3DRECT r;
    r.lX1 = x1; r.lY1 = y1; r.lX2 = x2; r.lY2 = y2;
    return IDirect3DViewport3_Clear2(vp, 1, &r, flags, color, z, stencil);
}

static void begin_scene(const char *name)
{
    open_context();
    reset_states();
    set_viewport(vp, 0, 0, W, H);
    CHECK(clear_rect(D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL,
                     0, 0, W, H, 0x00000000, 1.0f, 0));
    printf("scene %s\n", name);
}

/* ---------------------------------------------------------------- drawing */

static TLV tlv(float x, float y, float z, float rhw, DWORD c)
{
    TLV v;
    v.sx = x; v.sy = y; v.sz = z; v.rhw = rhw;
    v.color = c; v.specular = 0; v.tu = 0; v.tv = 0;
    return v;
}

static LV lv(float x, float y, float z, DWORD c)
{
    LV v;
    v.x = x; v.y = y; v.z = z; v.reserved = 0;
    v.color = c; v.specular = 0; v.tu = 0; v.tv = 0;
    return v;
}

static void draw_tl(D3DPRIMITIVETYPE type, TLV *v, DWORD n)
{
    HRESULT hr = IDirect3DDevice3_DrawPrimitive(dev, type, D3DFVF_TLVERTEX, v, n, 0);
    if (FAILED(hr)) die("DrawPrimitive(TL)", hr);
}

static void draw_l(D3DPRIMITIVETYPE type, LV *v, DWORD n)
{
    HRESULT hr = IDirect3DDevice3_DrawPrimitive(dev, type, D3DFVF_LVERTEX, v, n, 0);
    if (FAILED(hr)) die("DrawPrimitive(L)", hr);
}

/* Axis-aligned quad as a TRIANGLELIST of two triangles:
   (x0,y0) (x1,y0) (x0,y1)  and  (x1,y0) (x1,y1) (x0,y1). */
static void quad(float x0, float y0, float x1, float y1, float z, DWORD c)
{
    TLV v[6];
    v[0] = tlv(x0, y0, z, 1, c); v[1] = tlv(x1, y0, z, 1, c); v[2] = tlv(x0, y1, z, 1, c);
    v[3] = tlv(x1, y0, z, 1, c); v[4] = tlv(x1, y1, z, 1, c); v[5] = tlv(x0, y1, z, 1, c);
    draw_tl(D3DPT_TRIANGLELIST, v, 6);
}

static void tri(float x0, float y0, float x1, float y1, float x2, float y2, DWORD c)
{
    TLV v[3];
    v[0] = tlv(x0, y0, 0.5f, 1, c); v[1] = tlv(x1, y1, 0.5f, 1, c); v[2] = tlv(x2, y2, 0.5f, 1, c);
    draw_tl(D3DPT_TRIANGLELIST, v, 3);
}

/* ---------------------------------------------------------------- read back */

static void read_z(IDirectDrawSurface4 *z, DWORD *words)
{
    DDSURFACEDESC2 sd;
    int x, y;
    memset(&sd, 0, sizeof(sd));
    sd.dwSize = sizeof(sd);
    CHECK(IDirectDrawSurface4_Lock(z, NULL, &sd, DDLOCK_WAIT, NULL));
    for (y = 0; y < H; y++) {
        const DWORD *row = (const DWORD *)((const BYTE *)sd.lpSurface + y * sd.lPitch);
        for (x = 0; x < W; x++) words[y * W + x] = row[x];
    }
    CHECK(IDirectDrawSurface4_Unlock(z, NULL));
}

static void write_file(const char *scene, const char *kind, const void *data, size_t n)
{
    char path[MAX_PATH * 2];
    FILE *f;
    snprintf(path, sizeof(path), "%s\\%s_%s.bin", outdir, scene, kind);
    f = fopen(path, "wb");
    if (!f) { fprintf(stderr, "cannot write %s\n", path); ExitProcess(1); }
    fwrite(data, 1, n, f);
    fclose(f);
}

static void end_scene_dump(const char *scene)
{
    static DWORD words[W * H], depth[W * H], color[W * H];
    static BYTE stencil[W * H];
    DDSURFACEDESC2 sd;
    int i, x, y;

    read_z(zs, words);
    for (i = 0; i < W * H; i++) {
        if (zlayout == 1) { depth[i] = words[i] >> 8; stencil[i] = (BYTE)(words[i] & 0xFF); }
        else { depth[i] = words[i] & 0xFFFFFF; stencil[i] = (BYTE)(words[i] >> 24); }
    }
    memset(&sd, 0, sizeof(sd));
    sd.dwSize = sizeof(sd);
    CHECK(IDirectDrawSurface4_Lock(rt, NULL, &sd, DDLOCK_WAIT, NULL));
    for (y = 0; y < H; y++) {
        const DWORD *row = (const DWORD *)((const BYTE *)sd.lpSurface + y * sd.lPitch);
        for (x = 0; x < W; x++) color[y * W + x] = row[x] & 0x00FFFFFF;
    }
    CHECK(IDirectDrawSurface4_Unlock(rt, NULL));
    write_file(scene, "stencil", stencil, sizeof(stencil));
    write_file(scene, "depth", depth, sizeof(depth));
    write_file(scene, "color", color, sizeof(color));
    close_context();
}

/* ---------------------------------------------------------------- matrices */

static void mat_identity(D3DMATRIX *m)
{
    memset(m, 0, sizeof(*m));
    m->_11 = m->_22 = m->_33 = m->_44 = 1.0f;
}

static void mat_mul(D3DMATRIX *out, const D3DMATRIX *a, const D3DMATRIX *b)
{
    const float *pa = &a->_11, *pb = &b->_11;
    float r[16];
    int i, j, k;
    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++) {
            double s = 0;
            for (k = 0; k < 4; k++) s += (double)pa[i * 4 + k] * pb[k * 4 + j];
            r[i * 4 + j] = (float)s;
        }
    memcpy(&out->_11, r, sizeof(r));
}

/* row-vector rotations (v' = v M), left-handed, angle in degrees */
static void mat_rotx(D3DMATRIX *m, double deg)
{
    double a = deg * 3.14159265358979323846 / 180.0;
    mat_identity(m);
    m->_22 = (float)cos(a); m->_23 = (float)sin(a);
    m->_32 = (float)-sin(a); m->_33 = (float)cos(a);
}

static void mat_roty(D3DMATRIX *m, double deg)
{
    double a = deg * 3.14159265358979323846 / 180.0;
    mat_identity(m);
    m->_11 = (float)cos(a); m->_13 = (float)-sin(a);
    m->_31 = (float)sin(a); m->_33 = (float)cos(a);
}

static void mat_translate(D3DMATRIX *m, float x, float y, float z)
{
    mat_identity(m);
    m->_41 = x; m->_42 = y; m->_43 = z;
}

static void mat_perspective(D3DMATRIX *m)
{
    double fov = 60.0 * 3.14159265358979323846 / 180.0, aspect = 64.0 / 48.0;
    double zn = 1.0, zf = 10.0;
    double h = 1.0 / tan(fov / 2.0), w = h / aspect;
    memset(m, 0, sizeof(*m));
    m->_11 = (float)w;
    m->_22 = (float)h;
    m->_33 = (float)(zf / (zf - zn));
    m->_34 = 1.0f;
    m->_43 = (float)(-zn * zf / (zf - zn));
}

static void print_matrix(const char *name, const D3DMATRIX *m)
{
    const float *p = &m->_11;
    int i;
    fprintf(infof, "%s", name);
    for (i = 0; i < 16; i++) fprintf(infof, " %.9g", p[i]);
    fprintf(infof, "\n");
}

static void set_transform(D3DTRANSFORMSTATETYPE t, D3DMATRIX *m)
{
    CHECK(IDirect3DDevice3_SetTransform(dev, t, m));
}

/* A box's 8 corners: index bit 0 selects x1, bit 1 y1, bit 2 z1. */
static void box_corners(float c[8][3], float x0, float x1, float y0, float y1, float z0, float z1)
{
    int i;
    for (i = 0; i < 8; i++) {
        c[i][0] = (i & 1) ? x1 : x0;
        c[i][1] = (i & 2) ? y1 : y0;
        c[i][2] = (i & 4) ? z1 : z0;
    }
}

/* Faces as corner quads (a,b,c,d), wound clockwise seen from outside in D3D's
   left-handed space; each quad is drawn as triangles (a,b,c) and (a,c,d). */
static const int box_faces[6][4] = {
    {0, 2, 3, 1},   /* z = z0 (near side, -z) */
    {4, 5, 7, 6},   /* z = z1 (+z) */
    {0, 1, 5, 4},   /* y = y0 (-y, bottom) */
    {2, 6, 7, 3},   /* y = y1 (+y, top) */
    {0, 4, 6, 2},   /* x = x0 (-x) */
    {1, 3, 7, 5},   /* x = x1 (+x) */
};

/* 36 LVERTEX, face f coloured cols[f] */
static void box_triangles(LV *out, float c[8][3], const DWORD *cols)
{
    int f, n = 0;
    for (f = 0; f < 6; f++) {
        const int *q = box_faces[f];
        int order[6] = {q[0], q[1], q[2], q[0], q[2], q[3]};
        int k;
        for (k = 0; k < 6; k++) {
            int i = order[k];
            out[n++] = lv(c[i][0], c[i][1], c[i][2], cols[f]);
        }
    }
}

/* ---------------------------------------------------------------- scenes */

static void scene_fill_convention(void)
{
    TLV fan[10];
    static const float ring[9][2] = {
        {12, 12}, {20, 12}, {28, 12}, {28, 20}, {28, 28}, {20, 28}, {12, 28}, {12, 20}, {12, 12}};
    int i;
    begin_scene("fill_convention");
    counting();
    CHECK(IDirect3DDevice3_BeginScene(dev));
    /* (a) fan of 8 triangles around (20,20) */
    fan[0] = tlv(20, 20, 0.5f, 1, 0xFFFFFFFF);
    for (i = 0; i < 9; i++) fan[i + 1] = tlv(ring[i][0], ring[i][1], 0.5f, 1, 0xFFFFFFFF);
    draw_tl(D3DPT_TRIANGLEFAN, fan, 10);
    /* (b) integer quad and half-integer quad */
    quad(30, 5, 40, 15, 0.5f, 0xFFFFFFFF);
    quad(30.5f, 20.5f, 40.5f, 30.5f, 0.5f, 0xFFFFFFFF);
    /* (c) sliver with fractional coordinates */
    tri(45.25f, 2.0f, 62.75f, 3.5f, 46.125f, 40.0f, 0xFFFFFFFF);
    /* (d) quad y 40..46, x 2..20 split along the diagonal (2,40)-(20,46) */
    tri(2, 40, 20, 40, 20, 46, 0xFFFFFFFF);
    tri(2, 40, 20, 46, 2, 46, 0xFFFFFFFF);
    CHECK(IDirect3DDevice3_EndScene(dev));
    end_scene_dump("fill_convention");
}

static void scene_stencil_ops(void)
{
    static const DWORD prefill[3] = {0xFE, 0x81, 0x01};
    int r, k, op;
    begin_scene("stencil_ops");
    /* whole stencil 0x81, then the k = 0 and k = 2 sub-rows of each outcome row */
    CHECK(clear_rect(D3DCLEAR_STENCIL, 0, 0, W, H, 0, 1.0f, 0x81));
    for (r = 0; r < 3; r++)
        for (k = 0; k < 3; k += 2)
            CHECK(clear_rect(D3DCLEAR_STENCIL, 0, r * 15 + k * 5, W, r * 15 + k * 5 + 5,
                             0, 1.0f, prefill[k]));
    rs(D3DRENDERSTATE_STENCILENABLE, TRUE);
    rs(D3DRENDERSTATE_STENCILREF, 0x3C);
    rs(D3DRENDERSTATE_STENCILWRITEMASK, 0xFF);
    rs(D3DRENDERSTATE_ZWRITEENABLE, FALSE);
    CHECK(IDirect3DDevice3_BeginScene(dev));
    for (r = 0; r < 3; r++) {
        for (op = 1; op <= 8; op++) {
            rs(D3DRENDERSTATE_STENCILFAIL, D3DSTENCILOP_KEEP);
            rs(D3DRENDERSTATE_STENCILZFAIL, D3DSTENCILOP_KEEP);
            rs(D3DRENDERSTATE_STENCILPASS, D3DSTENCILOP_KEEP);
            if (r == 0) {         /* op as STENCILPASS */
                rs(D3DRENDERSTATE_STENCILFUNC, D3DCMP_ALWAYS);
                rs(D3DRENDERSTATE_ZFUNC, D3DCMP_ALWAYS);
                rs(D3DRENDERSTATE_STENCILPASS, op);
            } else if (r == 1) {  /* op as STENCILFAIL, stencil test NEVER */
                rs(D3DRENDERSTATE_STENCILFUNC, D3DCMP_NEVER);
                rs(D3DRENDERSTATE_ZFUNC, D3DCMP_ALWAYS);
                rs(D3DRENDERSTATE_STENCILFAIL, op);
            } else {              /* op as STENCILZFAIL, depth test NEVER */
                rs(D3DRENDERSTATE_STENCILFUNC, D3DCMP_ALWAYS);
                rs(D3DRENDERSTATE_ZFUNC, D3DCMP_NEVER);
                rs(D3DRENDERSTATE_STENCILZFAIL, op);
            }
            for (k = 0; k < 3; k++) {
                float x0 = (float)((op - 1) * 8), y0 = (float)(r * 15 + k * 5);
                quad(x0, y0, x0 + 6, y0 + 4, 0.5f, 0xFFFFFFFF);      /* A */
                quad(x0 + 2, y0 + 1, x0 + 8, y0 + 5, 0.5f, 0xFFFFFFFF); /* B */
            }
        }
    }
    CHECK(IDirect3DDevice3_EndScene(dev));
    end_scene_dump("stencil_ops");
}

static void scene_stencil_masks(void)
{
    static const DWORD vals[5] = {0x03, 0x13, 0x23, 0xFF, 0x00};
    static const DWORD funcs[3] = {D3DCMP_EQUAL, D3DCMP_LESS, D3DCMP_GREATER};
    static const DWORD ops[3] = {D3DSTENCILOP_REPLACE, D3DSTENCILOP_INVERT, D3DSTENCILOP_INCRSAT};
    int i, f, o;
    begin_scene("stencil_masks");
    /* columns of prefill: x 0..12, 12..24, 24..36, 36..48, 48..64 */
    for (i = 0; i < 5; i++)
        CHECK(clear_rect(D3DCLEAR_STENCIL, i * 12, 0, i == 4 ? W : i * 12 + 12, H,
                         0, 1.0f, vals[i]));
    rs(D3DRENDERSTATE_STENCILENABLE, TRUE);
    rs(D3DRENDERSTATE_STENCILREF, 0x13);
    rs(D3DRENDERSTATE_STENCILMASK, 0x0F);
    rs(D3DRENDERSTATE_STENCILWRITEMASK, 0xF0);
    rs(D3DRENDERSTATE_ZFUNC, D3DCMP_ALWAYS);
    rs(D3DRENDERSTATE_ZWRITEENABLE, FALSE);
    rs(D3DRENDERSTATE_STENCILFAIL, D3DSTENCILOP_KEEP);
    rs(D3DRENDERSTATE_STENCILZFAIL, D3DSTENCILOP_KEEP);
    CHECK(IDirect3DDevice3_BeginScene(dev));
    for (f = 0; f < 3; f++)
        for (o = 0; o < 3; o++) {
            int band = f * 3 + o;
            rs(D3DRENDERSTATE_STENCILFUNC, funcs[f]);
            rs(D3DRENDERSTATE_STENCILPASS, ops[o]);
            quad(0, (float)(band * 5), W, (float)(band * 5 + 5), 0.5f, 0xFFFFFFFF);
        }
    CHECK(IDirect3DDevice3_EndScene(dev));
    end_scene_dump("stencil_masks");
}

static void scene_clear_rects(void)
{
    D3DRECT r[3];
    HRESULT hr;
    begin_scene("clear_rects");
    set_viewport(vp, 8, 4, 40, 30);
    r[0].lX1 = 12; r[0].lY1 = 8;  r[0].lX2 = 20; r[0].lY2 = 16;   /* inside */
    r[1].lX1 = 40; r[1].lY1 = 28; r[1].lX2 = 60; r[1].lY2 = 44;   /* partly outside */
    r[2].lX1 = 30; r[2].lY1 = 10; r[2].lX2 = 24; r[2].lY2 = 20;   /* inverted, x1 > x2 */
    hr = IDirect3DViewport3_Clear2(vp, 3, r, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL,
                                   0x00336699, 0.5f, 0x77);
    rec("scene_clear_rects_Clear2_3rects", hr);
    rs(D3DRENDERSTATE_STENCILWRITEMASK, 0x0F);
    hr = clear_rect(D3DCLEAR_STENCIL, 8, 4, 48, 34, 0, 1.0f, 0xAA);
    rec("scene_clear_rects_Clear2_stencil_writemask0F", hr);
    rs(D3DRENDERSTATE_STENCILWRITEMASK, 0xFFFFFFFF);
    end_scene_dump("clear_rects");
}

/* the same three-rect Clear2 without the second (masked) stencil clear */
static void scene_clear_rects_only(void)
{
    D3DRECT r[3];
    begin_scene("clear_rects_only");
    set_viewport(vp, 8, 4, 40, 30);
    r[0].lX1 = 12; r[0].lY1 = 8;  r[0].lX2 = 20; r[0].lY2 = 16;
    r[1].lX1 = 40; r[1].lY1 = 28; r[1].lX2 = 60; r[1].lY2 = 44;
    r[2].lX1 = 30; r[2].lY1 = 10; r[2].lX2 = 24; r[2].lY2 = 20;
    CHECK(IDirect3DViewport3_Clear2(vp, 3, r, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL,
                                    0x00336699, 0.5f, 0x77));
    end_scene_dump("clear_rects_only");
}

/* STENCILWRITEMASK and Clear2 after drawing: stencil 0x66 by a first Clear2, a draw
   through the stencil (INCR where a quad covers x 0..32), then STENCILWRITEMASK 0x0F
   and a STENCIL Clear2 to 0xAA of the rect x 16..48, y 8..40 */
static void scene_clear_writemask_after_draw(void)
{
    begin_scene("clear_writemask_after_draw");
    CHECK(clear_rect(D3DCLEAR_STENCIL, 0, 0, W, H, 0, 1.0f, 0x66));
    counting();
    CHECK(IDirect3DDevice3_BeginScene(dev));
    quad(0, 0, 32, H, 0.5f, 0xFFFFFFFF);
    CHECK(IDirect3DDevice3_EndScene(dev));
    rs(D3DRENDERSTATE_STENCILWRITEMASK, 0x0F);
    rec("scene_clear_writemask_after_draw_Clear2", clear_rect(D3DCLEAR_STENCIL, 16, 8, 48, 40, 0, 1.0f, 0xAA));
    rs(D3DRENDERSTATE_STENCILWRITEMASK, 0xFFFFFFFF);
    end_scene_dump("clear_writemask_after_draw");
}

static void scene_zbias(void)
{
    begin_scene("zbias");
    CHECK(IDirect3DDevice3_BeginScene(dev));
    /* 1: ZBIAS 0, ZFUNC LESSEQUAL, writes depth 0.5 */
    quad(0, 0, W, H, 0.5f, 0xFFFF0000);
    /* 2: coplanar, ZBIAS 8, ZFUNC LESS, stencil REPLACE ref 1 where it passes */
    rs(D3DRENDERSTATE_ZBIAS, 8);
    rs(D3DRENDERSTATE_ZFUNC, D3DCMP_LESS);
    rs(D3DRENDERSTATE_STENCILENABLE, TRUE);
    rs(D3DRENDERSTATE_STENCILPASS, D3DSTENCILOP_REPLACE);
    rs(D3DRENDERSTATE_STENCILREF, 1);
    quad(0, 0, W, H, 0.5f, 0xFF00FF00);
    /* 3: right half only, ZBIAS 16, ZFUNC ALWAYS, no stencil */
    rs(D3DRENDERSTATE_STENCILENABLE, FALSE);
    rs(D3DRENDERSTATE_ZBIAS, 16);
    rs(D3DRENDERSTATE_ZFUNC, D3DCMP_ALWAYS);
    quad(32, 0, W, H, 0.5f, 0xFF0000FF);
    CHECK(IDirect3DDevice3_EndScene(dev));
    end_scene_dump("zbias");
}

/* depth written under ZBIAS 0, 1, 8, 16: flat (sz 0.5) left half, sloped right half */
static void scene_zbias_offsets(void)
{
    static const DWORD bias[4] = {0, 1, 8, 16};
    int b;
    begin_scene("zbias_offsets");
    rs(D3DRENDERSTATE_ZFUNC, D3DCMP_ALWAYS);
    CHECK(IDirect3DDevice3_BeginScene(dev));
    for (b = 0; b < 4; b++) {
        float y0 = (float)(b * 12), y1 = (float)(b * 12 + 12);
        TLV v[6];
        rs(D3DRENDERSTATE_ZBIAS, bias[b]);
        quad(0, y0, 32, y1, 0.5f, 0xFFFFFFFF);
        /* sloped: sz 0.25 at x = 32, 0.75 at x = 64 */
        v[0] = tlv(32, y0, 0.25f, 1, 0xFFFFFFFF); v[1] = tlv(64, y0, 0.75f, 1, 0xFFFFFFFF);
        v[2] = tlv(32, y1, 0.25f, 1, 0xFFFFFFFF);
        v[3] = tlv(64, y0, 0.75f, 1, 0xFFFFFFFF); v[4] = tlv(64, y1, 0.75f, 1, 0xFFFFFFFF);
        v[5] = tlv(32, y1, 0.25f, 1, 0xFFFFFFFF);
        draw_tl(D3DPT_TRIANGLELIST, v, 6);
    }
    CHECK(IDirect3DDevice3_EndScene(dev));
    end_scene_dump("zbias_offsets");
}

static void scene_depth_values(void)
{
    static const float zs_[8] = {0.0f, 0.123f, 0.25f, 0.5f, 0.75f, 0.777f, 0.999f, 1.0f};
    TLV v[6];
    int i;
    begin_scene("depth_values");
    rs(D3DRENDERSTATE_ZFUNC, D3DCMP_ALWAYS);
    CHECK(IDirect3DDevice3_BeginScene(dev));
    /* top-left quad x 0..32, y 0..24, rhw 1; corner sz TL 0, TR 1, BL 0.123, BR 0.777;
       colours TL red, TR green, BL blue, BR white; triangles (TL,TR,BL) (TR,BR,BL) */
    v[0] = tlv(0, 0, 0.0f, 1.0f, 0xFFFF0000);
    v[1] = tlv(32, 0, 1.0f, 1.0f, 0xFF00FF00);
    v[2] = tlv(0, 24, 0.123f, 1.0f, 0xFF0000FF);
    v[3] = v[1];
    v[4] = tlv(32, 24, 0.777f, 1.0f, 0xFFFFFFFF);
    v[5] = v[2];
    draw_tl(D3DPT_TRIANGLELIST, v, 6);
    /* top-right quad x 32..64: same sz and colours, rhw TL 0.5, TR 1, BL 2, BR 1 */
    v[0] = tlv(32, 0, 0.0f, 0.5f, 0xFFFF0000);
    v[1] = tlv(64, 0, 1.0f, 1.0f, 0xFF00FF00);
    v[2] = tlv(32, 24, 0.123f, 2.0f, 0xFF0000FF);
    v[3] = v[1];
    v[4] = tlv(64, 24, 0.777f, 1.0f, 0xFFFFFFFF);
    v[5] = v[2];
    draw_tl(D3DPT_TRIANGLELIST, v, 6);
    /* bottom: 8 columns of constant sz; y 24..36 rhw 1, y 36..48 rhw 0.5 left / 2 right */
    for (i = 0; i < 8; i++) {
        float x0 = (float)(i * 8), x1 = (float)(i * 8 + 8), z = zs_[i];
        quad(x0, 24, x1, 36, z, 0xFFFFFFFF);
        v[0] = tlv(x0, 36, z, 0.5f, 0xFFFFFFFF); v[1] = tlv(x1, 36, z, 2.0f, 0xFFFFFFFF);
        v[2] = tlv(x0, 48, z, 0.5f, 0xFFFFFFFF);
        v[3] = v[1]; v[4] = tlv(x1, 48, z, 2.0f, 0xFFFFFFFF); v[5] = v[2];
        draw_tl(D3DPT_TRIANGLELIST, v, 6);
    }
    CHECK(IDirect3DDevice3_EndScene(dev));
    end_scene_dump("depth_values");
}

static void scene_transformed(void)
{
    static const DWORD cols[6] = {0xFFFF0000, 0xFF00FF00, 0xFF0000FF, 0xFFFFFF00, 0xFF00FFFF, 0xFFFF00FF};
    D3DMATRIX a, b, world, view, proj, ident;
    float c[8][3];
    LV cube[36], t[6];
    begin_scene("transformed");
    mat_roty(&a, 30.0); mat_rotx(&b, 20.0); mat_mul(&world, &a, &b);
    mat_translate(&view, 0, 0, 5);
    mat_perspective(&proj);
    mat_identity(&ident);
    print_matrix("transformed_WORLD_cube", &world);
    print_matrix("transformed_VIEW", &view);
    print_matrix("PROJECTION", &proj);
    set_transform(D3DTRANSFORMSTATE_WORLD, &world);
    set_transform(D3DTRANSFORMSTATE_VIEW, &view);
    set_transform(D3DTRANSFORMSTATE_PROJECTION, &proj);
    box_corners(c, -1, 1, -1, 1, -1, 1);
    box_triangles(cube, c, cols);
    /* draw 1: cube, counting with ZFUNC LESSEQUAL, ZWRITEENABLE TRUE */
    counting();
    rs(D3DRENDERSTATE_ZFUNC, D3DCMP_LESSEQUAL);
    rs(D3DRENDERSTATE_ZWRITEENABLE, TRUE);
    CHECK(IDirect3DDevice3_BeginScene(dev));
    draw_l(D3DPT_TRIANGLELIST, cube, 36);
    /* draw 2: two intersecting triangles, WORLD identity, ZFUNC LESS,
       STENCILPASS REPLACE (ref 0x80), STENCILZFAIL INCR */
    set_transform(D3DTRANSFORMSTATE_WORLD, &ident);
    rs(D3DRENDERSTATE_ZFUNC, D3DCMP_LESS);
    rs(D3DRENDERSTATE_STENCILPASS, D3DSTENCILOP_REPLACE);
    rs(D3DRENDERSTATE_STENCILREF, 0x80);
    rs(D3DRENDERSTATE_STENCILZFAIL, D3DSTENCILOP_INCR);
    t[0] = lv(-2.5f, -2.0f, 0.0f, 0xFF808080);
    t[1] = lv(0.0f, 2.0f, 0.0f, 0xFF808080);
    t[2] = lv(2.5f, -2.0f, 0.0f, 0xFF808080);
    t[3] = lv(-2.5f, 1.5f, -1.5f, 0xFF404040);
    t[4] = lv(2.5f, 1.5f, -1.5f, 0xFF404040);
    t[5] = lv(0.0f, -2.0f, 1.5f, 0xFF404040);
    draw_l(D3DPT_TRIANGLELIST, t, 6);
    CHECK(IDirect3DDevice3_EndScene(dev));
    end_scene_dump("transformed");
}

static void scene_culling(void)
{
    static const DWORD modes[3] = {D3DCULL_NONE, D3DCULL_CW, D3DCULL_CCW};
    int i;
    begin_scene("culling");
    counting();
    CHECK(IDirect3DDevice3_BeginScene(dev));
    for (i = 0; i < 3; i++) {
        float x0 = (float)(i * 21 + 1);
        rs(D3DRENDERSTATE_CULLMODE, modes[i]);
        /* clockwise on screen (y down) */
        tri(x0, 2, x0 + 18, 2, x0, 20, 0xFFFFFFFF);
        /* counterclockwise on screen */
        tri(x0, 26, x0, 44, x0 + 18, 26, 0xFFFFFFFF);
    }
    CHECK(IDirect3DDevice3_EndScene(dev));
    end_scene_dump("culling");
}

static void scene_strip_fan_lists(void)
{
    TLV v[16];
    WORD idx[15] = {0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4, 0, 1, 4};
    HRESULT hr;
    const DWORD c = 0xFFFFFFFF;
    begin_scene("strip_fan_lists");
    counting();
    CHECK(IDirect3DDevice3_BeginScene(dev));
    /* TRIANGLESTRIP, 6 vertices, 4 triangles */
    v[0] = tlv(2, 2, 0.5f, 1, c);  v[1] = tlv(4, 16, 0.5f, 1, c);
    v[2] = tlv(12, 3, 0.5f, 1, c); v[3] = tlv(14, 15, 0.5f, 1, c);
    v[4] = tlv(24, 2, 0.5f, 1, c); v[5] = tlv(29, 16, 0.5f, 1, c);
    draw_tl(D3DPT_TRIANGLESTRIP, v, 6);
    /* TRIANGLEFAN, centre + 5, 4 triangles */
    v[0] = tlv(48, 9, 0.5f, 1, c);
    v[1] = tlv(36, 2, 0.5f, 1, c);  v[2] = tlv(60, 2, 0.5f, 1, c);
    v[3] = tlv(62, 14, 0.5f, 1, c); v[4] = tlv(46, 17, 0.5f, 1, c);
    v[5] = tlv(34, 12, 0.5f, 1, c);
    draw_tl(D3DPT_TRIANGLEFAN, v, 6);
    /* TRIANGLELIST, two overlapping triangles */
    v[0] = tlv(2, 20, 0.5f, 1, c);  v[1] = tlv(28, 20, 0.5f, 1, c); v[2] = tlv(2, 34, 0.5f, 1, c);
    v[3] = tlv(10, 22, 0.5f, 1, c); v[4] = tlv(30, 34, 0.5f, 1, c); v[5] = tlv(4, 34, 0.5f, 1, c);
    draw_tl(D3DPT_TRIANGLELIST, v, 6);
    /* DrawIndexedPrimitive TRIANGLELIST, 5 vertices, 15 indices (last triangle repeats the first) */
    v[0] = tlv(34, 20, 0.5f, 1, c); v[1] = tlv(62, 20, 0.5f, 1, c);
    v[2] = tlv(62, 34, 0.5f, 1, c); v[3] = tlv(34, 34, 0.5f, 1, c);
    v[4] = tlv(48, 27, 0.5f, 1, c);
    hr = IDirect3DDevice3_DrawIndexedPrimitive(dev, D3DPT_TRIANGLELIST, D3DFVF_TLVERTEX, v, 5, idx, 15, 0);
    if (FAILED(hr)) die("DrawIndexedPrimitive", hr);
    /* LINELIST: horizontal at integer y, horizontal at half-integer y, vertical, diagonal */
    v[0] = tlv(2, 37, 0.5f, 1, c);    v[1] = tlv(12, 37, 0.5f, 1, c);
    v[2] = tlv(2, 39.5f, 0.5f, 1, c); v[3] = tlv(12, 39.5f, 0.5f, 1, c);
    v[4] = tlv(14, 37, 0.5f, 1, c);   v[5] = tlv(14, 46, 0.5f, 1, c);
    v[6] = tlv(16, 37, 0.5f, 1, c);   v[7] = tlv(25, 46, 0.5f, 1, c);
    draw_tl(D3DPT_LINELIST, v, 8);
    /* LINESTRIP: closed square outline */
    v[0] = tlv(30, 38, 0.5f, 1, c); v[1] = tlv(40, 38, 0.5f, 1, c);
    v[2] = tlv(40, 46, 0.5f, 1, c); v[3] = tlv(30, 46, 0.5f, 1, c);
    v[4] = tlv(30, 38, 0.5f, 1, c);
    draw_tl(D3DPT_LINESTRIP, v, 5);
    /* POINTLIST */
    v[0] = tlv(44, 38, 0.5f, 1, c);        v[1] = tlv(46.5f, 40.5f, 0.5f, 1, c);
    v[2] = tlv(50, 42, 0.5f, 1, c);        v[3] = tlv(52.25f, 44.75f, 0.5f, 1, c);
    v[4] = tlv(55.5f, 38.5f, 0.5f, 1, c);  v[5] = tlv(58, 46, 0.5f, 1, c);
    v[6] = tlv(60.75f, 40.25f, 0.5f, 1, c); v[7] = tlv(50, 42, 0.5f, 1, c);
    draw_tl(D3DPT_POINTLIST, v, 8);
    CHECK(IDirect3DDevice3_EndScene(dev));
    end_scene_dump("strip_fan_lists");
}

/* LINELIST segments in 8 directions, each alone in an 8-pixel cell, so the lit pixels
   of every segment (first / last pixel) can be read without overlaps */
static void scene_line_directions(void)
{
    static const int dir8[8][2] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}};
    static const int steep[8][2] = {{3, 1}, {1, 3}, {-1, 3}, {-3, 1}, {-3, -1}, {-1, -3}, {1, -3}, {3, -1}};
    TLV v[2];
    int row, i;
    begin_scene("line_directions");
    counting();
    CHECK(IDirect3DDevice3_BeginScene(dev));
    for (row = 0; row < 3; row++)
        for (i = 0; i < 8; i++) {
            /* row 0: (c - 3d) -> (c + 3d), centre (8i+4, 8), integer endpoints;
               row 1: the same shifted by (+0.5, +0.5), centre (8i+4.5, 24.5);
               row 2: (c - s) -> (c + s) with s a 3:1 slope, centre (8i+4, 40) */
            float cx = (float)(i * 8 + 4), cy, dx, dy;
            if (row == 0) { cy = 8; dx = 3.0f * dir8[i][0]; dy = 3.0f * dir8[i][1]; }
            else if (row == 1) { cx += 0.5f; cy = 24.5f; dx = 3.0f * dir8[i][0]; dy = 3.0f * dir8[i][1]; }
            else { cy = 40; dx = (float)steep[i][0]; dy = (float)steep[i][1]; }
            v[0] = tlv(cx - dx, cy - dy, 0.5f, 1, 0xFFFFFFFF);
            v[1] = tlv(cx + dx, cy + dy, 0.5f, 1, 0xFFFFFFFF);
            draw_tl(D3DPT_LINELIST, v, 2);
        }
    CHECK(IDirect3DDevice3_EndScene(dev));
    end_scene_dump("line_directions");
}

static void scene_shadow_volume(void)
{
    D3DMATRIX a, b, view, proj, ident, boxworld;
    float c[8][3];
    static const DWORD cols[6] = {0xFFFFFFFF, 0xFFFFFFFF, 0xFFFFFFFF, 0xFFFFFFFF, 0xFFFFFFFF, 0xFFFFFFFF};
    LV box[36], floor_[6];
    begin_scene("shadow_volume");
    mat_rotx(&a, -30.0); mat_translate(&b, 0, 0, 6); mat_mul(&view, &a, &b);
    mat_perspective(&proj);
    mat_identity(&ident);
    mat_roty(&boxworld, 25.0);
    print_matrix("shadow_volume_VIEW", &view);
    print_matrix("shadow_volume_WORLD_box", &boxworld);
    set_transform(D3DTRANSFORMSTATE_VIEW, &view);
    set_transform(D3DTRANSFORMSTATE_PROJECTION, &proj);
    set_transform(D3DTRANSFORMSTATE_WORLD, &ident);
    /* floor y = -1, x -4..4, z -2..4, drawn with depth (LESSEQUAL, write), no stencil */
    floor_[0] = lv(-4, -1, -2, 0xFF808080); floor_[1] = lv(-4, -1, 4, 0xFF808080);
    floor_[2] = lv(4, -1, 4, 0xFF808080);
    floor_[3] = lv(-4, -1, -2, 0xFF808080); floor_[4] = lv(4, -1, 4, 0xFF808080);
    floor_[5] = lv(4, -1, -2, 0xFF808080);
    CHECK(IDirect3DDevice3_BeginScene(dev));
    draw_l(D3DPT_TRIANGLELIST, floor_, 6);
    /* box x -1..1, y -2..0.5, z -1..1 under WORLD RotY(25) */
    set_transform(D3DTRANSFORMSTATE_WORLD, &boxworld);
    box_corners(c, -1, 1, -2, 0.5f, -1, 1);
    box_triangles(box, c, cols);
    rs(D3DRENDERSTATE_ZWRITEENABLE, FALSE);
    rs(D3DRENDERSTATE_ZFUNC, D3DCMP_LESSEQUAL);
    rs(D3DRENDERSTATE_ALPHABLENDENABLE, TRUE);      /* no colour change: ZERO, ONE */
    rs(D3DRENDERSTATE_SRCBLEND, D3DBLEND_ZERO);
    rs(D3DRENDERSTATE_DESTBLEND, D3DBLEND_ONE);
    rs(D3DRENDERSTATE_STENCILENABLE, TRUE);
    rs(D3DRENDERSTATE_STENCILFUNC, D3DCMP_ALWAYS);
    rs(D3DRENDERSTATE_STENCILZFAIL, D3DSTENCILOP_KEEP);
    rs(D3DRENDERSTATE_CULLMODE, D3DCULL_CCW);       /* front faces (CW on screen) */
    rs(D3DRENDERSTATE_STENCILPASS, D3DSTENCILOP_INCR);
    draw_l(D3DPT_TRIANGLELIST, box, 36);
    rs(D3DRENDERSTATE_CULLMODE, D3DCULL_CW);        /* back faces */
    rs(D3DRENDERSTATE_STENCILPASS, D3DSTENCILOP_DECR);
    draw_l(D3DPT_TRIANGLELIST, box, 36);
    CHECK(IDirect3DDevice3_EndScene(dev));
    end_scene_dump("shadow_volume");
}

/* ---------------------------------------------------------------- HRESULTs */

static const char *rs_names[60] = {
    "", "TEXTUREHANDLE", "ANTIALIAS", "TEXTUREADDRESS", "TEXTUREPERSPECTIVE", "WRAPU",
    "WRAPV", "ZENABLE", "FILLMODE", "SHADEMODE", "LINEPATTERN", "MONOENABLE", "ROP2",
    "PLANEMASK", "ZWRITEENABLE", "ALPHATESTENABLE", "LASTPIXEL", "TEXTUREMAG",
    "TEXTUREMIN", "SRCBLEND", "DESTBLEND", "TEXTUREMAPBLEND", "CULLMODE", "ZFUNC",
    "ALPHAREF", "ALPHAFUNC", "DITHERENABLE", "ALPHABLENDENABLE", "FOGENABLE",
    "SPECULARENABLE", "ZVISIBLE", "SUBPIXEL", "SUBPIXELX", "STIPPLEDALPHA", "FOGCOLOR",
    "FOGTABLEMODE", "FOGTABLESTART", "FOGTABLEEND", "FOGTABLEDENSITY", "STIPPLEENABLE",
    "EDGEANTIALIAS", "COLORKEYENABLE", "OLDALPHABLENDENABLE", "BORDERCOLOR",
    "TEXTUREADDRESSU", "TEXTUREADDRESSV", "MIPMAPLODBIAS", "ZBIAS", "RANGEFOGENABLE",
    "ANISOTROPY", "FLUSHBATCH", "TRANSLUCENTSORTINDEPENDENT", "STENCILENABLE",
    "STENCILFAIL", "STENCILZFAIL", "STENCILPASS", "STENCILFUNC", "STENCILREF",
    "STENCILMASK", "STENCILWRITEMASK"};

static void hresult_tests(void)
{
    IDirectDrawSurface4 *r, *z, *r2, *z2, *att = NULL, *plain;
    IDirect3DDevice3 *d, *d2 = NULL;
    IDirect3DViewport3 *v;
    DDSURFACEDESC2 sd;
    DDSCAPS2 caps;
    D3DVIEWPORT2 v2;
    D3DRECT rr;
    TLV t[3];
    DWORD val;
    HRESULT hr;
    char name[96];
    int i;

    rr.lX1 = 0; rr.lY1 = 0; rr.lX2 = W; rr.lY2 = H;

    /* device with a D24S8 Z buffer, fresh: defaults first */
    open_ddraw();
    make_device(pf_d24s8, &r, &z, &d, &v);
    for (i = 1; i <= 59; i++) {
        val = 0xDEADBEEF;
        hr = IDirect3DDevice3_GetRenderState(d, (D3DRENDERSTATETYPE)i, &val);
        snprintf(name, sizeof(name), "default_rs_%02d_%s", i, rs_names[i]);
        fprintf(hrf, "%s 0x%08lx\n", name, (unsigned long)val);
        if (hr != D3D_OK) {
            snprintf(name, sizeof(name), "default_rs_%02d_%s_hr", i, rs_names[i]);
            rec(name, hr);
        }
    }
    fflush(hrf);

    rec("SetRenderState_0", IDirect3DDevice3_SetRenderState(d, (D3DRENDERSTATETYPE)0, 0));
    rec("SetRenderState_255", IDirect3DDevice3_SetRenderState(d, (D3DRENDERSTATETYPE)255, 0));
    rec("SetRenderState_256", IDirect3DDevice3_SetRenderState(d, (D3DRENDERSTATETYPE)256, 0));
    val = 0xDEADBEEF;
    rec("GetRenderState_256", IDirect3DDevice3_GetRenderState(d, (D3DRENDERSTATETYPE)256, &val));
    fprintf(hrf, "GetRenderState_256_value 0x%08lx\n", (unsigned long)val);
    val = 0xDEADBEEF;
    rec("GetRenderState_0", IDirect3DDevice3_GetRenderState(d, (D3DRENDERSTATETYPE)0, &val));
    fprintf(hrf, "GetRenderState_0_value 0x%08lx\n", (unsigned long)val);

    t[0] = tlv(0, 0, 0.5f, 1, 0xFFFFFFFF); t[1] = tlv(10, 0, 0.5f, 1, 0xFFFFFFFF);
    t[2] = tlv(0, 10, 0.5f, 1, 0xFFFFFFFF);
    rec("DrawPrimitive_outside_scene",
        IDirect3DDevice3_DrawPrimitive(d, D3DPT_TRIANGLELIST, D3DFVF_TLVERTEX, t, 3, 0));
    rec("EndScene_without_BeginScene", IDirect3DDevice3_EndScene(d));
    rec("BeginScene_1", IDirect3DDevice3_BeginScene(d));
    rec("BeginScene_2", IDirect3DDevice3_BeginScene(d));
    rec("DrawPrimitive_type0",
        IDirect3DDevice3_DrawPrimitive(d, (D3DPRIMITIVETYPE)0, D3DFVF_TLVERTEX, t, 3, 0));
    rec("DrawPrimitive_type7",
        IDirect3DDevice3_DrawPrimitive(d, (D3DPRIMITIVETYPE)7, D3DFVF_TLVERTEX, t, 3, 0));
    rec("EndScene_1", IDirect3DDevice3_EndScene(d));
    rec("EndScene_2", IDirect3DDevice3_EndScene(d));

    rec("Clear2_count0_rectsNULL",
        IDirect3DViewport3_Clear2(v, 0, NULL, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL, 0, 1.0f, 0));
    rec("Clear2_count1_rectsNULL",
        IDirect3DViewport3_Clear2(v, 1, NULL, D3DCLEAR_TARGET, 0, 1.0f, 0));
    rec("Clear2_flags0", IDirect3DViewport3_Clear2(v, 1, &rr, 0, 0, 1.0f, 0));

    memset(&v2, 0, sizeof(v2));
    v2.dwSize = 0; v2.dwWidth = W; v2.dwHeight = H;
    v2.dvClipX = -1; v2.dvClipY = 1; v2.dvClipWidth = 2; v2.dvClipHeight = 2; v2.dvMaxZ = 1;
    rec("SetViewport2_dwSize0", IDirect3DViewport3_SetViewport2(v, &v2));
    v2.dwSize = sizeof(v2) + 4;
    rec("SetViewport2_dwSize48", IDirect3DViewport3_SetViewport2(v, &v2));
    v2.dwSize = sizeof(v2) - 4;
    rec("SetViewport2_dwSize40", IDirect3DViewport3_SetViewport2(v, &v2));
    v2.dwSize = sizeof(v2);
    rec("SetViewport2_dwSize44_ok", IDirect3DViewport3_SetViewport2(v, &v2));

    /* Lock / Unlock on the render target */
    memset(&sd, 0, sizeof(sd)); sd.dwSize = sizeof(sd);
    rec("Lock_1", IDirectDrawSurface4_Lock(r, NULL, &sd, DDLOCK_WAIT, NULL));
    memset(&sd, 0, sizeof(sd)); sd.dwSize = sizeof(sd);
    rec("Lock_2_second", IDirectDrawSurface4_Lock(r, NULL, &sd, DDLOCK_WAIT, NULL));
    rec("Unlock_1", IDirectDrawSurface4_Unlock(r, NULL));
    rec("Unlock_not_locked", IDirectDrawSurface4_Unlock(r, NULL));

    /* attachment on new surfaces */
    r2 = make_rt(DDSCAPS_OFFSCREENPLAIN | DDSCAPS_3DDEVICE);
    z2 = make_z(pf_d24s8);
    memset(&caps, 0, sizeof(caps)); caps.dwCaps = DDSCAPS_ZBUFFER;
    rec("GetAttachedSurface_ZBUFFER_none_attached", IDirectDrawSurface4_GetAttachedSurface(r2, &caps, &att));
    if (att) { IDirectDrawSurface4_Release(att); att = NULL; }
    rec("AddAttachedSurface_z_1", IDirectDrawSurface4_AddAttachedSurface(r2, z2));
    rec("AddAttachedSurface_z_2_twice", IDirectDrawSurface4_AddAttachedSurface(r2, z2));
    rec("AddAttachedSurface_z_to_itself", IDirectDrawSurface4_AddAttachedSurface(z2, z2));
    rec("AddAttachedSurface_rt_to_itself", IDirectDrawSurface4_AddAttachedSurface(r2, r2));
    rec("GetAttachedSurface_ZBUFFER_attached", IDirectDrawSurface4_GetAttachedSurface(r2, &caps, &att));
    if (att) { IDirectDrawSurface4_Release(att); att = NULL; }
    rec("DeleteAttachedSurface_1", IDirectDrawSurface4_DeleteAttachedSurface(r2, 0, z2));
    rec("DeleteAttachedSurface_2_twice", IDirectDrawSurface4_DeleteAttachedSurface(r2, 0, z2));

    /* CreateSurface with dwSize 0 */
    memset(&sd, 0, sizeof(sd));
    sd.dwSize = 0;
    sd.dwFlags = DDSD_CAPS | DDSD_WIDTH | DDSD_HEIGHT;
    sd.dwWidth = W; sd.dwHeight = H;
    sd.ddsCaps.dwCaps = DDSCAPS_OFFSCREENPLAIN;
    att = NULL;
    rec("CreateSurface_dwSize0", IDirectDraw4_CreateSurface(dd, &sd, &att, NULL));
    if (att) { IDirectDrawSurface4_Release(att); att = NULL; }

    rec("EnumZBufferFormats_NULL_callback",
        IDirect3D3_EnumZBufferFormats(d3d, &IID_IDirect3DHALDevice, NULL, NULL));

    /* CreateDevice on a plain offscreen surface: release the device first, as Wine
       refuses a second device per DirectDraw object whatever the surface */
    release_device(r, z, d, v);
    plain = make_rt(DDSCAPS_OFFSCREENPLAIN);
    rec("CreateDevice_no_3DDEVICE_caps",
        IDirect3D3_CreateDevice(d3d, &IID_IDirect3DHALDevice, plain, &d2, NULL));
    if (d2) { IDirect3DDevice3_Release(d2); d2 = NULL; }
    IDirectDrawSurface4_Release(plain);
    /* second device while one exists (Wine-specific limit) */
    make_device(pf_d24s8, &r, &z, &d, &v);
    {
        IDirectDrawSurface4 *r5 = make_rt(DDSCAPS_OFFSCREENPLAIN | DDSCAPS_3DDEVICE);
        rec("CreateDevice_second_on_same_ddraw",
            IDirect3D3_CreateDevice(d3d, &IID_IDirect3DHALDevice, r5, &d2, NULL));
        if (d2) { IDirect3DDevice3_Release(d2); d2 = NULL; }
        IDirectDrawSurface4_Release(r5);
    }
    release_device(r, z, d, v);
    IDirectDrawSurface4_Release(z2);
    IDirectDrawSurface4_Release(r2);
    close_ddraw();

    /* Clear2 STENCIL on a device whose Z buffer is D16 */
    if (pf_d16 >= 0) {
        open_ddraw();
        make_device(pf_d16, &r, &z, &d, &v);
        rec("Clear2_STENCIL_on_D16", IDirect3DViewport3_Clear2(v, 1, &rr, D3DCLEAR_STENCIL, 0, 1.0f, 0x12));
        rec("Clear2_ZBUFFER_STENCIL_on_D16", IDirect3DViewport3_Clear2(v, 1, &rr, D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL, 0, 1.0f, 0x12));
        rec("Clear2_ZBUFFER_on_D16", IDirect3DViewport3_Clear2(v, 1, &rr, D3DCLEAR_ZBUFFER, 0, 1.0f, 0));
        release_device(r, z, d, v);
        close_ddraw();
    }

    /* ZENABLE on a device created with no Z buffer */
    open_ddraw();
    make_device(-1, &r, &z, &d, &v);
    val = 0xDEADBEEF;
    hr = IDirect3DDevice3_GetRenderState(d, D3DRENDERSTATE_ZENABLE, &val);
    rec("GetRenderState_ZENABLE_noZ_hr", hr);
    fprintf(hrf, "GetRenderState_ZENABLE_noZ_value 0x%08lx\n", (unsigned long)val);
    rec("Clear2_ZBUFFER_on_noZ", IDirect3DViewport3_Clear2(v, 1, &rr, D3DCLEAR_ZBUFFER, 0, 1.0f, 0));
    rec("Clear2_STENCIL_on_noZ", IDirect3DViewport3_Clear2(v, 1, &rr, D3DCLEAR_STENCIL, 0, 1.0f, 0));
    release_device(r, z, d, v);
    close_ddraw();
    fflush(hrf);
}

/* Lock layout of the D24S8 surface, on its own device: clear, Lock, look at the word */
static void lock_probe(void)
{
    static const struct { float z; DWORD s; } probes[4] = {
        {0.25f, 0x5A}, {1.0f, 0xC3}, {0.0f, 0xFF}, {0.5f, 0x01}};
    DWORD words[W * H];
    DDSURFACEDESC2 sd;
    int i;
    for (i = 0; i < 4; i++) {
        open_context();
        CHECK(clear_rect(D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL, 0, 0, W, H, 0, probes[i].z, probes[i].s));
        read_z(zs, words);
        fprintf(infof, "probe z=%g stencil=0x%02lX word 0x%08lx\n", probes[i].z,
                (unsigned long)probes[i].s, (unsigned long)words[0]);
        if (i == 0) {
            if ((words[0] & 0xFF) == 0x5A && (words[0] >> 24) != 0x5A) zlayout = 1;
            else if ((words[0] >> 24) == 0x5A) zlayout = 2;
            else die("recognise the D24S8 Lock layout", E_FAIL);
            memset(&sd, 0, sizeof(sd));
            sd.dwSize = sizeof(sd);
            CHECK(IDirectDrawSurface4_Lock(zs, NULL, &sd, DDLOCK_WAIT, NULL));
            fprintf(infof, "zbuffer lPitch %ld, Lock pixel format flags 0x%lx bits %lu zmask 0x%08lx stencilmask 0x%08lx\n",
                    (long)sd.lPitch, (unsigned long)sd.ddpfPixelFormat.dwFlags,
                    (unsigned long)sd.ddpfPixelFormat.dwZBufferBitDepth,
                    (unsigned long)sd.ddpfPixelFormat.dwZBitMask,
                    (unsigned long)sd.ddpfPixelFormat.dwStencilBitMask);
            CHECK(IDirectDrawSurface4_Unlock(zs, NULL));
            memset(&sd, 0, sizeof(sd));
            sd.dwSize = sizeof(sd);
            CHECK(IDirectDrawSurface4_Lock(rt, NULL, &sd, DDLOCK_WAIT, NULL));
            fprintf(infof, "target lPitch %ld\n", (long)sd.lPitch);
            CHECK(IDirectDrawSurface4_Unlock(rt, NULL));
        }
        close_context();
    }
    fprintf(infof, "layout %s\n", zlayout == 1 ? "GL (depth<<8 | stencil)" : "masks (stencil<<24 | depth)");
    fflush(infof);
}

/* Wine 8 quirk, recorded for the README: a Clear2 after a Lock of the Z surface */
static void clear_after_lock_probe(void)
{
    DWORD words[W * H];
    open_context();
    CHECK(clear_rect(D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL, 0, 0, W, H, 0, 0.25f, 0x5A));
    read_z(zs, words);
    CHECK(clear_rect(D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL, 0, 0, W, H, 0, 1.0f, 0xC3));
    read_z(zs, words);
    fprintf(infof, "quirk: Clear2 Z|S (z 1.0, s 0xC3) after a Lock reads back 0x%08lx\n", (unsigned long)words[0]);
    CHECK(clear_rect(D3DCLEAR_STENCIL, 0, 0, W, H, 0, 1.0f, 0x22));
    read_z(zs, words);
    fprintf(infof, "quirk: then Clear2 STENCIL (s 0x22) reads back 0x%08lx\n", (unsigned long)words[0]);
    close_context();
    fflush(infof);
}

/* ---------------------------------------------------------------- main */

int main(int argc, char **argv)
{
    char path[MAX_PATH * 2];
    int i;

    if (argc < 2) { fprintf(stderr, "usage: scenes.exe OUTDIR\n"); return 2; }
    strncpy(outdir, argv[1], sizeof(outdir) - 1);
    snprintf(path, sizeof(path), "%s\\hresults.txt", outdir);
    hrf = fopen(path, "w");
    snprintf(path, sizeof(path), "%s\\info.txt", outdir);
    infof = fopen(path, "w");
    if (!hrf || !infof) { fprintf(stderr, "cannot open output files in %s\n", outdir); return 1; }

    hwnd = CreateWindowA("static", "d3d6 reference", WS_OVERLAPPEDWINDOW, 0, 0, 160, 120,
                         NULL, NULL, NULL, NULL);
    if (!hwnd) die("CreateWindowA", GetLastError());

    open_ddraw();
    CHECK(IDirect3D3_EnumZBufferFormats(d3d, &IID_IDirect3DHALDevice, zenum_cb, NULL));
    close_ddraw();
    for (i = 0; i < nzfmts; i++) {
        DDPIXELFORMAT *p = &zfmts[i];
        fprintf(infof, "zformat %d flags 0x%lx bits %lu stencilbits %lu zmask 0x%08lx stencilmask 0x%08lx\n",
                i, (unsigned long)p->dwFlags, (unsigned long)p->dwZBufferBitDepth,
                (unsigned long)p->dwStencilBitDepth, (unsigned long)p->dwZBitMask,
                (unsigned long)p->dwStencilBitMask);
        if (pf_d24s8 < 0 && p->dwZBufferBitDepth == 32 && p->dwStencilBitDepth == 8) pf_d24s8 = i;
        if (pf_d16 < 0 && p->dwZBufferBitDepth == 16 && p->dwStencilBitDepth == 0) pf_d16 = i;
    }
    if (pf_d24s8 < 0) die("find D24S8 format", E_FAIL);
    fprintf(infof, "using zformat %d as D24S8, %d as D16\n", pf_d24s8, pf_d16);

    lock_probe();
    clear_after_lock_probe();

    scene_fill_convention();
    scene_stencil_ops();
    scene_stencil_masks();
    scene_clear_rects();
    scene_clear_rects_only();
    scene_clear_writemask_after_draw();
    scene_zbias();
    scene_zbias_offsets();
    scene_depth_values();
    scene_transformed();
    scene_culling();
    scene_strip_fan_lists();
    scene_line_directions();
    scene_shadow_volume();

    hresult_tests();

    fclose(hrf);
    fclose(infof);
    printf("done\n");
    return 0;
}
