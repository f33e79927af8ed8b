// IDirect3DTexture9: a 2D mipmap chain whose levels are Surfaces (their
// container is the texture, their AddRef/Release change the texture's count).
#pragma once

#include "api/base_texture.h"
#include "api/surface.h"

#include <vector>

namespace soft9 {

// Makes faces x spec.levels level surfaces (face-major) for a texture, with
// the texture's usage and pool in their descriptions and its pool's lock
// rules: D3DPOOL_DEFAULT levels lock only when D3DUSAGE_DYNAMIC, and only on
// whole DXT blocks; levels of the other pools lock on any rectangle.
HRESULT CreateSurfaceLevels(Device* device, SurfaceLevelOwner* owner, const TextureSpec& spec, UINT faces,
                            std::vector<HoldPtr<Surface>>* levels);

// Validates a dirty or lock rectangle against a level: non-empty and inside.
bool RectInsideLevel(const RECT& rect, UINT width, UINT height);
D3DBOX BoxFromRect(const RECT& rect);

class Texture final : public TextureObject<IDirect3DTexture9>, private SurfaceLevelOwner {
public:
    // The texture with its public count at 1; spec validated by the device.
    static HRESULT Create(Device* device, const TextureSpec& spec, Texture** texture);

    HRESULT STDMETHODCALLTYPE GetLevelDesc(UINT level, D3DSURFACE_DESC* desc) override;
    HRESULT STDMETHODCALLTYPE GetSurfaceLevel(UINT level, IDirect3DSurface9** surface) override;
    HRESULT STDMETHODCALLTYPE LockRect(UINT level, D3DLOCKED_RECT* lockedRect, const RECT* rect,
                                       DWORD flags) override;
    HRESULT STDMETHODCALLTYPE UnlockRect(UINT level) override;
    HRESULT STDMETHODCALLTYPE AddDirtyRect(const RECT* dirtyRect) override;

    LevelMemory Level(UINT face, UINT level) override;
    bool IsLevelLocked(UINT face, UINT level) const override;
    Surface* LevelSurface(UINT level) const { return levels_[level].Get(); }

private:
    Texture(Device* device, const TextureSpec& spec, const FormatInfo& info);
    ~Texture() override = default;
    void DestroySelf() override { delete this; }

    IUnknown* CountingObject() override { return static_cast<IDirect3DTexture9*>(this); }
    void LevelLocked(Surface& level, const RECT* rect, DWORD flags) override;
    void LevelUnlocked(Surface& level) override;

    std::vector<HoldPtr<Surface>> levels_;
};

// The memory of a level surface.
LevelMemory SurfaceLevelMemory(Surface& surface);

}  // namespace soft9
