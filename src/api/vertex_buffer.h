// IDirect3DVertexBuffer9: bytes of vertex data, FVF or non-FVF.
//
// Reference counting follows com_object.h: a buffer made by
// CreateVertexBuffer starts with a public count of 1 and holds a device
// reference while its public count is above 0. The contents and their
// locking (DISCARD renaming, nested locks) are BufferContents
// (buffer_storage.h).
#pragma once

#include "api/buffer_resource.h"
#include "api/com_object.h"

#include <d3d9.h>

#include <memory>

namespace soft9 {

class Device;

class VertexBuffer final : public IDirect3DVertexBuffer9, public DeviceChildLifetime {
public:
    // Validates nothing (Device::CreateVertexBuffer did) except that memory
    // can be allocated. The new buffer has a public count of 1.
    static HRESULT Create(Device* device, UINT length, DWORD usage, DWORD fvf, D3DPOOL pool, VertexBuffer** buffer);

    // The implementation behind an IDirect3DVertexBuffer9 soft9 made, or
    // nullptr for NULL and foreign objects. No reference is added.
    static VertexBuffer* FromInterface(IDirect3DVertexBuffer9* buffer);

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

    // ---- IDirect3DVertexBuffer9 ----
    HRESULT STDMETHODCALLTYPE Lock(UINT offsetToLock, UINT sizeToLock, void** data, DWORD flags) override;
    HRESULT STDMETHODCALLTYPE Unlock() override;
    HRESULT STDMETHODCALLTYPE GetDesc(D3DVERTEXBUFFER_DESC* desc) override;

    // ---- soft9 internals ----
    Device* OwningDevice() const { return core_.OwningDevice(); }
    DWORD Fvf() const { return fvf_; }
    UINT Size() const { return core_.Contents().Size(); }
    // Draws fail while a bound buffer is locked ("DrawPrimitive calls will
    // not succeed with any outstanding lock count").
    bool IsLocked() const { return core_.Contents().IsLocked(); }
    // What a draw recorded now reads: the draw keeps this copy, so a later
    // DISCARD lock renames instead of changing the bytes under it.
    std::shared_ptr<BufferStorage> CurrentStorage() const { return core_.Contents().Current(); }
    const BufferContents& Contents() const { return core_.Contents(); }

private:
    VertexBuffer(Device* device, DWORD usage, DWORD fvf, D3DPOOL pool, std::shared_ptr<BufferStorage> storage);
    ~VertexBuffer() override = default;
    void DestroySelf() override { delete this; }

    BufferResource core_;
    const DWORD fvf_;
};

}  // namespace soft9
