// D3D9's rules for D3DPRESENT_PARAMETERS and the behavior flags of
// CreateDevice, shared by CreateDevice(Ex) and Reset(Ex).
//
// Where the documentation and a mature implementation disagree, soft9
// follows the Windows documentation; each rule below says where it comes
// from when that matters.
#pragma once

#include <d3d9.h>

namespace soft9 {

// The adapter a device lives on, as the checks need it.
struct PresentationContext {
    IDirect3D9Ex* d3d = nullptr;
    UINT adapter = 0;
    D3DDEVTYPE deviceType = D3DDEVTYPE_HAL;
    const D3DCAPS9* caps = nullptr;
    bool isEx = false;
    HWND focusWindow = nullptr;
};

// CreateDevice's behavior flags: exactly one of SOFTWARE_, HARDWARE_ and
// MIXED_VERTEXPROCESSING; PUREDEVICE only with HARDWARE_VERTEXPROCESSING;
// hardware or mixed vertex processing and pure devices only where the caps
// claim them; every other defined flag is accepted (FPU_PRESERVE and
// MULTITHREADED are honoured, the rest are hints); undefined bits are
// D3DERR_INVALIDCALL.
HRESULT ValidateBehaviorFlags(DWORD flags, const D3DCAPS9& caps);

// Validates `requested` and returns in *completed what the swap chain will
// be (0 sizes taken from the window, D3DFMT_UNKNOWN windowed back buffer
// format from the display, BackBufferCount 0 as 1, hDeviceWindow NULL as
// the focus window) and in *mode the display mode it runs in.
// `fullscreenMode` is CreateDeviceEx/ResetEx's mode (its validation against
// the parameters is the caller's), NULL otherwise. Nothing is written on
// failure. Returns D3DERR_INVALIDCALL for invalid parameters,
// D3DERR_NOTAVAILABLE for an unsupported multisample type and
// D3DERR_OUTOFVIDEOMEMORY for back buffers soft9 refuses to allocate.
HRESULT CompletePresentParameters(const PresentationContext& context, const D3DPRESENT_PARAMETERS& requested,
                                  const D3DDISPLAYMODEEX* fullscreenMode, D3DPRESENT_PARAMETERS* completed,
                                  D3DDISPLAYMODE* mode);

// The largest back buffer, render target or depth surface side soft9 makes.
constexpr UINT kMaxSurfaceDimension = 16384;

}  // namespace soft9
