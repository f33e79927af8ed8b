// IDirect3DCubeTexture9 (see cube_texture.h).
#include "api/cube_texture.h"

#include "api/device.h"
#include "api/texture.h"

#include <new>

namespace soft9 {

CubeTexture::CubeTexture(Device* device, const TextureSpec& spec, const FormatInfo& info)
    : TextureObject<IDirect3DCubeTexture9>(device, spec, info, IID_IDirect3DCubeTexture9) {}

HRESULT CubeTexture::Create(Device* device, const TextureSpec& spec, CubeTexture** texture) {
    *texture = nullptr;
    const FormatInfo* info = FindFormat(spec.format);
    if (!info) return D3DERR_INVALIDCALL;
    return GuardAllocation([&]() -> HRESULT {
        CubeTexture* object = new CubeTexture(device, spec, *info);
        object->AddHold();
        const HRESULT hr = CreateSurfaceLevels(device, object, spec, 6, &object->levels_);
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

HRESULT STDMETHODCALLTYPE CubeTexture::GetLevelDesc(UINT level, D3DSURFACE_DESC* desc) {
    if (!desc || level >= PublicLevels()) return D3DERR_INVALIDCALL;
    return LevelSurface(0, level)->GetDesc(desc);
}

HRESULT STDMETHODCALLTYPE CubeTexture::GetCubeMapSurface(D3DCUBEMAP_FACES face, UINT level,
                                                         IDirect3DSurface9** surface) {
    if (!surface) return D3DERR_INVALIDCALL;
    *surface = nullptr;
    if (!Valid(face, level)) return D3DERR_INVALIDCALL;
    *surface = LevelSurface(face, level);
    (*surface)->AddRef();
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE CubeTexture::LockRect(D3DCUBEMAP_FACES face, UINT level, D3DLOCKED_RECT* lockedRect,
                                                const RECT* rect, DWORD flags) {
    if (!Valid(face, level)) {
        if (lockedRect) *lockedRect = D3DLOCKED_RECT{0, nullptr};
        return D3DERR_INVALIDCALL;
    }
    return LevelSurface(face, level)->LockRect(lockedRect, rect, flags);
}

HRESULT STDMETHODCALLTYPE CubeTexture::UnlockRect(D3DCUBEMAP_FACES face, UINT level) {
    if (!Valid(face, level)) return D3DERR_INVALIDCALL;
    return LevelSurface(face, level)->UnlockRect();
}

HRESULT STDMETHODCALLTYPE CubeTexture::AddDirtyRect(D3DCUBEMAP_FACES face, const RECT* dirtyRect) {
    const auto guard = OwningDevice()->Guard();
    if (UINT(face) >= 6) return D3DERR_INVALIDCALL;
    if (!dirtyRect) {
        AddDirty(face, nullptr);
        return D3D_OK;
    }
    if (!RectInsideLevel(*dirtyRect, Spec().width, Spec().height)) return D3DERR_INVALIDCALL;
    const D3DBOX box = BoxFromRect(*dirtyRect);
    return GuardAllocation([&]() -> HRESULT {
        AddDirty(face, &box);
        return D3D_OK;
    });
}

LevelMemory CubeTexture::Level(UINT face, UINT level) { return SurfaceLevelMemory(*LevelSurface(face, level)); }

bool CubeTexture::IsLevelLocked(UINT face, UINT level) const { return LevelSurface(face, level)->IsLocked(); }

void CubeTexture::LevelLocked(Surface& level, const RECT* rect, DWORD flags) {
    NoteContentChanged();  // any level, any flags: the application may write
    for (UINT face = 0; face < 6; ++face) {
        if (&level != LevelSurface(face, 0)) continue;
        const D3DBOX box = rect ? BoxFromRect(*rect) : D3DBOX{};
        try {
            NoteTopLevelLock(face, 0, rect ? &box : nullptr, flags);
        } catch (const std::bad_alloc&) {
            AddDirty(face, nullptr);
        }
    }
}

void CubeTexture::LevelUnlocked(Surface& level) {
    for (UINT face = 0; face < 6; ++face) {
        if (&level == LevelSurface(face, 0)) RegenerateIfAutoGen();
    }
}

}  // namespace soft9
