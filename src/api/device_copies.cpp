// Device methods for copies between surfaces: UpdateSurface, StretchRect, ColorFill.
// issue 3: not implemented yet; each returns D3DERR_INVALIDCALL.
#include "api/device.h"

namespace soft9 {

HRESULT STDMETHODCALLTYPE Device::UpdateSurface(IDirect3DSurface9* /*pSourceSurface*/, const RECT* /*pSourceRect*/,
                                                IDirect3DSurface9* /*pDestinationSurface*/,
                                                const POINT* /*pDestPoint*/) {
    return D3DERR_INVALIDCALL;
}

HRESULT STDMETHODCALLTYPE Device::StretchRect(IDirect3DSurface9* /*pSourceSurface*/, const RECT* /*pSourceRect*/,
                                              IDirect3DSurface9* /*pDestSurface*/, const RECT* /*pDestRect*/,
                                              D3DTEXTUREFILTERTYPE /*Filter*/) {
    return D3DERR_INVALIDCALL;
}

HRESULT STDMETHODCALLTYPE Device::ColorFill(IDirect3DSurface9* /*pSurface*/, const RECT* /*pRect*/,
                                            D3DCOLOR /*color*/) {
    return D3DERR_INVALIDCALL;
}

}  // namespace soft9
