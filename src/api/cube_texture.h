// IDirect3DCubeTexture9: six faces of one mipmap chain, levels are Surfaces
// counted through the cube texture (see texture.h).
#pragma once

#include "api/base_texture.h"
#include "api/surface.h"

#include <vector>

namespace soft9 {

class CubeTexture final : public TextureObject<IDirect3DCubeTexture9>, private SurfaceLevelOwner {
public:
    static HRESULT Create(Device* device, const TextureSpec& spec, CubeTexture** texture);

    HRESULT STDMETHODCALLTYPE GetLevelDesc(UINT level, D3DSURFACE_DESC* desc) override;
    HRESULT STDMETHODCALLTYPE GetCubeMapSurface(D3DCUBEMAP_FACES face, UINT level,
                                                IDirect3DSurface9** surface) override;
    HRESULT STDMETHODCALLTYPE LockRect(D3DCUBEMAP_FACES face, UINT level, D3DLOCKED_RECT* lockedRect,
                                       const RECT* rect, DWORD flags) override;
    HRESULT STDMETHODCALLTYPE UnlockRect(D3DCUBEMAP_FACES face, UINT level) override;
    HRESULT STDMETHODCALLTYPE AddDirtyRect(D3DCUBEMAP_FACES face, const RECT* dirtyRect) override;

    LevelMemory Level(UINT face, UINT level) override;
    bool IsLevelLocked(UINT face, UINT level) const override;
    Surface* LevelSurface(UINT face, UINT level) const { return levels_[face * Spec().levels + level].Get(); }

private:
    CubeTexture(Device* device, const TextureSpec& spec, const FormatInfo& info);
    ~CubeTexture() override = default;
    void DestroySelf() override { delete this; }
    bool Valid(D3DCUBEMAP_FACES face, UINT level) const { return UINT(face) < 6 && level < PublicLevels(); }

    IUnknown* CountingObject() override { return static_cast<IDirect3DCubeTexture9*>(this); }
    void LevelLocked(Surface& level, const RECT* rect, DWORD flags) override;
    void LevelUnlocked(Surface& level) override;

    std::vector<HoldPtr<Surface>> levels_;
};

}  // namespace soft9
