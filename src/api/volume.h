// IDirect3DVolume9: one level of a volume texture. Volumes exist only as
// levels, so AddRef/Release always change the volume texture's count and
// GetContainer answers for it.
#pragma once

#include "api/device_resource.h"
#include "api/surface_memory.h"
#include "core/format/format_info.h"

#include <d3d9.h>

#include <memory>

namespace soft9 {

class Device;
class VolumeTexture;

class Volume final : public IDirect3DVolume9 {
public:
    // nullptr when memory cannot be had. `partialBlockLocks`: boxes may cut
    // DXT blocks (levels outside D3DPOOL_DEFAULT, as for texture levels).
    static std::unique_ptr<Volume> Create(Device* device, IDirect3DVolumeTexture9* container,
                                          const D3DVOLUME_DESC& desc, bool lockable, bool partialBlockLocks);
    ~Volume();

    HRESULT STDMETHODCALLTYPE QueryInterface(REFIID riid, void** object) override;
    ULONG STDMETHODCALLTYPE AddRef() override;
    ULONG STDMETHODCALLTYPE Release() override;
    HRESULT STDMETHODCALLTYPE GetDevice(IDirect3DDevice9** device) override;
    HRESULT STDMETHODCALLTYPE SetPrivateData(REFGUID guid, const void* data, DWORD size, DWORD flags) override;
    HRESULT STDMETHODCALLTYPE GetPrivateData(REFGUID guid, void* data, DWORD* size) override;
    HRESULT STDMETHODCALLTYPE FreePrivateData(REFGUID guid) override;
    HRESULT STDMETHODCALLTYPE GetContainer(REFIID riid, void** container) override;
    HRESULT STDMETHODCALLTYPE GetDesc(D3DVOLUME_DESC* desc) override;
    HRESULT STDMETHODCALLTYPE LockBox(D3DLOCKED_BOX* lockedVolume, const D3DBOX* box, DWORD flags) override;
    HRESULT STDMETHODCALLTYPE UnlockBox() override;

    const D3DVOLUME_DESC& Desc() const { return desc_; }
    bool IsLocked() const { return locked_; }
    uint8_t* Data() const { return memory_->Data(); }
    size_t RowPitch() const { return memory_->Pitch(); }
    size_t SlicePitch() const { return memory_->Pitch() * blockRows_; }

private:
    Volume(Device* device, IDirect3DVolumeTexture9* container, const D3DVOLUME_DESC& desc, const FormatInfo& info,
           std::unique_ptr<SurfaceMemory> memory, bool lockable, bool partialBlockLocks);
    bool ValidBox(const D3DBOX& box) const;

    Device* const device_;
    IDirect3DVolumeTexture9* const container_;  // not referenced: it owns this volume
    const D3DVOLUME_DESC desc_;
    const FormatInfo* info_;
    std::unique_ptr<SurfaceMemory> memory_;
    const unsigned blockRows_;  // rows of blocks in one slice
    const bool lockable_;
    const bool partialBlockLocks_;
    bool locked_ = false;
    PrivateDataStore privateData_;
};

}  // namespace soft9
