// IDirect3DIndexBuffer9: creation, COM identity, IDirect3DResource9,
// Lock/Unlock (BufferContents) and GetDesc.
#include "api/index_buffer.h"

#include "api/device.h"

#include <new>

namespace soft9 {
namespace {

// Answers QueryInterface with the implementation pointer, without a
// reference: how soft9 recognises its own index buffers (SetIndices).
// Not a public interface.
// {2c7f5b93-8e14-4d6a-b3f0-7a9e1c4d6b58}
constexpr GUID kIndexBufferImplementationIid = {
    0x2c7f5b93, 0x8e14, 0x4d6a, {0xb3, 0xf0, 0x7a, 0x9e, 0x1c, 0x4d, 0x6b, 0x58}};

}  // namespace

IndexBuffer::IndexBuffer(Device* device, DWORD usage, D3DFORMAT format, D3DPOOL pool,
                           std::shared_ptr<BufferStorage> storage)
    : DeviceChildLifetime(static_cast<IDirect3DDevice9Ex*>(device)),
      core_(device, usage, pool, std::move(storage)),
      format_(format) {}

HRESULT IndexBuffer::Create(Device* device, UINT length, DWORD usage, D3DFORMAT format, D3DPOOL pool,
                             IndexBuffer** buffer) {
    *buffer = nullptr;
    std::shared_ptr<BufferStorage> storage;
    const HRESULT hr = BufferResource::AllocateStorage(length, pool, &storage);
    if (FAILED(hr)) return hr;
    IndexBuffer* object = new (std::nothrow) IndexBuffer(device, usage, format, pool, std::move(storage));
    if (!object) return E_OUTOFMEMORY;
    object->core_.CountAsDefaultPoolIfNeeded();
    object->AddRefPublic();
    *buffer = object;
    return D3D_OK;
}

IndexBuffer* IndexBuffer::FromInterface(IDirect3DIndexBuffer9* buffer) {
    if (!buffer) return nullptr;
    void* implementation = nullptr;
    if (FAILED(buffer->QueryInterface(kIndexBufferImplementationIid, &implementation))) return nullptr;
    return static_cast<IndexBuffer*>(implementation);
}

HRESULT STDMETHODCALLTYPE IndexBuffer::QueryInterface(REFIID riid, void** object) {
    if (!object) return E_POINTER;
    if (IsEqualGUID(riid, kIndexBufferImplementationIid)) {
        *object = this;  // internal: no reference (see above)
        return S_OK;
    }
    if (IsEqualGUID(riid, IID_IUnknown) || IsEqualGUID(riid, IID_IDirect3DResource9) ||
        IsEqualGUID(riid, IID_IDirect3DIndexBuffer9)) {
        *object = static_cast<IDirect3DIndexBuffer9*>(this);
        AddRef();
        return S_OK;
    }
    *object = nullptr;
    return E_NOINTERFACE;
}

HRESULT STDMETHODCALLTYPE IndexBuffer::GetDevice(IDirect3DDevice9** device) { return core_.GetDevice(device); }

HRESULT STDMETHODCALLTYPE IndexBuffer::SetPrivateData(REFGUID guid, const void* data, DWORD size, DWORD flags) {
    return core_.PrivateData().Set(guid, data, size, flags);
}

HRESULT STDMETHODCALLTYPE IndexBuffer::GetPrivateData(REFGUID guid, void* data, DWORD* size) {
    return core_.PrivateData().Get(guid, data, size);
}

HRESULT STDMETHODCALLTYPE IndexBuffer::FreePrivateData(REFGUID guid) { return core_.PrivateData().Free(guid); }

DWORD STDMETHODCALLTYPE IndexBuffer::SetPriority(DWORD priority) {
    const auto guard = OwningDevice()->Guard();
    return core_.Priority().Set(priority);
}

DWORD STDMETHODCALLTYPE IndexBuffer::GetPriority() {
    const auto guard = OwningDevice()->Guard();
    return core_.Priority().Get();
}

// The bytes already live where the renderer reads them: nothing to preload.
void STDMETHODCALLTYPE IndexBuffer::PreLoad() {}

D3DRESOURCETYPE STDMETHODCALLTYPE IndexBuffer::GetType() { return D3DRTYPE_INDEXBUFFER; }

HRESULT STDMETHODCALLTYPE IndexBuffer::Lock(UINT offsetToLock, UINT sizeToLock, void** data, DWORD flags) {
    const auto guard = OwningDevice()->Guard();
    return core_.Contents().Lock(offsetToLock, sizeToLock, data, flags);
}

HRESULT STDMETHODCALLTYPE IndexBuffer::Unlock() {
    const auto guard = OwningDevice()->Guard();
    return core_.Contents().Unlock();
}

// Format (D3DFMT_INDEX16 or D3DFMT_INDEX32), Type D3DRTYPE_INDEXBUFFER, and
// Usage, Pool and Size (the Length asked for) as created.
HRESULT STDMETHODCALLTYPE IndexBuffer::GetDesc(D3DINDEXBUFFER_DESC* desc) {
    if (!desc) return D3DERR_INVALIDCALL;
    desc->Format = format_;
    desc->Type = D3DRTYPE_INDEXBUFFER;
    desc->Usage = core_.Usage();
    desc->Pool = core_.Pool();
    desc->Size = Size();
    return D3D_OK;
}

}  // namespace soft9
