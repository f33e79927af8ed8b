// How IDirect3D9(Ex)::CreateDevice(Ex) makes a device (the interface between
// src/api/direct3d9.cpp and the device).
#pragma once

#include <d3d9.h>

namespace soft9 {

// Validates behaviorFlags and *presentParameters (completing them: 0 sizes
// from the window, D3DFMT_UNKNOWN back buffer format in windowed mode,
// BackBufferCount 0 -> 1, hDeviceWindow NULL -> the focus window; written
// back into *presentParameters on success, as D3D9 does; untouched on
// failure) and creates the device. `d3d` is AddRef'ed by the device
// (GetDirect3D returns it). fullscreenMode is CreateDeviceEx's (may be
// NULL). isEx: created through IDirect3D9Ex (the device answers for
// IDirect3DDevice9Ex and follows the 9Ex rules).
// *device is set to NULL on failure.
HRESULT CreateDeviceObject(IDirect3D9Ex* d3d, UINT adapter, D3DDEVTYPE deviceType, HWND focusWindow,
                           DWORD behaviorFlags, D3DPRESENT_PARAMETERS* presentParameters,
                           D3DDISPLAYMODEEX* fullscreenMode, bool isEx, IDirect3DDevice9Ex** device);

}  // namespace soft9
