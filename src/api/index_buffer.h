// IDirect3DIndexBuffer9: 16- or 32-bit indices for DrawIndexedPrimitive.
//
// Reference counting follows com_object.h: a buffer made by
// CreateIndexBuffer starts with a public count of 1 and holds a device
// reference while its public count is above 0. The contents and their
// locking are BufferContents (buffer_storage.h), as for vertex buffers.
#pragma once

#include "api/buffer_resource.h"
#include "api/com_object.h"

#include <d3d9.h>

#include <memory>

namespace soft9 {

class Device;

class IndexBuffer final : public IDirect3DIndexBuffer9, public DeviceChildLifetime {
public:
    // Validates nothing (Device::CreateIndexBuffer did) except that memory
    // can be allocated. The new buffer has a public count of 1.
    static HRESULT Create(Device* device, UINT length, DWORD usage, D3DFORMAT format, D3DPOOL pool,
                          IndexBuffer** buffer);

    // The implementation behind an IDirect3DIndexBuffer9 soft9 made, or
    // nullptr for NULL and foreign objects. No reference is added.
    static IndexBuffer* FromInterface(IDirect3DIndexBuffer9* buffer);

    // ---- IUnknown ----
    HRESULT STDMETHODCALLTYPE QueryInterface(REFIID riid, void** object) override;
    ULONG STDMETHODCALLTYPE AddRef() override { return AddRefPublic(); }
    ULONG STDMETHODCALLTYPE Release() override { return ReleasePublic(); }

    // ---- IDirect3DResource9 ----
    HRESULT STDMETHODCALLTYPE GetDevice(IDirect3DDevice9** device) override;
    HRESULT STDMETHODCALLTYPE SetPrivateData(REFGUID guid, const void* data, DWORD size, DWORD flags) override;
    HRESULT STDMETHODCALLTYPE GetPrivateData(REFGUID guid, void* data, DWORD* size) override;
    HRESULT STDMETHODCALLTYPE FreePrivateData(REFGUID guid) override;
    DWORD STDMETHODCALLTYPE SetPriority(DWORD priority) override;
    DWORD STDMETHODCALLTYPE GetPriority() override;
    void STDMETHODCALLTYPE PreLoad() override;
    D3DRESOURCETYPE STDMETHODCALLTYPE GetType() override;

    // ---- IDirect3DIndexBuffer9 ----
    HRESULT STDMETHODCALLTYPE Lock(UINT offsetToLock, UINT sizeToLock, void** data, DWORD flags) override;
    HRESULT STDMETHODCALLTYPE Unlock() override;
    HRESULT STDMETHODCALLTYPE GetDesc(D3DINDEXBUFFER_DESC* desc) override;

    // ---- soft9 internals ----
    Device* OwningDevice() const { return core_.OwningDevice(); }
    D3DFORMAT Format() const { return format_; }
    // 2 for D3DFMT_INDEX16, 4 for D3DFMT_INDEX32.
    UINT IndexSize() const { return format_ == D3DFMT_INDEX32 ? 4 : 2; }
    UINT Size() const { return core_.Contents().Size(); }
    bool IsLocked() const { return core_.Contents().IsLocked(); }
    // What a draw recorded now reads (see VertexBuffer::CurrentStorage).
    std::shared_ptr<BufferStorage> CurrentStorage() const { return core_.Contents().Current(); }
    const BufferContents& Contents() const { return core_.Contents(); }

private:
    IndexBuffer(Device* device, DWORD usage, D3DFORMAT format, D3DPOOL pool, std::shared_ptr<BufferStorage> storage);
    ~IndexBuffer() override = default;
    void DestroySelf() override { delete this; }

    BufferResource core_;
    const D3DFORMAT format_;
};

}  // namespace soft9
