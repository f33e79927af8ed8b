// IDirect3DTexture9 (see texture.h).
#include "api/texture.h"

#include "api/device.h"
#include "api/texture_levels.h"

#include <new>

namespace soft9 {

HRESULT CreateSurfaceLevels(Device* device, SurfaceLevelOwner* owner, const TextureSpec& spec, UINT faces,
                            std::vector<HoldPtr<Surface>>* levels) {
    const FormatInfo* info = FindFormat(spec.format);
    if (!info) return D3DERR_INVALIDCALL;
    const bool dynamicOrNotDefault = spec.pool != D3DPOOL_DEFAULT || (spec.usage & D3DUSAGE_DYNAMIC);
    try {
        levels->reserve(size_t(faces) * spec.levels);  // so that emplace_back below cannot throw
    } catch (const std::bad_alloc&) {
        return E_OUTOFMEMORY;
    }
    for (UINT face = 0; face < faces; ++face) {
        for (UINT level = 0; level < spec.levels; ++level) {
            SurfaceSpec surfaceSpec;
            surfaceSpec.format = spec.format;
            surfaceSpec.width = LevelExtent(spec.width, level);
            surfaceSpec.height = LevelExtent(spec.height, level);
            surfaceSpec.usage = spec.usage;
            surfaceSpec.pool = spec.pool;
            // "Textures placed in the D3DPOOL_DEFAULT pool cannot be locked
            // unless they are dynamic"; depth textures only in the lockable
            // depth formats.
            surfaceSpec.lockable =
                dynamicOrNotDefault && (info->kind != FormatKind::Depth || info->lockable);
            surfaceSpec.partialBlockLocks = spec.pool != D3DPOOL_DEFAULT;
            Surface* created = nullptr;
            if (const HRESULT hr = Surface::CreateLevel(device, owner, surfaceSpec, &created); FAILED(hr)) return hr;
            levels->emplace_back(created);
            created->ReleaseHold();  // the vector keeps the texture's hold
        }
    }
    return D3D_OK;
}

bool RectInsideLevel(const RECT& rect, UINT width, UINT height) {
    return rect.left >= 0 && rect.top >= 0 && rect.left < rect.right && rect.top < rect.bottom &&
           UINT(rect.right) <= width && UINT(rect.bottom) <= height;
}

D3DBOX BoxFromRect(const RECT& rect) {
    return D3DBOX{UINT(rect.left), UINT(rect.top), UINT(rect.right), UINT(rect.bottom), 0, 1};
}

LevelMemory SurfaceLevelMemory(Surface& surface) {
    LevelMemory memory;
    memory.data = surface.Data();
    memory.rowPitch = surface.Pitch();
    memory.slicePitch = surface.Pitch() * ((surface.Height() + surface.Info().blockHeight - 1) /
                                            surface.Info().blockHeight);
    memory.width = surface.Width();
    memory.height = surface.Height();
    memory.depth = 1;
    return memory;
}

Texture::Texture(Device* device, const TextureSpec& spec, const FormatInfo& info)
    : TextureObject<IDirect3DTexture9>(device, spec, info, IID_IDirect3DTexture9) {}

HRESULT Texture::Create(Device* device, const TextureSpec& spec, Texture** texture) {
    *texture = nullptr;
    const FormatInfo* info = FindFormat(spec.format);
    if (!info) return D3DERR_INVALIDCALL;
    return GuardAllocation([&]() -> HRESULT {
        Texture* object = new Texture(device, spec, *info);
        object->AddHold();  // held while the levels are made
        const HRESULT hr = CreateSurfaceLevels(device, object, spec, 1, &object->levels_);
        if (FAILED(hr)) {
            object->ReleaseHold();
            return hr;
        }
        object->StartPublicLife();
        object->ReleaseHold();
        *texture = object;
        return D3D_OK;
    });
}

HRESULT STDMETHODCALLTYPE Texture::GetLevelDesc(UINT level, D3DSURFACE_DESC* desc) {
    if (!desc || level >= PublicLevels()) return D3DERR_INVALIDCALL;
    return levels_[level]->GetDesc(desc);
}

HRESULT STDMETHODCALLTYPE Texture::GetSurfaceLevel(UINT level, IDirect3DSurface9** surface) {
    if (!surface) return D3DERR_INVALIDCALL;
    *surface = nullptr;
    if (level >= PublicLevels()) return D3DERR_INVALIDCALL;
    *surface = levels_[level].Get();
    (*surface)->AddRef();
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Texture::LockRect(UINT level, D3DLOCKED_RECT* lockedRect, const RECT* rect, DWORD flags) {
    if (level >= PublicLevels()) {
        if (lockedRect) *lockedRect = D3DLOCKED_RECT{0, nullptr};
        return D3DERR_INVALIDCALL;
    }
    return levels_[level]->LockRect(lockedRect, rect, flags);
}

HRESULT STDMETHODCALLTYPE Texture::UnlockRect(UINT level) {
    if (level >= PublicLevels()) return D3DERR_INVALIDCALL;
    return levels_[level]->UnlockRect();
}

// NULL marks the whole texture dirty; a rectangle must lie inside level 0.
HRESULT STDMETHODCALLTYPE Texture::AddDirtyRect(const RECT* dirtyRect) {
    const auto guard = OwningDevice()->Guard();
    if (!dirtyRect) {
        AddDirty(0, nullptr);
        return D3D_OK;
    }
    if (!RectInsideLevel(*dirtyRect, Spec().width, Spec().height)) return D3DERR_INVALIDCALL;
    const D3DBOX box = BoxFromRect(*dirtyRect);
    return GuardAllocation([&]() -> HRESULT {
        AddDirty(0, &box);
        return D3D_OK;
    });
}

LevelMemory Texture::Level(UINT /*face*/, UINT level) { return SurfaceLevelMemory(*levels_[level]); }

bool Texture::IsLevelLocked(UINT /*face*/, UINT level) const { return levels_[level]->IsLocked(); }

void Texture::LevelLocked(Surface& level, const RECT* rect, DWORD flags) {
    NoteContentChanged();  // any level, any flags: the application may write
    if (&level != levels_[0].Get()) return;
    const D3DBOX box = rect ? BoxFromRect(*rect) : D3DBOX{};
    try {
        NoteTopLevelLock(0, 0, rect ? &box : nullptr, flags);
    } catch (const std::bad_alloc&) {
        AddDirty(0, nullptr);  // cannot record the box: everything is dirty
    }
}

void Texture::LevelUnlocked(Surface& level) {
    if (&level == levels_[0].Get()) RegenerateIfAutoGen();
}

}  // namespace soft9
