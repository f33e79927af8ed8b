// Device methods for vertex and index buffers: CreateVertexBuffer,
// CreateIndexBuffer. The rules both share are ValidateBufferCreation
// (buffer_resource.h); the buffers are vertex_buffer.h and index_buffer.h.
#include "api/buffer_resource.h"
#include "api/device.h"
#include "api/index_buffer.h"
#include "api/vertex_buffer.h"
#include "api/vertex_buffer_fvf.h"

namespace soft9 {

// FVF 0 makes a non-FVF buffer; otherwise it must be a valid FVF code and
// "for FVF vertex buffers, Length must be large enough to contain at least
// one vertex, but it need not be a multiple of the vertex size" (D3D9
// reference; Wine checks neither, Windows wins).
HRESULT STDMETHODCALLTYPE Device::CreateVertexBuffer(UINT Length, DWORD Usage, DWORD FVF, D3DPOOL Pool,
                                                     IDirect3DVertexBuffer9** ppVertexBuffer,
                                                     HANDLE* pSharedHandle) {
    if (!ppVertexBuffer) return D3DERR_INVALIDCALL;
    const auto guard = Guard();
    *ppVertexBuffer = nullptr;
    HRESULT hr = ValidateBufferCreation(*this, Length, Usage, Pool, pSharedHandle);
    if (FAILED(hr)) return hr;
    if (FVF != 0 && (!IsValidFvf(FVF) || Length < FvfVertexSize(FVF))) return D3DERR_INVALIDCALL;
    return GuardAllocation([&]() -> HRESULT {
        VertexBuffer* buffer = nullptr;
        const HRESULT created = VertexBuffer::Create(this, Length, Usage, FVF, Pool, &buffer);
        if (SUCCEEDED(created)) *ppVertexBuffer = buffer;
        return created;
    });
}

// Format is D3DFMT_INDEX16 or D3DFMT_INDEX32 ("the size of each index");
// anything else is D3DERR_INVALIDCALL. INDEX32 is accepted whatever the
// caps say: MaxVertexIndex (raised above 0xFFFF by issue 4) limits which
// indices a draw may use, not which buffers exist. Length is not checked
// against the index size (the reference states no such rule; Wine has none).
HRESULT STDMETHODCALLTYPE Device::CreateIndexBuffer(UINT Length, DWORD Usage, D3DFORMAT Format, D3DPOOL Pool,
                                                    IDirect3DIndexBuffer9** ppIndexBuffer, HANDLE* pSharedHandle) {
    if (!ppIndexBuffer) return D3DERR_INVALIDCALL;
    const auto guard = Guard();
    *ppIndexBuffer = nullptr;
    HRESULT hr = ValidateBufferCreation(*this, Length, Usage, Pool, pSharedHandle);
    if (FAILED(hr)) return hr;
    if (Format != D3DFMT_INDEX16 && Format != D3DFMT_INDEX32) return D3DERR_INVALIDCALL;
    return GuardAllocation([&]() -> HRESULT {
        IndexBuffer* buffer = nullptr;
        const HRESULT created = IndexBuffer::Create(this, Length, Usage, Format, Pool, &buffer);
        if (SUCCEEDED(created)) *ppIndexBuffer = buffer;
        return created;
    });
}

}  // namespace soft9
