// Device methods for textures: CreateTexture/CreateCubeTexture/CreateVolumeTexture, UpdateTexture, SetTexture/GetTexture, palettes.
// issue 3: not implemented yet; each returns D3DERR_INVALIDCALL.
#include "api/device.h"

namespace soft9 {

HRESULT STDMETHODCALLTYPE Device::CreateTexture(UINT /*Width*/, UINT /*Height*/, UINT /*Levels*/, DWORD /*Usage*/,
                                                D3DFORMAT /*Format*/, D3DPOOL /*Pool*/, IDirect3DTexture9** ppTexture,
                                                HANDLE* /*pSharedHandle*/) {
    if (ppTexture) *ppTexture = nullptr;
    return D3DERR_INVALIDCALL;
}

HRESULT STDMETHODCALLTYPE Device::CreateVolumeTexture(UINT /*Width*/, UINT /*Height*/, UINT /*Depth*/, UINT /*Levels*/,
                                                      DWORD /*Usage*/, D3DFORMAT /*Format*/, D3DPOOL /*Pool*/,
                                                      IDirect3DVolumeTexture9** ppVolumeTexture,
                                                      HANDLE* /*pSharedHandle*/) {
    if (ppVolumeTexture) *ppVolumeTexture = nullptr;
    return D3DERR_INVALIDCALL;
}

HRESULT STDMETHODCALLTYPE Device::CreateCubeTexture(UINT /*EdgeLength*/, UINT /*Levels*/, DWORD /*Usage*/,
                                                    D3DFORMAT /*Format*/, D3DPOOL /*Pool*/,
                                                    IDirect3DCubeTexture9** ppCubeTexture, HANDLE* /*pSharedHandle*/) {
    if (ppCubeTexture) *ppCubeTexture = nullptr;
    return D3DERR_INVALIDCALL;
}

HRESULT STDMETHODCALLTYPE Device::UpdateTexture(IDirect3DBaseTexture9* /*pSourceTexture*/,
                                                IDirect3DBaseTexture9* /*pDestinationTexture*/) {
    return D3DERR_INVALIDCALL;
}

HRESULT STDMETHODCALLTYPE Device::GetTexture(DWORD /*Stage*/, IDirect3DBaseTexture9** ppTexture) {
    if (ppTexture) *ppTexture = nullptr;
    return D3DERR_INVALIDCALL;
}

HRESULT STDMETHODCALLTYPE Device::SetTexture(DWORD /*Stage*/, IDirect3DBaseTexture9* /*pTexture*/) {
    return D3DERR_INVALIDCALL;
}

HRESULT STDMETHODCALLTYPE Device::SetPaletteEntries(UINT /*PaletteNumber*/, const PALETTEENTRY* /*pEntries*/) {
    return D3DERR_INVALIDCALL;
}

HRESULT STDMETHODCALLTYPE Device::GetPaletteEntries(UINT /*PaletteNumber*/, PALETTEENTRY* /*pEntries*/) {
    return D3DERR_INVALIDCALL;
}

HRESULT STDMETHODCALLTYPE Device::SetCurrentTexturePalette(UINT /*PaletteNumber*/) { return D3DERR_INVALIDCALL; }

HRESULT STDMETHODCALLTYPE Device::GetCurrentTexturePalette(UINT* /*PaletteNumber*/) { return D3DERR_INVALIDCALL; }

}  // namespace soft9
