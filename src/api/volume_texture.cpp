// IDirect3DVolumeTexture9 (see volume_texture.h).
#include "api/volume_texture.h"

#include "api/device.h"
#include "api/texture_levels.h"

#include <new>

namespace soft9 {

VolumeTexture::VolumeTexture(Device* device, const TextureSpec& spec, const FormatInfo& info)
    : TextureObject<IDirect3DVolumeTexture9>(device, spec, info, IID_IDirect3DVolumeTexture9) {}

HRESULT VolumeTexture::Create(Device* device, const TextureSpec& spec, VolumeTexture** texture) {
    *texture = nullptr;
    const FormatInfo* info = FindFormat(spec.format);
    if (!info) return D3DERR_INVALIDCALL;
    return GuardAllocation([&]() -> HRESULT {
        VolumeTexture* object = new VolumeTexture(device, spec, *info);
        object->AddHold();
        object->levels_.reserve(spec.levels);
        const bool lockable = spec.pool != D3DPOOL_DEFAULT || (spec.usage & D3DUSAGE_DYNAMIC);
        for (UINT level = 0; level < spec.levels; ++level) {
            D3DVOLUME_DESC desc;
            desc.Format = spec.format;
            desc.Type = D3DRTYPE_VOLUME;
            desc.Usage = spec.usage;
            desc.Pool = spec.pool;
            desc.Width = LevelExtent(spec.width, level);
            desc.Height = LevelExtent(spec.height, level);
            desc.Depth = LevelExtent(spec.depth, level);
            std::unique_ptr<Volume> volume =
                Volume::Create(device, object, desc, lockable, spec.pool != D3DPOOL_DEFAULT);
            if (!volume) {
                object->ReleaseHold();
                return spec.pool == D3DPOOL_DEFAULT ? D3DERR_OUTOFVIDEOMEMORY : E_OUTOFMEMORY;
            }
            object->levels_.push_back(std::move(volume));
        }
        object->StartPublicLife();
        object->ReleaseHold();
        *texture = object;
        return D3D_OK;
    });
}

HRESULT STDMETHODCALLTYPE VolumeTexture::GetLevelDesc(UINT level, D3DVOLUME_DESC* desc) {
    if (!desc || level >= PublicLevels()) return D3DERR_INVALIDCALL;
    return levels_[level]->GetDesc(desc);
}

HRESULT STDMETHODCALLTYPE VolumeTexture::GetVolumeLevel(UINT level, IDirect3DVolume9** volume) {
    if (!volume) return D3DERR_INVALIDCALL;
    *volume = nullptr;
    if (level >= PublicLevels()) return D3DERR_INVALIDCALL;
    *volume = levels_[level].get();
    (*volume)->AddRef();
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE VolumeTexture::LockBox(UINT level, D3DLOCKED_BOX* lockedVolume, const D3DBOX* box,
                                                 DWORD flags) {
    if (level >= PublicLevels()) {
        if (lockedVolume) *lockedVolume = D3DLOCKED_BOX{0, 0, nullptr};
        return D3DERR_INVALIDCALL;
    }
    return levels_[level]->LockBox(lockedVolume, box, flags);
}

HRESULT STDMETHODCALLTYPE VolumeTexture::UnlockBox(UINT level) {
    if (level >= PublicLevels()) return D3DERR_INVALIDCALL;
    return levels_[level]->UnlockBox();
}

HRESULT STDMETHODCALLTYPE VolumeTexture::AddDirtyBox(const D3DBOX* dirtyBox) {
    const auto guard = OwningDevice()->Guard();
    if (!dirtyBox) {
        AddDirty(0, nullptr);
        return D3D_OK;
    }
    const D3DBOX& b = *dirtyBox;
    if (b.Left >= b.Right || b.Top >= b.Bottom || b.Front >= b.Back || b.Right > Spec().width ||
        b.Bottom > Spec().height || b.Back > Spec().depth) {
        return D3DERR_INVALIDCALL;
    }
    return GuardAllocation([&]() -> HRESULT {
        AddDirty(0, dirtyBox);
        return D3D_OK;
    });
}

LevelMemory VolumeTexture::Level(UINT /*face*/, UINT level) {
    Volume& volume = *levels_[level];
    LevelMemory memory;
    memory.data = volume.Data();
    memory.rowPitch = volume.RowPitch();
    memory.slicePitch = volume.SlicePitch();
    memory.width = volume.Desc().Width;
    memory.height = volume.Desc().Height;
    memory.depth = volume.Desc().Depth;
    return memory;
}

bool VolumeTexture::IsLevelLocked(UINT /*face*/, UINT level) const { return levels_[level]->IsLocked(); }

void VolumeTexture::VolumeLocked(Volume& volume, const D3DBOX* box, DWORD flags) {
    NoteContentChanged();  // any level, any flags: the application may write
    if (&volume != levels_[0].get()) return;
    try {
        NoteTopLevelLock(0, 0, box, flags);
    } catch (const std::bad_alloc&) {
        AddDirty(0, nullptr);
    }
}

}  // namespace soft9
