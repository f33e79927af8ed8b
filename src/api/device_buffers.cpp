// Device methods for vertex and index buffers: CreateVertexBuffer, CreateIndexBuffer.
// issue 3: not implemented yet; each returns D3DERR_INVALIDCALL.
#include "api/device.h"

namespace soft9 {

HRESULT STDMETHODCALLTYPE Device::CreateVertexBuffer(UINT /*Length*/, DWORD /*Usage*/, DWORD /*FVF*/, D3DPOOL /*Pool*/,
                                                     IDirect3DVertexBuffer9** ppVertexBuffer,
                                                     HANDLE* /*pSharedHandle*/) {
    if (ppVertexBuffer) *ppVertexBuffer = nullptr;
    return D3DERR_INVALIDCALL;
}

HRESULT STDMETHODCALLTYPE Device::CreateIndexBuffer(UINT /*Length*/, DWORD /*Usage*/, D3DFORMAT /*Format*/,
                                                    D3DPOOL /*Pool*/, IDirect3DIndexBuffer9** ppIndexBuffer,
                                                    HANDLE* /*pSharedHandle*/) {
    if (ppIndexBuffer) *ppIndexBuffer = nullptr;
    return D3DERR_INVALIDCALL;
}

}  // namespace soft9
