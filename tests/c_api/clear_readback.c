/*
 * The issue-2 acceptance program, in C with COBJMACROS: a headless 640x480
 * window, a HAL device with an A8R8G8B8 back buffer and D24S8 auto depth,
 * Clear to red, read (1,1) back through GetRenderTargetData, then Clear with
 * a rect list and check pixels inside, outside and on the rect edges. The
 * device is released to a reference count of 0.
 *
 * It is also built against an installed prefix with pkg-config
 * (tests/install), so it uses nothing but the public headers.
 */
#define COBJMACROS
#include <d3d9.h>
#include <soft9/soft9.h>
#include <stdio.h>

static int g_passed, g_failed;

#define CHECK(cond, ...)                      \
    do {                                      \
        if (cond) {                           \
            ++g_passed;                       \
        } else {                              \
            ++g_failed;                       \
            printf("FAIL line %d: ", __LINE__); \
            printf(__VA_ARGS__);              \
            printf("\n");                     \
        }                                     \
    } while (0)

/* Reads pixel (x, y) of a SYSTEMMEM copy of the back buffer. */
static DWORD read_pixel(IDirect3DSurface9 *sysmem, int x, int y) {
    D3DLOCKED_RECT locked;
    DWORD value = 0xdeadbeef;
    if (SUCCEEDED(IDirect3DSurface9_LockRect(sysmem, &locked, NULL, D3DLOCK_READONLY))) {
        value = ((const DWORD *)((const BYTE *)locked.pBits + y * locked.Pitch))[x];
        IDirect3DSurface9_UnlockRect(sysmem);
    }
    return value;
}

int main(void) {
    HWND window = Soft9CreateHeadlessWindow(640, 480);
    IDirect3D9 *d3d = Direct3DCreate9(D3D_SDK_VERSION);
    IDirect3DDevice9 *device = NULL;
    IDirect3DSurface9 *backbuffer = NULL, *sysmem = NULL;
    D3DPRESENT_PARAMETERS pp;
    D3DRECT rects[2];
    HRESULT hr;
    ULONG count;

    CHECK(window != NULL, "Soft9CreateHeadlessWindow");
    CHECK(d3d != NULL, "Direct3DCreate9");
    if (!window || !d3d) return 1;

    memset(&pp, 0, sizeof(pp));
    pp.BackBufferWidth = 640;
    pp.BackBufferHeight = 480;
    pp.BackBufferFormat = D3DFMT_A8R8G8B8;
    pp.BackBufferCount = 1;
    pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
    pp.hDeviceWindow = window;
    pp.Windowed = TRUE;
    pp.EnableAutoDepthStencil = TRUE;
    pp.AutoDepthStencilFormat = D3DFMT_D24S8;
    hr = IDirect3D9_CreateDevice(d3d, D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, window,
                                 D3DCREATE_HARDWARE_VERTEXPROCESSING, &pp, &device);
    CHECK(hr == D3D_OK && device != NULL, "CreateDevice hr=0x%08x", (unsigned)hr);
    if (!device) return 1;

    hr = IDirect3DDevice9_Clear(device, 0, NULL, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL,
                                0xffff0000, 1.0f, 0);
    CHECK(hr == D3D_OK, "Clear hr=0x%08x", (unsigned)hr);

    hr = IDirect3DDevice9_GetBackBuffer(device, 0, 0, D3DBACKBUFFER_TYPE_MONO, &backbuffer);
    CHECK(hr == D3D_OK, "GetBackBuffer hr=0x%08x", (unsigned)hr);
    hr = IDirect3DDevice9_CreateOffscreenPlainSurface(device, 640, 480, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM,
                                                      &sysmem, NULL);
    CHECK(hr == D3D_OK, "CreateOffscreenPlainSurface hr=0x%08x", (unsigned)hr);
    if (!backbuffer || !sysmem) return 1;

    hr = IDirect3DDevice9_GetRenderTargetData(device, backbuffer, sysmem);
    CHECK(hr == D3D_OK, "GetRenderTargetData hr=0x%08x", (unsigned)hr);
    CHECK((read_pixel(sysmem, 1, 1) & 0x00ffffff) == 0x00ff0000, "pixel (1,1) = 0x%08x",
          (unsigned)read_pixel(sysmem, 1, 1));

    /* Two rects; D3DRECT's x2/y2 are exclusive. */
    rects[0].x1 = 10; rects[0].y1 = 20; rects[0].x2 = 30; rects[0].y2 = 40;
    rects[1].x1 = 600; rects[1].y1 = 400; rects[1].x2 = 700; rects[1].y2 = 500; /* clipped to 640x480 */
    hr = IDirect3DDevice9_Clear(device, 2, rects, D3DCLEAR_TARGET, 0xff0000ff, 1.0f, 0);
    CHECK(hr == D3D_OK, "Clear with rects hr=0x%08x", (unsigned)hr);
    hr = IDirect3DDevice9_GetRenderTargetData(device, backbuffer, sysmem);
    CHECK(hr == D3D_OK, "GetRenderTargetData hr=0x%08x", (unsigned)hr);
    {
        static const struct { int x, y; DWORD rgb; } probes[] = {
            {10, 20, 0x0000ff}, {29, 20, 0x0000ff}, {10, 39, 0x0000ff}, {29, 39, 0x0000ff},
            {20, 30, 0x0000ff}, {9, 20, 0xff0000}, {30, 20, 0xff0000}, {10, 19, 0xff0000},
            {10, 40, 0xff0000}, {30, 40, 0xff0000}, {600, 400, 0x0000ff}, {639, 479, 0x0000ff},
            {599, 479, 0xff0000}, {639, 399, 0xff0000}, {0, 0, 0xff0000}, {320, 240, 0xff0000},
        };
        unsigned i;
        for (i = 0; i < sizeof(probes) / sizeof(probes[0]); ++i) {
            DWORD got = read_pixel(sysmem, probes[i].x, probes[i].y) & 0x00ffffff;
            CHECK(got == probes[i].rgb, "pixel (%d,%d) = 0x%06x, expected 0x%06x", probes[i].x, probes[i].y,
                  (unsigned)got, (unsigned)probes[i].rgb);
        }
    }

    CHECK(IDirect3DDevice9_Present(device, NULL, NULL, NULL, NULL) == D3D_OK, "Present");

    IDirect3DSurface9_Release(sysmem);
    IDirect3DSurface9_Release(backbuffer);
    count = IDirect3DDevice9_Release(device);
    CHECK(count == 0, "device Release returned %u", (unsigned)count);
    count = IDirect3D9_Release(d3d);
    CHECK(count == 0, "IDirect3D9 Release returned %u", (unsigned)count);
    Soft9DestroyHeadlessWindow(window);

    printf("%d passed, %d failed\n", g_passed, g_failed);
    return g_failed == 0 ? 0 : 1;
}
