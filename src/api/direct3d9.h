// The Direct3D object: what Direct3DCreate9 and Direct3DCreate9Ex return.
//
// It enumerates soft9's one adapter (display_modes.h, adapter_identity.h),
// answers the format and caps questions (direct3d9_checks.cpp, from the
// format tables in core/format and device_caps.h) and creates devices
// through soft9::CreateDeviceObject (device_factory.h).
//
// One class serves both entry points. An object made by Direct3DCreate9 is
// an IDirect3D9 only: like Windows, it answers QueryInterface for
// IID_IDirect3D9Ex with E_NOINTERFACE, and its Ex methods (reachable only by
// a wrong cast) return D3DERR_INVALIDCALL.
#pragma once

#include <d3d9.h>

#include <atomic>

namespace soft9 {

class Direct3D9 final : public IDirect3D9Ex {
public:
    // A new object with one reference; nullptr when memory is short.
    static Direct3D9* Create(bool isEx);

    bool IsEx() const { return isEx_; }

    // IUnknown
    HRESULT STDMETHODCALLTYPE QueryInterface(REFIID riid, void** object) override;
    ULONG STDMETHODCALLTYPE AddRef() override;
    ULONG STDMETHODCALLTYPE Release() override;

    // IDirect3D9
    HRESULT STDMETHODCALLTYPE RegisterSoftwareDevice(void* initializeFunction) override;
    UINT STDMETHODCALLTYPE GetAdapterCount() override;
    HRESULT STDMETHODCALLTYPE GetAdapterIdentifier(UINT adapter, DWORD flags,
                                                   D3DADAPTER_IDENTIFIER9* identifier) override;
    UINT STDMETHODCALLTYPE GetAdapterModeCount(UINT adapter, D3DFORMAT format) override;
    HRESULT STDMETHODCALLTYPE EnumAdapterModes(UINT adapter, D3DFORMAT format, UINT mode,
                                               D3DDISPLAYMODE* displayMode) override;
    HRESULT STDMETHODCALLTYPE GetAdapterDisplayMode(UINT adapter, D3DDISPLAYMODE* displayMode) override;
    HRESULT STDMETHODCALLTYPE CheckDeviceType(UINT adapter, D3DDEVTYPE deviceType, D3DFORMAT adapterFormat,
                                              D3DFORMAT backBufferFormat, BOOL windowed) override;
    HRESULT STDMETHODCALLTYPE CheckDeviceFormat(UINT adapter, D3DDEVTYPE deviceType, D3DFORMAT adapterFormat,
                                                DWORD usage, D3DRESOURCETYPE resourceType,
                                                D3DFORMAT checkFormat) override;
    HRESULT STDMETHODCALLTYPE CheckDeviceMultiSampleType(UINT adapter, D3DDEVTYPE deviceType,
                                                         D3DFORMAT surfaceFormat, BOOL windowed,
                                                         D3DMULTISAMPLE_TYPE multiSampleType,
                                                         DWORD* qualityLevels) override;
    HRESULT STDMETHODCALLTYPE CheckDepthStencilMatch(UINT adapter, D3DDEVTYPE deviceType, D3DFORMAT adapterFormat,
                                                     D3DFORMAT renderTargetFormat,
                                                     D3DFORMAT depthStencilFormat) override;
    HRESULT STDMETHODCALLTYPE CheckDeviceFormatConversion(UINT adapter, D3DDEVTYPE deviceType,
                                                          D3DFORMAT sourceFormat, D3DFORMAT targetFormat) override;
    HRESULT STDMETHODCALLTYPE GetDeviceCaps(UINT adapter, D3DDEVTYPE deviceType, D3DCAPS9* caps) override;
    HMONITOR STDMETHODCALLTYPE GetAdapterMonitor(UINT adapter) override;
    HRESULT STDMETHODCALLTYPE CreateDevice(UINT adapter, D3DDEVTYPE deviceType, HWND focusWindow,
                                           DWORD behaviorFlags, D3DPRESENT_PARAMETERS* presentParameters,
                                           IDirect3DDevice9** device) override;

    // IDirect3D9Ex
    UINT STDMETHODCALLTYPE GetAdapterModeCountEx(UINT adapter, const D3DDISPLAYMODEFILTER* filter) override;
    HRESULT STDMETHODCALLTYPE EnumAdapterModesEx(UINT adapter, const D3DDISPLAYMODEFILTER* filter, UINT mode,
                                                 D3DDISPLAYMODEEX* displayMode) override;
    HRESULT STDMETHODCALLTYPE GetAdapterDisplayModeEx(UINT adapter, D3DDISPLAYMODEEX* displayMode,
                                                      D3DDISPLAYROTATION* rotation) override;
    HRESULT STDMETHODCALLTYPE CreateDeviceEx(UINT adapter, D3DDEVTYPE deviceType, HWND focusWindow,
                                             DWORD behaviorFlags, D3DPRESENT_PARAMETERS* presentParameters,
                                             D3DDISPLAYMODEEX* fullscreenDisplayMode,
                                             IDirect3DDevice9Ex** device) override;
    HRESULT STDMETHODCALLTYPE GetAdapterLUID(UINT adapter, LUID* luid) override;

private:
    explicit Direct3D9(bool isEx) : isEx_(isEx) {}
    ~Direct3D9() = default;

    std::atomic<ULONG> refCount_{1};
    const bool isEx_;
};

// D3D9's answer for a device type argument: D3D_OK for HAL and REF (soft9's
// two devices); D3DERR_NOTAVAILABLE for NULLREF (a known type soft9 does not
// offer); D3DERR_INVALIDCALL for SW (no pluggable software device can be
// registered, see RegisterSoftwareDevice) and values outside D3DDEVTYPE.
HRESULT ValidateDeviceType(D3DDEVTYPE deviceType);

// Whether Direct3DCreate9(Ex) accepts `sdkVersion`: 32 (D3D_SDK_VERSION of
// the DirectX 9.0c and Windows SDKs) and 31 (DirectX 9.0/9.0b), each also
// with the 0x80000000 bit that D3D_DEBUG_INFO sets. Windows returns NULL
// (Direct3DCreate9Ex: D3DERR_NOTAVAILABLE) for any other value.
bool IsAcceptedSdkVersion(UINT sdkVersion);

}  // namespace soft9
