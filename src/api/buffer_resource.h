// What IDirect3DVertexBuffer9 and IDirect3DIndexBuffer9 share apart from
// their COM identity: creation rules, the device link, private data,
// priority, D3DPOOL_DEFAULT accounting and the lockable contents.
#pragma once

#include "api/buffer_storage.h"
#include "api/device_resource.h"

#include <d3d9.h>

#include <memory>

namespace soft9 {

class Device;

// The CreateVertexBuffer / CreateIndexBuffer rules common to both:
//  - Length 0 is refused (D3DERR_INVALIDCALL; Wine answers E_INVALIDARG);
//  - Pool DEFAULT, MANAGED or SYSTEMMEM; "Do not set to D3DPOOL_SCRATCH"
//    (D3DERR_INVALIDCALL, as Wine answers); MANAGED "is not valid with
//    IDirect3DDevice9Ex"; values D3DPOOL does not define are refused;
//  - Usage: the buffer usages WRITEONLY, SOFTWAREPROCESSING, DONOTCLIP,
//    POINTS, RTPATCHES, NPATCHES, DYNAMIC (recorded, hints for a CPU
//    renderer). RENDERTARGET and DEPTHSTENCIL are refused (Windows and Wine
//    answer D3DERR_INVALIDCALL), and so are texture-only and undefined bits
//    (soft9's choice: they have no meaning for a buffer; Wine accepts them);
//  - DYNAMIC with MANAGED is refused: "a system-managed vertex or index
//    buffer cannot be declared dynamic" (seed L1106, D3DUSAGE);
//  - pSharedHandle must be NULL ("Reserved"; 9Ex sharing has no meaning for
//    a software device, as for surfaces).
// SOFTWAREPROCESSING is accepted on every device: all vertex processing is
// done on the CPU (the seed's inventory recommends accepting it).
HRESULT ValidateBufferCreation(const Device& device, UINT length, DWORD usage, D3DPOOL pool,
                               const HANDLE* sharedHandle);

class BufferResource {
public:
    BufferResource(Device* device, DWORD usage, D3DPOOL pool, std::shared_ptr<BufferStorage> storage);
    ~BufferResource();
    BufferResource(const BufferResource&) = delete;
    BufferResource& operator=(const BufferResource&) = delete;

    // Storage for a new buffer of `length` bytes, or the error Create
    // returns (D3DERR_OUTOFVIDEOMEMORY for DEFAULT, E_OUTOFMEMORY otherwise,
    // as for surfaces).
    static HRESULT AllocateStorage(UINT length, D3DPOOL pool, std::shared_ptr<BufferStorage>* storage);

    // A D3DPOOL_DEFAULT buffer counts in the device's live DEFAULT-pool
    // resources (Reset refuses while any lives) from creation to deletion.
    void CountAsDefaultPoolIfNeeded();

    Device* OwningDevice() const { return device_; }
    DWORD Usage() const { return usage_; }
    D3DPOOL Pool() const { return pool_; }
    bool IsDynamic() const { return (usage_ & D3DUSAGE_DYNAMIC) != 0; }

    HRESULT GetDevice(IDirect3DDevice9** device) const;
    PrivateDataStore& PrivateData() { return privateData_; }
    ResourcePriority& Priority() { return priority_; }
    BufferContents& Contents() { return contents_; }
    const BufferContents& Contents() const { return contents_; }

private:
    Device* const device_;
    const DWORD usage_;
    const D3DPOOL pool_;
    bool countedAsDefaultPool_ = false;
    PrivateDataStore privateData_;
    ResourcePriority priority_;
    BufferContents contents_;
};

}  // namespace soft9
