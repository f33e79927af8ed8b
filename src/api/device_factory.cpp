#include "api/device_factory.h"

#include "api/device.h"
#include "api/present_parameters.h"

namespace soft9 {

// D3DCREATE_FPU_PRESERVE: without it Windows' runtime switches the x87 FPU
// to single precision; soft9 computes with SSE on x86-64 and never touches
// the FPU control word, so every device already preserves it.
// D3DCREATE_ADAPTERGROUP_DEVICE: soft9's adapter is its own group of one,
// so pPresentationParameters holds one element either way.
HRESULT CreateDeviceObject(IDirect3D9Ex* d3d, UINT adapter, D3DDEVTYPE deviceType, HWND focusWindow,
                           DWORD behaviorFlags, D3DPRESENT_PARAMETERS* presentParameters,
                           D3DDISPLAYMODEEX* fullscreenMode, bool isEx, IDirect3DDevice9Ex** device) {
    if (!device) return D3DERR_INVALIDCALL;
    *device = nullptr;
    if (!d3d || !presentParameters) return D3DERR_INVALIDCALL;

    DeviceCreation creation;
    creation.d3d = d3d;
    creation.adapter = adapter;
    creation.deviceType = deviceType;
    creation.focusWindow = focusWindow;
    creation.behaviorFlags = behaviorFlags;
    creation.isEx = isEx;
    if (const HRESULT hr = d3d->GetDeviceCaps(adapter, deviceType, &creation.caps); FAILED(hr)) return hr;
    if (const HRESULT hr = ValidateBehaviorFlags(behaviorFlags, creation.caps); FAILED(hr)) return hr;

    PresentationContext context;
    context.d3d = d3d;
    context.adapter = adapter;
    context.deviceType = deviceType;
    context.caps = &creation.caps;
    context.isEx = isEx;
    context.focusWindow = focusWindow;
    D3DPRESENT_PARAMETERS completed;
    D3DDISPLAYMODE mode;
    if (const HRESULT hr = CompletePresentParameters(context, *presentParameters, fullscreenMode, &completed, &mode);
        FAILED(hr)) {
        return hr;
    }

    Device* created = nullptr;
    if (const HRESULT hr = Device::Create(creation, completed, mode, &created); FAILED(hr)) return hr;
    *presentParameters = completed;
    *device = created;
    return D3D_OK;
}

}  // namespace soft9
