// Direct3DCreate9 / Direct3DCreate9Ex and the Direct3D object's COM,
// adapter, display mode, caps and device creation methods. The Check*
// methods are in direct3d9_checks.cpp.
#include "api/direct3d9.h"

#include "api/adapter_identity.h"
#include "api/device_caps.h"
#include "api/device_factory.h"
#include "api/display_modes.h"
#include "api/export.h"

#include <new>

namespace soft9 {

HRESULT ValidateDeviceType(D3DDEVTYPE deviceType) {
    switch (deviceType) {
    case D3DDEVTYPE_HAL:
    case D3DDEVTYPE_REF: return D3D_OK;
    case D3DDEVTYPE_NULLREF: return D3DERR_NOTAVAILABLE;
    default: return D3DERR_INVALIDCALL;
    }
}

bool IsAcceptedSdkVersion(UINT sdkVersion) {
    const UINT version = sdkVersion & ~0x80000000u;  // the D3D_DEBUG_INFO bit
    return version == 32 || version == 31;
}

Direct3D9* Direct3D9::Create(bool isEx) { return new (std::nothrow) Direct3D9(isEx); }

// ---- IUnknown ----

HRESULT STDMETHODCALLTYPE Direct3D9::QueryInterface(REFIID riid, void** object) {
    if (!object) return E_POINTER;
    if (riid == IID_IUnknown || riid == IID_IDirect3D9 || (isEx_ && riid == IID_IDirect3D9Ex)) {
        AddRef();
        *object = static_cast<IDirect3D9Ex*>(this);
        return S_OK;
    }
    *object = nullptr;
    return E_NOINTERFACE;
}

ULONG STDMETHODCALLTYPE Direct3D9::AddRef() { return refCount_.fetch_add(1, std::memory_order_relaxed) + 1; }

ULONG STDMETHODCALLTYPE Direct3D9::Release() {
    const ULONG count = refCount_.fetch_sub(1, std::memory_order_acq_rel) - 1;
    if (count == 0) delete this;
    return count;
}

// ---- IDirect3D9: adapter ----

HRESULT STDMETHODCALLTYPE Direct3D9::RegisterSoftwareDevice(void*) {
    // A pluggable software device is a driver written against the Windows
    // DDK's DDI (the initialization function hands Direct3D a DDI function
    // table). soft9 is itself the rasterizer and has no DDI to plug one
    // into, so registration fails with the documented D3DERR_INVALIDCALL, and
    // D3DDEVTYPE_SW stays unavailable.
    return D3DERR_INVALIDCALL;
}

UINT STDMETHODCALLTYPE Direct3D9::GetAdapterCount() { return kAdapterCount; }

HRESULT STDMETHODCALLTYPE Direct3D9::GetAdapterIdentifier(UINT adapter, DWORD flags,
                                                          D3DADAPTER_IDENTIFIER9* identifier) {
    // D3DENUM_NO_DRIVERVERSION is declared for 9Ex, but skipping the version
    // is harmless for any caller, so both interfaces accept it.
    const DWORD validFlags = D3DENUM_WHQL_LEVEL | kEnumNoDriverVersion;
    if (adapter >= kAdapterCount || (flags & ~validFlags) || !identifier) return D3DERR_INVALIDCALL;
    FillAdapterIdentifier(isEx_, flags, identifier);
    return D3D_OK;
}

HMONITOR STDMETHODCALLTYPE Direct3D9::GetAdapterMonitor(UINT adapter) {
    return adapter < kAdapterCount ? AdapterMonitor() : nullptr;
}

HRESULT STDMETHODCALLTYPE Direct3D9::GetAdapterLUID(UINT adapter, LUID* luid) {
    if (!isEx_ || adapter >= kAdapterCount || !luid) return D3DERR_INVALIDCALL;
    *luid = AdapterLuid();
    return D3D_OK;
}

// ---- IDirect3D9: display modes ----

UINT STDMETHODCALLTYPE Direct3D9::GetAdapterModeCount(UINT adapter, D3DFORMAT format) {
    if (adapter >= kAdapterCount) return 0;
    return ModeCount(ModeFormatFor(format));
}

HRESULT STDMETHODCALLTYPE Direct3D9::EnumAdapterModes(UINT adapter, D3DFORMAT format, UINT mode,
                                                      D3DDISPLAYMODE* displayMode) {
    if (adapter >= kAdapterCount || !displayMode) return D3DERR_INVALIDCALL;
    const D3DFORMAT modeFormat = ModeFormatFor(format);
    if (modeFormat == D3DFMT_UNKNOWN) return D3DERR_NOTAVAILABLE;
    D3DDISPLAYMODE result;
    if (!ModeAt(modeFormat, mode, &result)) return D3DERR_INVALIDCALL;
    *displayMode = result;
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Direct3D9::GetAdapterDisplayMode(UINT adapter, D3DDISPLAYMODE* displayMode) {
    if (adapter >= kAdapterCount || !displayMode) return D3DERR_INVALIDCALL;
    *displayMode = CurrentDisplayMode();
    return D3D_OK;
}

namespace {

// D3DDISPLAYMODEFILTER: Size must be exact; ScanLineOrdering UNKNOWN matches
// every mode, PROGRESSIVE soft9's (all progressive), INTERLACED none.
// Returns the display-mode format to list, or D3DFMT_UNKNOWN for no modes.
D3DFORMAT FilterModeFormat(const D3DDISPLAYMODEFILTER* filter, bool* valid) {
    *valid = filter && filter->Size == sizeof(D3DDISPLAYMODEFILTER) &&
             (filter->ScanLineOrdering == D3DSCANLINEORDERING_UNKNOWN ||
              filter->ScanLineOrdering == D3DSCANLINEORDERING_PROGRESSIVE ||
              filter->ScanLineOrdering == D3DSCANLINEORDERING_INTERLACED);
    if (!*valid || filter->ScanLineOrdering == D3DSCANLINEORDERING_INTERLACED) return D3DFMT_UNKNOWN;
    return ModeFormatFor(filter->Format);
}

D3DDISPLAYMODEEX ToModeEx(const D3DDISPLAYMODE& mode) {
    D3DDISPLAYMODEEX ex;
    ex.Size = sizeof ex;
    ex.Width = mode.Width;
    ex.Height = mode.Height;
    ex.RefreshRate = mode.RefreshRate;
    ex.Format = mode.Format;
    ex.ScanLineOrdering = D3DSCANLINEORDERING_PROGRESSIVE;
    return ex;
}

}  // namespace

UINT STDMETHODCALLTYPE Direct3D9::GetAdapterModeCountEx(UINT adapter, const D3DDISPLAYMODEFILTER* filter) {
    bool valid;
    const D3DFORMAT modeFormat = FilterModeFormat(filter, &valid);
    if (!isEx_ || adapter >= kAdapterCount || !valid) return 0;
    return ModeCount(modeFormat);
}

HRESULT STDMETHODCALLTYPE Direct3D9::EnumAdapterModesEx(UINT adapter, const D3DDISPLAYMODEFILTER* filter,
                                                        UINT mode, D3DDISPLAYMODEEX* displayMode) {
    bool valid;
    const D3DFORMAT modeFormat = FilterModeFormat(filter, &valid);
    if (!isEx_ || adapter >= kAdapterCount || !valid || !displayMode ||
        displayMode->Size != sizeof(D3DDISPLAYMODEEX)) {
        return D3DERR_INVALIDCALL;
    }
    if (modeFormat == D3DFMT_UNKNOWN && filter->ScanLineOrdering != D3DSCANLINEORDERING_INTERLACED) {
        return D3DERR_NOTAVAILABLE;
    }
    D3DDISPLAYMODE result;
    if (!ModeAt(modeFormat, mode, &result)) return D3DERR_INVALIDCALL;
    *displayMode = ToModeEx(result);
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Direct3D9::GetAdapterDisplayModeEx(UINT adapter, D3DDISPLAYMODEEX* displayMode,
                                                             D3DDISPLAYROTATION* rotation) {
    // Both out-pointers may be NULL (the documentation allows it); a mode
    // structure must carry its Size.
    if (!isEx_ || adapter >= kAdapterCount) return D3DERR_INVALIDCALL;
    if (displayMode && displayMode->Size != sizeof(D3DDISPLAYMODEEX)) return D3DERR_INVALIDCALL;
    if (displayMode) *displayMode = ToModeEx(CurrentDisplayMode());
    if (rotation) *rotation = D3DDISPLAYROTATION_IDENTITY;
    return D3D_OK;
}

// ---- IDirect3D9: caps ----

HRESULT STDMETHODCALLTYPE Direct3D9::GetDeviceCaps(UINT adapter, D3DDEVTYPE deviceType, D3DCAPS9* caps) {
    if (adapter >= kAdapterCount || !caps) return D3DERR_INVALIDCALL;
    if (const HRESULT hr = ValidateDeviceType(deviceType); FAILED(hr)) return hr;
    FillDeviceCaps(deviceType, caps);
    caps->AdapterOrdinal = adapter;
    return D3D_OK;
}

// ---- device creation ----

HRESULT STDMETHODCALLTYPE Direct3D9::CreateDevice(UINT adapter, D3DDEVTYPE deviceType, HWND focusWindow,
                                                  DWORD behaviorFlags, D3DPRESENT_PARAMETERS* presentParameters,
                                                  IDirect3DDevice9** device) {
    if (!device) return D3DERR_INVALIDCALL;
    *device = nullptr;
    if (adapter >= kAdapterCount || !presentParameters) return D3DERR_INVALIDCALL;
    if (const HRESULT hr = ValidateDeviceType(deviceType); FAILED(hr)) return hr;

    // A device made through an IDirect3D9Ex object is a 9Ex device whichever
    // method created it (on Windows it answers QueryInterface for
    // IDirect3DDevice9Ex and follows the 9Ex rules).
    IDirect3DDevice9Ex* created = nullptr;
    const HRESULT hr = CreateDeviceObject(this, adapter, deviceType, focusWindow, behaviorFlags,
                                          presentParameters, nullptr, isEx_, &created);
    if (FAILED(hr)) return hr;
    *device = created;
    return hr;
}

namespace {

// CreateDeviceEx's rule for pFullscreenDisplayMode: NULL for a windowed
// device; for a full-screen device a D3DDISPLAYMODEEX with its Size, naming
// one of the adapter's modes, that agrees with the present parameters
// (back buffer size, refresh rate, a back buffer format the display format
// can flip). Back buffer sizes of 0 are completed later from the mode.
HRESULT ValidateFullscreenMode(const D3DPRESENT_PARAMETERS& pp, const D3DDISPLAYMODEEX* mode) {
    if (pp.Windowed) return mode ? D3DERR_INVALIDCALL : D3D_OK;
    if (!mode || mode->Size != sizeof(D3DDISPLAYMODEEX)) return D3DERR_INVALIDCALL;
    if (mode->ScanLineOrdering != D3DSCANLINEORDERING_UNKNOWN &&
        mode->ScanLineOrdering != D3DSCANLINEORDERING_PROGRESSIVE) {
        return D3DERR_INVALIDCALL;
    }
    if (!HasMode(mode->Format, mode->Width, mode->Height, mode->RefreshRate)) return D3DERR_INVALIDCALL;
    if ((pp.BackBufferWidth && pp.BackBufferWidth != mode->Width) ||
        (pp.BackBufferHeight && pp.BackBufferHeight != mode->Height) ||
        pp.FullScreen_RefreshRateInHz != mode->RefreshRate ||
        !IsFullscreenBackBufferFor(mode->Format, pp.BackBufferFormat)) {
        return D3DERR_INVALIDCALL;
    }
    return D3D_OK;
}

}  // namespace

HRESULT STDMETHODCALLTYPE Direct3D9::CreateDeviceEx(UINT adapter, D3DDEVTYPE deviceType, HWND focusWindow,
                                                    DWORD behaviorFlags, D3DPRESENT_PARAMETERS* presentParameters,
                                                    D3DDISPLAYMODEEX* fullscreenDisplayMode,
                                                    IDirect3DDevice9Ex** device) {
    if (!device) return D3DERR_INVALIDCALL;
    *device = nullptr;
    if (!isEx_ || adapter >= kAdapterCount || !presentParameters) return D3DERR_INVALIDCALL;
    if (const HRESULT hr = ValidateDeviceType(deviceType); FAILED(hr)) return hr;
    if (const HRESULT hr = ValidateFullscreenMode(*presentParameters, fullscreenDisplayMode); FAILED(hr)) {
        return hr;
    }
    return CreateDeviceObject(this, adapter, deviceType, focusWindow, behaviorFlags, presentParameters,
                              fullscreenDisplayMode, true, device);
}

}  // namespace soft9

// ---- exported entry points ----

SOFT9_EXPORT IDirect3D9* WINAPI Direct3DCreate9(UINT sdkVersion) {
    if (!soft9::IsAcceptedSdkVersion(sdkVersion)) return nullptr;
    return soft9::Direct3D9::Create(false);
}

SOFT9_EXPORT HRESULT WINAPI Direct3DCreate9Ex(UINT sdkVersion, IDirect3D9Ex** d3d) {
    if (!d3d) return D3DERR_INVALIDCALL;
    *d3d = nullptr;
    if (!soft9::IsAcceptedSdkVersion(sdkVersion)) return D3DERR_NOTAVAILABLE;
    soft9::Direct3D9* object = soft9::Direct3D9::Create(true);
    if (!object) return E_OUTOFMEMORY;
    *d3d = object;
    return S_OK;
}
