// IDirect3DVolumeTexture9: a 3D mipmap chain of Volumes. AUTOGENMIPMAP is
// not available for volume textures (the device refuses it).
#pragma once

#include "api/base_texture.h"
#include "api/volume.h"

#include <memory>
#include <vector>

namespace soft9 {

class VolumeTexture final : public TextureObject<IDirect3DVolumeTexture9> {
public:
    static HRESULT Create(Device* device, const TextureSpec& spec, VolumeTexture** texture);
    static VolumeTexture* FromVolumeContainer(IDirect3DVolumeTexture9* container) {
        return static_cast<VolumeTexture*>(container);
    }

    HRESULT STDMETHODCALLTYPE GetLevelDesc(UINT level, D3DVOLUME_DESC* desc) override;
    HRESULT STDMETHODCALLTYPE GetVolumeLevel(UINT level, IDirect3DVolume9** volume) override;
    HRESULT STDMETHODCALLTYPE LockBox(UINT level, D3DLOCKED_BOX* lockedVolume, const D3DBOX* box,
                                      DWORD flags) override;
    HRESULT STDMETHODCALLTYPE UnlockBox(UINT level) override;
    HRESULT STDMETHODCALLTYPE AddDirtyBox(const D3DBOX* dirtyBox) override;

    LevelMemory Level(UINT face, UINT level) override;
    bool IsLevelLocked(UINT face, UINT level) const override;
    // Called by a level after a successful LockBox (dirty regions).
    void VolumeLocked(Volume& volume, const D3DBOX* box, DWORD flags);

private:
    VolumeTexture(Device* device, const TextureSpec& spec, const FormatInfo& info);
    ~VolumeTexture() override = default;
    void DestroySelf() override { delete this; }

    std::vector<std::unique_ptr<Volume>> levels_;
};

}  // namespace soft9
