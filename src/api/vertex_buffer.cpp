// IDirect3DVertexBuffer9: creation, COM identity, IDirect3DResource9,
// Lock/Unlock (BufferContents) and GetDesc.
#include "api/vertex_buffer.h"

#include "api/device.h"

#include <new>

namespace soft9 {
namespace {

// Answers QueryInterface with the implementation pointer, without a
// reference: how soft9 recognises its own vertex buffers (SetStreamSource).
// Not a public interface.
// {9d4e6a12-3b7c-4f58-a1e2-6c0b8d9f2a41}
constexpr GUID kVertexBufferImplementationIid = {
    0x9d4e6a12, 0x3b7c, 0x4f58, {0xa1, 0xe2, 0x6c, 0x0b, 0x8d, 0x9f, 0x2a, 0x41}};

}  // namespace

VertexBuffer::VertexBuffer(Device* device, DWORD usage, DWORD fvf, D3DPOOL pool,
                           std::shared_ptr<BufferStorage> storage)
    : DeviceChildLifetime(static_cast<IDirect3DDevice9Ex*>(device)),
      core_(device, usage, pool, std::move(storage)),
      fvf_(fvf) {}

HRESULT VertexBuffer::Create(Device* device, UINT length, DWORD usage, DWORD fvf, D3DPOOL pool,
                             VertexBuffer** buffer) {
    *buffer = nullptr;
    std::shared_ptr<BufferStorage> storage;
    const HRESULT hr = BufferResource::AllocateStorage(length, pool, &storage);
    if (FAILED(hr)) return hr;
    VertexBuffer* object = new (std::nothrow) VertexBuffer(device, usage, fvf, pool, std::move(storage));
    if (!object) return E_OUTOFMEMORY;
    object->core_.CountAsDefaultPoolIfNeeded();
    object->AddRefPublic();
    *buffer = object;
    return D3D_OK;
}

VertexBuffer* VertexBuffer::FromInterface(IDirect3DVertexBuffer9* buffer) {
    if (!buffer) return nullptr;
    void* implementation = nullptr;
    if (FAILED(buffer->QueryInterface(kVertexBufferImplementationIid, &implementation))) return nullptr;
    return static_cast<VertexBuffer*>(implementation);
}

HRESULT STDMETHODCALLTYPE VertexBuffer::QueryInterface(REFIID riid, void** object) {
    if (!object) return E_POINTER;
    if (IsEqualGUID(riid, kVertexBufferImplementationIid)) {
        *object = this;  // internal: no reference (see above)
        return S_OK;
    }
    if (IsEqualGUID(riid, IID_IUnknown) || IsEqualGUID(riid, IID_IDirect3DResource9) ||
        IsEqualGUID(riid, IID_IDirect3DVertexBuffer9)) {
        *object = static_cast<IDirect3DVertexBuffer9*>(this);
        AddRef();
        return S_OK;
    }
    *object = nullptr;
    return E_NOINTERFACE;
}

HRESULT STDMETHODCALLTYPE VertexBuffer::GetDevice(IDirect3DDevice9** device) { return core_.GetDevice(device); }

HRESULT STDMETHODCALLTYPE VertexBuffer::SetPrivateData(REFGUID guid, const void* data, DWORD size, DWORD flags) {
    return core_.PrivateData().Set(guid, data, size, flags);
}

HRESULT STDMETHODCALLTYPE VertexBuffer::GetPrivateData(REFGUID guid, void* data, DWORD* size) {
    return core_.PrivateData().Get(guid, data, size);
}

HRESULT STDMETHODCALLTYPE VertexBuffer::FreePrivateData(REFGUID guid) { return core_.PrivateData().Free(guid); }

DWORD STDMETHODCALLTYPE VertexBuffer::SetPriority(DWORD priority) {
    const auto guard = OwningDevice()->Guard();
    return core_.Priority().Set(priority);
}

DWORD STDMETHODCALLTYPE VertexBuffer::GetPriority() {
    const auto guard = OwningDevice()->Guard();
    return core_.Priority().Get();
}

// The bytes already live where the renderer reads them: nothing to preload.
void STDMETHODCALLTYPE VertexBuffer::PreLoad() {}

D3DRESOURCETYPE STDMETHODCALLTYPE VertexBuffer::GetType() { return D3DRTYPE_VERTEXBUFFER; }

HRESULT STDMETHODCALLTYPE VertexBuffer::Lock(UINT offsetToLock, UINT sizeToLock, void** data, DWORD flags) {
    const auto guard = OwningDevice()->Guard();
    return core_.Contents().Lock(offsetToLock, sizeToLock, data, flags);
}

HRESULT STDMETHODCALLTYPE VertexBuffer::Unlock() {
    const auto guard = OwningDevice()->Guard();
    return core_.Contents().Unlock();
}

// Format D3DFMT_VERTEXDATA, Type D3DRTYPE_VERTEXBUFFER, and Usage, Pool,
// Size (the Length asked for) and FVF as created.
HRESULT STDMETHODCALLTYPE VertexBuffer::GetDesc(D3DVERTEXBUFFER_DESC* desc) {
    if (!desc) return D3DERR_INVALIDCALL;
    desc->Format = D3DFMT_VERTEXDATA;
    desc->Type = D3DRTYPE_VERTEXBUFFER;
    desc->Usage = core_.Usage();
    desc->Pool = core_.Pool();
    desc->Size = Size();
    desc->FVF = fvf_;
    return D3D_OK;
}

}  // namespace soft9
