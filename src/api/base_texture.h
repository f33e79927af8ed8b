// What IDirect3DTexture9, IDirect3DCubeTexture9 and IDirect3DVolumeTexture9
// share (IDirect3DBaseTexture9 and IDirect3DResource9): description, level
// counts, LOD, priority, private data, automatic mipmap generation, dirty
// regions (kept on level 0 only, as D3D9 documents), and the reference
// count the levels forward to.
//
// Lifetime follows com_object.h; in addition a D3DPOOL_DEFAULT texture is
// counted in Device::AddDefaultPoolResource while the application holds it
// (public count above 0), so Reset refuses while one lives and a texture the
// application released but the device still binds does not block Reset.
#pragma once

#include "api/com_object.h"
#include "api/device_resource.h"
#include "core/format/format_info.h"
#include "core/texture/decoded_shadow.h"

#include <d3d9.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace soft9 {

class Device;

struct TextureSpec {
    D3DRESOURCETYPE type = D3DRTYPE_TEXTURE;
    D3DFORMAT format = D3DFMT_UNKNOWN;
    DWORD usage = 0;
    D3DPOOL pool = D3DPOOL_DEFAULT;
    UINT width = 0, height = 0, depth = 1;
    UINT levels = 1;  // stored levels (an AUTOGENMIPMAP texture stores its full chain)
    bool autoGen = false;  // sub-levels generated (GetLevelCount answers 1)
};

// One level of one face, as memory (for copies and mipmap generation).
struct LevelMemory {
    uint8_t* data = nullptr;
    size_t rowPitch = 0;    // bytes between rows of blocks
    size_t slicePitch = 0;  // bytes between depth slices
    UINT width = 0, height = 0, depth = 1;
};

class TextureBase : public DeviceChildLifetime {
public:
    // The implementation behind an IDirect3DBaseTexture9 soft9 made, or
    // nullptr for NULL and foreign objects. No reference is added.
    static TextureBase* FromInterface(IDirect3DBaseTexture9* texture);

    virtual IDirect3DBaseTexture9* Interface() = 0;
    virtual LevelMemory Level(UINT face, UINT level) = 0;
    virtual bool IsLevelLocked(UINT face, UINT level) const = 0;

    Device* OwningDevice() const { return device_; }
    const TextureSpec& Spec() const { return spec_; }
    const FormatInfo& Info() const { return *info_; }
    UINT Faces() const { return spec_.type == D3DRTYPE_CUBETEXTURE ? 6 : 1; }
    // The levels the application sees.
    UINT PublicLevels() const { return spec_.autoGen ? 1 : spec_.levels; }
    UINT LevelWidth(UINT level) const;
    UINT LevelHeight(UINT level) const;
    UINT LevelDepth(UINT level) const;

    // ---- shared COM behaviour (the interface classes forward here) ----
    ULONG AddRefTexture();
    ULONG ReleaseTexture();
    HRESULT GetDeviceImpl(IDirect3DDevice9** device);
    DWORD SetPriorityImpl(DWORD priority);
    DWORD GetPriorityImpl();
    DWORD SetLODImpl(DWORD lod);
    DWORD GetLODImpl();
    HRESULT SetAutoGenFilterTypeImpl(D3DTEXTUREFILTERTYPE filter);
    D3DTEXTUREFILTERTYPE GetAutoGenFilterTypeImpl();
    void GenerateMipSubLevelsImpl();
    PrivateDataStore& PrivateData() { return privateData_; }

    // ---- dirty regions (level 0, per face) ----
    // box NULL: the whole face. Boxes are clipped to level 0.
    void AddDirty(UINT face, const D3DBOX* box);
    void ClearDirty();
    bool WholeDirty(UINT face) const { return dirty_[face].whole; }
    const std::vector<D3DBOX>& DirtyBoxes(UINT face) const { return dirty_[face].boxes; }
    // Level-0 lock bookkeeping for the interface classes: records the dirty
    // region (unless NO_DIRTY_UPDATE or READONLY).
    void NoteTopLevelLock(UINT face, UINT level, const D3DBOX* box, DWORD flags);
    // Regenerates the sub-levels of an AUTOGENMIPMAP texture from level 0.
    void RegenerateIfAutoGen();
    // Draws into level 0 of an AUTOGENMIPMAP render-target texture leave its
    // sub-levels stale; they are regenerated once, when the texture is next
    // sampled (or GenerateMipSubLevels asks), not after every draw.
    void MarkSubLevelsStale() { subLevelsStale_ = spec_.autoGen; }
    void RefreshStaleSubLevels() {
        if (subLevelsStale_) RegenerateIfAutoGen();
        subLevelsStale_ = false;
    }

    // ---- the decoded copy sampling reads (core/texture/decoded_shadow.h) ----
    // Every write to the texture's memory calls this: locks of any level
    // (whatever the flags), dirty regions (which every device copy into a
    // level records), mipmap generation, UpdateTexture.
    void NoteContentChanged() { shadow_.NoteContentChanged(); }
    // The shadow draw setup may sample, or nullptr: for formats sampled
    // directly, textures a draw can write (RENDERTARGET, DEPTHSTENCIL),
    // DYNAMIC ones (rewritten too often to pay a whole decode per change),
    // those outside DEFAULT and MANAGED, and while a level is locked (the
    // lock's writes are still to come).
    DecodedShadow* SamplingShadow();

    // The texture behind a level surface, with the face and level it is, or
    // nullptr for surfaces that are no texture level.
    static TextureBase* OfLevel(const class Surface& surface, UINT* face, UINT* level);

protected:
    TextureBase(Device* device, const TextureSpec& spec, const FormatInfo& info);
    ~TextureBase() override = default;
    // Counted in the device's live DEFAULT-pool resources from creation.
    void StartPublicLife();

private:
    struct Dirty {
        bool whole = true;  // a new texture is entirely dirty
        std::vector<D3DBOX> boxes;
    };

    Device* const device_;
    const TextureSpec spec_;
    bool subLevelsStale_ = false;
    const FormatInfo* info_;
    DWORD lod_ = 0;
    D3DTEXTUREFILTERTYPE autoGenFilter_;
    Dirty dirty_[6];
    DecodedShadow shadow_;
    PrivateDataStore privateData_;
    ResourcePriority priority_;
};

// The IID QueryInterface answers with the TextureBase pointer (no reference):
// how soft9 recognises its own textures. Not a public interface.
extern const GUID kTextureImplementationIid;

// The IUnknown, IDirect3DResource9 and IDirect3DBaseTexture9 methods of a
// texture interface `ComInterface`, written once.
template <class ComInterface>
class TextureObject : public ComInterface, public TextureBase {
public:
    HRESULT STDMETHODCALLTYPE QueryInterface(REFIID riid, void** object) override {
        if (!object) return E_POINTER;
        if (IsEqualGUID(riid, kTextureImplementationIid)) {
            *object = static_cast<TextureBase*>(this);
            return S_OK;
        }
        if (IsEqualGUID(riid, IID_IUnknown) || IsEqualGUID(riid, IID_IDirect3DResource9) ||
            IsEqualGUID(riid, IID_IDirect3DBaseTexture9) || IsEqualGUID(riid, *iid_)) {
            *object = static_cast<ComInterface*>(this);
            AddRefTexture();
            return S_OK;
        }
        *object = nullptr;
        return E_NOINTERFACE;
    }
    ULONG STDMETHODCALLTYPE AddRef() override { return AddRefTexture(); }
    ULONG STDMETHODCALLTYPE Release() override { return ReleaseTexture(); }

    HRESULT STDMETHODCALLTYPE GetDevice(IDirect3DDevice9** device) override { return GetDeviceImpl(device); }
    HRESULT STDMETHODCALLTYPE SetPrivateData(REFGUID guid, const void* data, DWORD size, DWORD flags) override {
        return PrivateData().Set(guid, data, size, flags);
    }
    HRESULT STDMETHODCALLTYPE GetPrivateData(REFGUID guid, void* data, DWORD* size) override {
        return PrivateData().Get(guid, data, size);
    }
    HRESULT STDMETHODCALLTYPE FreePrivateData(REFGUID guid) override { return PrivateData().Free(guid); }
    DWORD STDMETHODCALLTYPE SetPriority(DWORD priority) override { return SetPriorityImpl(priority); }
    DWORD STDMETHODCALLTYPE GetPriority() override { return GetPriorityImpl(); }
    // Textures live in memory the renderer reads directly: nothing to load.
    void STDMETHODCALLTYPE PreLoad() override {}
    D3DRESOURCETYPE STDMETHODCALLTYPE GetType() override { return Spec().type; }

    DWORD STDMETHODCALLTYPE SetLOD(DWORD lod) override { return SetLODImpl(lod); }
    DWORD STDMETHODCALLTYPE GetLOD() override { return GetLODImpl(); }
    DWORD STDMETHODCALLTYPE GetLevelCount() override { return PublicLevels(); }
    HRESULT STDMETHODCALLTYPE SetAutoGenFilterType(D3DTEXTUREFILTERTYPE filter) override {
        return SetAutoGenFilterTypeImpl(filter);
    }
    D3DTEXTUREFILTERTYPE STDMETHODCALLTYPE GetAutoGenFilterType() override { return GetAutoGenFilterTypeImpl(); }
    void STDMETHODCALLTYPE GenerateMipSubLevels() override { GenerateMipSubLevelsImpl(); }

    IDirect3DBaseTexture9* Interface() override { return this; }

protected:
    TextureObject(Device* device, const TextureSpec& spec, const FormatInfo& info, const GUID& iid)
        : TextureBase(device, spec, info), iid_(&iid) {}

private:
    const GUID* iid_;
};

}  // namespace soft9
