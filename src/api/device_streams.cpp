// Device methods for vertex streams and indices: Set/GetStreamSource(Freq), Set/GetIndices.
// issue 4: not implemented yet; each returns D3DERR_INVALIDCALL.
#include "api/device.h"

namespace soft9 {

HRESULT STDMETHODCALLTYPE Device::SetStreamSource(UINT /*StreamNumber*/, IDirect3DVertexBuffer9* /*pStreamData*/,
                                                  UINT /*OffsetInBytes*/, UINT /*Stride*/) {
    return D3DERR_INVALIDCALL;
}

HRESULT STDMETHODCALLTYPE Device::GetStreamSource(UINT /*StreamNumber*/, IDirect3DVertexBuffer9** ppStreamData,
                                                  UINT* /*pOffsetInBytes*/, UINT* /*pStride*/) {
    if (ppStreamData) *ppStreamData = nullptr;
    return D3DERR_INVALIDCALL;
}

HRESULT STDMETHODCALLTYPE Device::SetStreamSourceFreq(UINT /*StreamNumber*/, UINT /*Setting*/) {
    return D3DERR_INVALIDCALL;
}

HRESULT STDMETHODCALLTYPE Device::GetStreamSourceFreq(UINT /*StreamNumber*/, UINT* /*pSetting*/) {
    return D3DERR_INVALIDCALL;
}

HRESULT STDMETHODCALLTYPE Device::SetIndices(IDirect3DIndexBuffer9* /*pIndexData*/) { return D3DERR_INVALIDCALL; }

HRESULT STDMETHODCALLTYPE Device::GetIndices(IDirect3DIndexBuffer9** ppIndexData) {
    if (ppIndexData) *ppIndexData = nullptr;
    return D3DERR_INVALIDCALL;
}

}  // namespace soft9
