// The device's methods for its implicit swap chain: Present and the
// methods that take an iSwapChain index (D3D9 duplicates the swap chain's
// interface on the device). soft9 devices have one implicit swap chain.
#include "api/device.h"
#include "api/swap_chain.h"

namespace soft9 {

SwapChain* Device::SwapChainAt(UINT swapChain) const { return swapChain == 0 ? swapChain_.Get() : nullptr; }

HRESULT STDMETHODCALLTYPE Device::Present(const RECT* sourceRect, const RECT* destRect, HWND destWindowOverride,
                                          const RGNDATA* dirtyRegion) {
    const auto guard = Guard();
    return swapChain_->Present(sourceRect, destRect, destWindowOverride, dirtyRegion, 0);
}

HRESULT STDMETHODCALLTYPE Device::GetSwapChain(UINT index, IDirect3DSwapChain9** swapChain) {
    if (!swapChain) return D3DERR_INVALIDCALL;
    const auto guard = Guard();
    *swapChain = nullptr;
    SwapChain* chain = SwapChainAt(index);
    if (!chain) return D3DERR_INVALIDCALL;
    chain->AddRef();
    *swapChain = chain;
    return D3D_OK;
}

// Implicit swap chains only (one per adapter of the group, and soft9's
// group is one adapter); additional swap chains are not counted.
UINT STDMETHODCALLTYPE Device::GetNumberOfSwapChains() { return 1; }

HRESULT STDMETHODCALLTYPE Device::GetBackBuffer(UINT swapChain, UINT index, D3DBACKBUFFER_TYPE type,
                                                IDirect3DSurface9** backBuffer) {
    if (!backBuffer) return D3DERR_INVALIDCALL;
    const auto guard = Guard();
    *backBuffer = nullptr;
    SwapChain* chain = SwapChainAt(swapChain);
    if (!chain) return D3DERR_INVALIDCALL;
    return chain->GetBackBuffer(index, type, backBuffer);
}

HRESULT STDMETHODCALLTYPE Device::GetRasterStatus(UINT swapChain, D3DRASTER_STATUS* rasterStatus) {
    const auto guard = Guard();
    SwapChain* chain = SwapChainAt(swapChain);
    if (!chain) return D3DERR_INVALIDCALL;
    return chain->GetRasterStatus(rasterStatus);
}

HRESULT STDMETHODCALLTYPE Device::GetDisplayMode(UINT swapChain, D3DDISPLAYMODE* mode) {
    const auto guard = Guard();
    SwapChain* chain = SwapChainAt(swapChain);
    if (!chain) return D3DERR_INVALIDCALL;
    return chain->GetDisplayMode(mode);
}

HRESULT STDMETHODCALLTYPE Device::GetFrontBufferData(UINT swapChain, IDirect3DSurface9* destSurface) {
    const auto guard = Guard();
    SwapChain* chain = SwapChainAt(swapChain);
    if (!chain) return D3DERR_INVALIDCALL;
    return chain->GetFrontBufferData(destSurface);
}

// The ramp is stored per swap chain and read back as set. It is not applied
// to presented images: D3D9 applies gamma only to full-screen swap chains
// on hardware with D3DCAPS2_FULLSCREENGAMMA, which soft9 does not claim.
// Both methods return nothing, so bad arguments are ignored.
void STDMETHODCALLTYPE Device::SetGammaRamp(UINT swapChain, DWORD flags, const D3DGAMMARAMP* ramp) {
    const auto guard = Guard();
    SwapChain* chain = SwapChainAt(swapChain);
    if (!chain || !ramp || (flags != D3DSGR_NO_CALIBRATION && flags != D3DSGR_CALIBRATE)) return;
    // D3DSGR_CALIBRATE asks for the monitor's calibration, an identity here.
    chain->SetGammaRamp(*ramp);
}

void STDMETHODCALLTYPE Device::GetGammaRamp(UINT swapChain, D3DGAMMARAMP* ramp) {
    const auto guard = Guard();
    SwapChain* chain = SwapChainAt(swapChain);
    if (!chain || !ramp) return;
    *ramp = chain->GammaRamp();
}

}  // namespace soft9
