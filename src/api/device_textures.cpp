// Device methods for textures: CreateTexture/CreateCubeTexture/CreateVolumeTexture, UpdateTexture,
// SetTexture/GetTexture, palettes.
#include "api/device.h"

#include "api/cube_texture.h"
#include "api/present_parameters.h"
#include "api/texture.h"
#include "api/texture_levels.h"
#include "api/video_memory.h"
#include "api/volume_texture.h"

#include <algorithm>
#include <cstring>

namespace soft9 {
namespace {

// The 9Ex-only usages ("This flag is available in Direct3D 9Ex only").
constexpr DWORD kExUsageFlags = D3DUSAGE_RESTRICTED_CONTENT | D3DUSAGE_RESTRICT_SHARED_RESOURCE |
                                D3DUSAGE_RESTRICT_SHARED_RESOURCE_DRIVER | D3DUSAGE_TEXTAPI;
// The usages a texture may carry. WRITEONLY and SOFTWAREPROCESSING are hints
// without effect on a CPU device; they are kept in the description.
constexpr DWORD kTextureUsages = D3DUSAGE_RENDERTARGET | D3DUSAGE_DEPTHSTENCIL | D3DUSAGE_DYNAMIC |
                                 D3DUSAGE_AUTOGENMIPMAP | D3DUSAGE_DMAP | D3DUSAGE_WRITEONLY |
                                 D3DUSAGE_SOFTWAREPROCESSING | kExUsageFlags;
// The usages CheckDeviceFormat answers for.
constexpr DWORD kFormatUsages =
    D3DUSAGE_RENDERTARGET | D3DUSAGE_DEPTHSTENCIL | D3DUSAGE_DYNAMIC | D3DUSAGE_AUTOGENMIPMAP | D3DUSAGE_DMAP;

// SetTexture's sampler numbers to binding slots, or -1.
int TextureSlot(DWORD stage) {
    if (stage < 16) return int(stage);
    if (stage == D3DDMAPSAMPLER) return 16;
    if (stage >= D3DVERTEXTEXTURESAMPLER0 && stage <= D3DVERTEXTEXTURESAMPLER3) {
        return 17 + int(stage - D3DVERTEXTEXTURESAMPLER0);
    }
    return -1;
}

// Copies `box` (in texels of the level) of one level to the same place of
// another of equal size and format, widened to whole blocks.
void CopyBox(const FormatInfo& info, const LevelMemory& src, const LevelMemory& dst, const D3DBOX& box) {
    const UINT bx0 = box.Left / info.blockWidth;
    const UINT bx1 = (box.Right + info.blockWidth - 1) / info.blockWidth;
    const UINT by0 = box.Top / info.blockHeight;
    const UINT by1 = (box.Bottom + info.blockHeight - 1) / info.blockHeight;
    const size_t bytes = size_t(bx1 - bx0) * info.bytesPerBlock;
    for (UINT z = box.Front; z < box.Back; ++z) {
        for (UINT by = by0; by < by1; ++by) {
            const size_t srcOffset = z * src.slicePitch + by * src.rowPitch + size_t(bx0) * info.bytesPerBlock;
            const size_t dstOffset = z * dst.slicePitch + by * dst.rowPitch + size_t(bx0) * info.bytesPerBlock;
            std::memcpy(dst.data + dstOffset, src.data + srcOffset, bytes);
        }
    }
}

// A level-0 box scaled to `level`, expanded outwards (left/top/front floored,
// right/bottom/back rounded up) and clipped to the level.
D3DBOX ScaleBox(const D3DBOX& box, UINT level, const LevelMemory& memory) {
    const auto down = [level](UINT value) { return level >= 32 ? 0u : value >> level; };
    const auto up = [level](UINT value) {
        if (level >= 32) return value ? 1u : 0u;
        return UINT((uint64_t(value) + (uint64_t(1) << level) - 1) >> level);
    };
    D3DBOX scaled;
    scaled.Left = down(box.Left);
    scaled.Top = down(box.Top);
    scaled.Front = down(box.Front);
    scaled.Right = std::min(memory.width, std::max(up(box.Right), scaled.Left + 1));
    scaled.Bottom = std::min(memory.height, std::max(up(box.Bottom), scaled.Top + 1));
    scaled.Back = std::min(memory.depth, std::max(up(box.Back), scaled.Front + 1));
    return scaled;
}

}  // namespace

void Device::UnbindTextures() {
    for (HoldPtr<TextureBase>& texture : textures_) texture.Reset();
}

// The D3D9 creation rules shared by the three texture types:
//  - sizes not 0; usages among kTextureUsages; D3DUSAGE_RENDERTARGET and
//    D3DUSAGE_DEPTHSTENCIL exclusive and only in D3DPOOL_DEFAULT;
//    D3DUSAGE_DYNAMIC not in D3DPOOL_MANAGED and only with
//    D3DCAPS2_DYNAMICTEXTURES; D3DUSAGE_AUTOGENMIPMAP only in DEFAULT or
//    MANAGED, not for volume textures, with Levels 0 or 1; D3DPOOL_MANAGED
//    not on 9Ex devices;
//  - the format as CheckDeviceFormat answers it for the resource type and
//    the usages it knows (D3DOK_NOAUTOGEN: "CreateTexture will succeed but
//    it will return a one-level texture"); D3DPOOL_SCRATCH takes any format
//    soft9 knows the layout of and ignores the device's caps (scratch
//    resources "are not bound by the device's format or size
//    restrictions"), up to kMaxSurfaceDimension per dimension so that sizes
//    never overflow;
//  - sizes within MaxTextureWidth/Height (MaxVolumeExtent), MaxTextureAspectRatio, the POW2,
//    NONPOW2CONDITIONAL, SQUAREONLY, CUBEMAP(_POW2), VOLUMEMAP(_POW2) caps;
//  - Levels 0 = the full chain (1 without the MIPMAP/MIPCUBEMAP/MIPVOLUMEMAP
//    cap); more levels than the chain has is an invalid call.
HRESULT Device::ValidateTextureSpec(TextureSpec* spec, UINT requestedLevels) const {
    const DWORD usage = spec->usage;
    const D3DPOOL pool = spec->pool;
    const bool volume = spec->type == D3DRTYPE_VOLUMETEXTURE;
    const bool cube = spec->type == D3DRTYPE_CUBETEXTURE;
    if (spec->width == 0 || spec->height == 0 || spec->depth == 0) return D3DERR_INVALIDCALL;
    if (usage & ~kTextureUsages) return D3DERR_INVALIDCALL;
    if ((usage & kExUsageFlags) && !creation_.isEx) return D3DERR_INVALIDCALL;
    switch (pool) {
    case D3DPOOL_DEFAULT:
    case D3DPOOL_SYSTEMMEM:
    case D3DPOOL_SCRATCH: break;
    case D3DPOOL_MANAGED:
        if (creation_.isEx) return D3DERR_INVALIDCALL;
        break;
    default: return D3DERR_INVALIDCALL;
    }
    const bool renderTarget = usage & D3DUSAGE_RENDERTARGET;
    const bool depthStencil = usage & D3DUSAGE_DEPTHSTENCIL;
    if (renderTarget && depthStencil) return D3DERR_INVALIDCALL;
    if ((renderTarget || depthStencil) && pool != D3DPOOL_DEFAULT) return D3DERR_INVALIDCALL;
    const D3DCAPS9& caps = creation_.caps;
    if (usage & D3DUSAGE_DYNAMIC) {
        if (pool == D3DPOOL_MANAGED) return D3DERR_INVALIDCALL;
        if (pool != D3DPOOL_SCRATCH && !(caps.Caps2 & D3DCAPS2_DYNAMICTEXTURES)) return D3DERR_INVALIDCALL;
    }
    bool autoGen = (usage & D3DUSAGE_AUTOGENMIPMAP) != 0;
    if (autoGen && (volume || (pool != D3DPOOL_DEFAULT && pool != D3DPOOL_MANAGED) || requestedLevels > 1)) {
        return D3DERR_INVALIDCALL;
    }

    const FormatInfo* info = FindFormat(spec->format);
    if (!info || info->kind == FormatKind::Index || info->kind == FormatKind::VertexData) return D3DERR_INVALIDCALL;
    const bool scratch = pool == D3DPOOL_SCRATCH;
    if (scratch) {
        if (spec->width > kMaxSurfaceDimension || spec->height > kMaxSurfaceDimension ||
            spec->depth > kMaxSurfaceDimension) {
            return D3DERR_INVALIDCALL;
        }
    } else {
        const HRESULT check =
            creation_.d3d->CheckDeviceFormat(creation_.adapter, creation_.deviceType, adapterFormat_,
                                             usage & kFormatUsages, spec->type, spec->format);
        if (FAILED(check)) return D3DERR_INVALIDCALL;
        if (check == D3DOK_NOAUTOGEN || !(caps.Caps2 & D3DCAPS2_CANAUTOGENMIPMAP)) autoGen = false;
        const DWORD texCaps = caps.TextureCaps;
        if (volume) {
            if (!(texCaps & D3DPTEXTURECAPS_VOLUMEMAP)) return D3DERR_INVALIDCALL;
            if (spec->width > caps.MaxVolumeExtent || spec->height > caps.MaxVolumeExtent ||
                spec->depth > caps.MaxVolumeExtent) {
                return D3DERR_INVALIDCALL;
            }
            if ((texCaps & D3DPTEXTURECAPS_VOLUMEMAP_POW2) &&
                !(IsPowerOfTwo(spec->width) && IsPowerOfTwo(spec->height) && IsPowerOfTwo(spec->depth))) {
                return D3DERR_INVALIDCALL;
            }
        } else if (cube) {
            if (!(texCaps & D3DPTEXTURECAPS_CUBEMAP)) return D3DERR_INVALIDCALL;
            if (spec->width > caps.MaxTextureWidth || spec->width > caps.MaxTextureHeight) return D3DERR_INVALIDCALL;
            if ((texCaps & D3DPTEXTURECAPS_CUBEMAP_POW2) && !IsPowerOfTwo(spec->width)) return D3DERR_INVALIDCALL;
        } else {
            if (spec->width > caps.MaxTextureWidth || spec->height > caps.MaxTextureHeight) return D3DERR_INVALIDCALL;
            if ((texCaps & D3DPTEXTURECAPS_SQUAREONLY) && spec->width != spec->height) return D3DERR_INVALIDCALL;
            const UINT longer = std::max(spec->width, spec->height);
            const UINT shorter = std::min(spec->width, spec->height);
            if (caps.MaxTextureAspectRatio && longer / shorter > caps.MaxTextureAspectRatio) {
                return D3DERR_INVALIDCALL;
            }
            if ((texCaps & D3DPTEXTURECAPS_POW2) && !(texCaps & D3DPTEXTURECAPS_NONPOW2CONDITIONAL) &&
                !(IsPowerOfTwo(spec->width) && IsPowerOfTwo(spec->height))) {
                return D3DERR_INVALIDCALL;
            }
        }
    }

    const UINT full = FullChainLevels(spec->width, spec->height, spec->depth);
    const DWORD mipCap = volume ? D3DPTEXTURECAPS_MIPVOLUMEMAP : cube ? D3DPTEXTURECAPS_MIPCUBEMAP
                                                                      : D3DPTEXTURECAPS_MIPMAP;
    const bool mipmaps = scratch || (caps.TextureCaps & mipCap);
    if (requestedLevels > full || (!mipmaps && requestedLevels > 1)) return D3DERR_INVALIDCALL;
    if (autoGen && !mipmaps) autoGen = false;
    if (usage & D3DUSAGE_AUTOGENMIPMAP) {
        spec->levels = autoGen ? full : 1;
    } else {
        spec->levels = requestedLevels ? requestedLevels : (mipmaps ? full : 1);
    }
    spec->autoGen = autoGen && spec->levels > 1;
    // A D3DPOOL_DEFAULT texture must fit the video memory the device reports
    // (api/video_memory.h).
    if (pool == D3DPOOL_DEFAULT &&
        !FitsVideoMemory(ChainBytes(*info, spec->width, spec->height, spec->depth, spec->levels, cube ? 6 : 1))) {
        return D3DERR_OUTOFVIDEOMEMORY;
    }
    return D3D_OK;
}

// Shared handles have no meaning for a software device: a non-NULL
// pSharedHandle is refused (as for surfaces, device_surfaces.cpp).
HRESULT STDMETHODCALLTYPE Device::CreateTexture(UINT Width, UINT Height, UINT Levels, DWORD Usage,
                                                D3DFORMAT Format, D3DPOOL Pool, IDirect3DTexture9** ppTexture,
                                                HANDLE* pSharedHandle) {
    if (!ppTexture) return D3DERR_INVALIDCALL;
    const auto guard = Guard();
    *ppTexture = nullptr;
    if (pSharedHandle) return D3DERR_INVALIDCALL;
    TextureSpec spec;
    spec.type = D3DRTYPE_TEXTURE;
    spec.format = Format;
    spec.usage = Usage;
    spec.pool = Pool;
    spec.width = Width;
    spec.height = Height;
    if (const HRESULT hr = ValidateTextureSpec(&spec, Levels); FAILED(hr)) return hr;
    Texture* texture = nullptr;
    if (const HRESULT hr = Texture::Create(this, spec, &texture); FAILED(hr)) return hr;
    *ppTexture = texture;
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device::CreateVolumeTexture(UINT Width, UINT Height, UINT Depth, UINT Levels,
                                                      DWORD Usage, D3DFORMAT Format, D3DPOOL Pool,
                                                      IDirect3DVolumeTexture9** ppVolumeTexture,
                                                      HANDLE* pSharedHandle) {
    if (!ppVolumeTexture) return D3DERR_INVALIDCALL;
    const auto guard = Guard();
    *ppVolumeTexture = nullptr;
    if (pSharedHandle) return D3DERR_INVALIDCALL;
    // Volumes are never render targets or depth buffers.
    if (Usage & (D3DUSAGE_RENDERTARGET | D3DUSAGE_DEPTHSTENCIL | D3DUSAGE_DMAP)) return D3DERR_INVALIDCALL;
    TextureSpec spec;
    spec.type = D3DRTYPE_VOLUMETEXTURE;
    spec.format = Format;
    spec.usage = Usage;
    spec.pool = Pool;
    spec.width = Width;
    spec.height = Height;
    spec.depth = Depth;
    if (const HRESULT hr = ValidateTextureSpec(&spec, Levels); FAILED(hr)) return hr;
    VolumeTexture* texture = nullptr;
    if (const HRESULT hr = VolumeTexture::Create(this, spec, &texture); FAILED(hr)) return hr;
    *ppVolumeTexture = texture;
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device::CreateCubeTexture(UINT EdgeLength, UINT Levels, DWORD Usage, D3DFORMAT Format,
                                                    D3DPOOL Pool, IDirect3DCubeTexture9** ppCubeTexture,
                                                    HANDLE* pSharedHandle) {
    if (!ppCubeTexture) return D3DERR_INVALIDCALL;
    const auto guard = Guard();
    *ppCubeTexture = nullptr;
    if (pSharedHandle) return D3DERR_INVALIDCALL;
    TextureSpec spec;
    spec.type = D3DRTYPE_CUBETEXTURE;
    spec.format = Format;
    spec.usage = Usage;
    spec.pool = Pool;
    spec.width = EdgeLength;
    spec.height = EdgeLength;
    if (const HRESULT hr = ValidateTextureSpec(&spec, Levels); FAILED(hr)) return hr;
    CubeTexture* texture = nullptr;
    if (const HRESULT hr = CubeTexture::Create(this, spec, &texture); FAILED(hr)) return hr;
    *ppCubeTexture = texture;
    return D3D_OK;
}

// UpdateTexture, as documented: the source in D3DPOOL_SYSTEMMEM, the
// destination in D3DPOOL_DEFAULT, same type and format; the destination may
// have fewer levels than the source ("only the matching levels are copied",
// matched from the bottom of the chains, whose sizes must agree), not more.
// An AUTOGENMIPMAP destination takes the source level of its top level's
// size and regenerates its sub-levels; an AUTOGENMIPMAP source needs an
// AUTOGENMIPMAP destination. Only the source's dirty regions are copied
// (level-0 regions scaled to each level, expanded outwards), then the
// source's dirty regions are cleared. A locked level involved is an invalid
// call.
HRESULT STDMETHODCALLTYPE Device::UpdateTexture(IDirect3DBaseTexture9* pSourceTexture,
                                                IDirect3DBaseTexture9* pDestinationTexture) {
    const auto guard = Guard();
    TextureBase* src = TextureBase::FromInterface(pSourceTexture);
    TextureBase* dst = TextureBase::FromInterface(pDestinationTexture);
    if (!src || !dst || src == dst || src->OwningDevice() != this || dst->OwningDevice() != this) {
        return D3DERR_INVALIDCALL;
    }
    const TextureSpec& s = src->Spec();
    const TextureSpec& d = dst->Spec();
    if (s.pool != D3DPOOL_SYSTEMMEM || d.pool != D3DPOOL_DEFAULT) return D3DERR_INVALIDCALL;
    if (s.type != d.type || s.format != d.format) return D3DERR_INVALIDCALL;
    const bool srcAutoGen = (s.usage & D3DUSAGE_AUTOGENMIPMAP) != 0;
    const bool dstAutoGen = (d.usage & D3DUSAGE_AUTOGENMIPMAP) != 0;
    if (srcAutoGen && !dstAutoGen) return D3DERR_INVALIDCALL;
    const UINT srcLevels = src->PublicLevels();
    const UINT dstLevels = dstAutoGen ? 1 : dst->PublicLevels();
    UINT offset = 0;
    if (dstAutoGen) {
        while (offset < srcLevels && !(src->LevelWidth(offset) == d.width && src->LevelHeight(offset) == d.height &&
                                       src->LevelDepth(offset) == d.depth)) {
            ++offset;
        }
        if (offset == srcLevels) return D3DERR_INVALIDCALL;
    } else {
        if (dstLevels > srcLevels) return D3DERR_INVALIDCALL;
        offset = srcLevels - dstLevels;
    }
    for (UINT level = 0; level < dstLevels; ++level) {
        if (src->LevelWidth(offset + level) != dst->LevelWidth(level) ||
            src->LevelHeight(offset + level) != dst->LevelHeight(level) ||
            src->LevelDepth(offset + level) != dst->LevelDepth(level)) {
            return D3DERR_INVALIDCALL;
        }
        for (UINT face = 0; face < src->Faces(); ++face) {
            if (src->IsLevelLocked(face, offset + level) || dst->IsLevelLocked(face, level)) {
                return D3DERR_INVALIDCALL;
            }
        }
    }

    const FormatInfo& info = src->Info();
    for (UINT face = 0; face < src->Faces(); ++face) {
        for (UINT level = 0; level < dstLevels; ++level) {
            const UINT srcLevel = offset + level;
            const LevelMemory from = src->Level(face, srcLevel);
            const LevelMemory to = dst->Level(face, level);
            if (src->WholeDirty(face)) {
                CopyBox(info, from, to, D3DBOX{0, 0, from.width, from.height, 0, from.depth});
                continue;
            }
            for (const D3DBOX& box : src->DirtyBoxes(face)) CopyBox(info, from, to, ScaleBox(box, srcLevel, from));
        }
    }
    src->ClearDirty();
    dst->NoteContentChanged();
    dst->RegenerateIfAutoGen();
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device::GetTexture(DWORD Stage, IDirect3DBaseTexture9** ppTexture) {
    if (!ppTexture) return D3DERR_INVALIDCALL;
    const auto guard = Guard();
    *ppTexture = nullptr;
    const int slot = TextureSlot(Stage);
    if (slot < 0) return D3DERR_INVALIDCALL;
    if (TextureBase* texture = textures_[slot].Get()) {
        *ppTexture = texture->Interface();
        (*ppTexture)->AddRef();
    }
    return D3D_OK;
}

// SetTexture keeps the texture alive while bound, without touching its
// public count (as for render targets, com_object.h). Textures of another
// device, D3DPOOL_SCRATCH textures and, without
// D3DDEVCAPS_TEXTURESYSTEMMEMORY, D3DPOOL_SYSTEMMEM textures cannot be bound.
HRESULT STDMETHODCALLTYPE Device::SetTexture(DWORD Stage, IDirect3DBaseTexture9* pTexture) {
    const auto guard = Guard();
    const int slot = TextureSlot(Stage);
    if (slot < 0) return D3DERR_INVALIDCALL;
    TextureBase* texture = nullptr;
    if (pTexture) {
        texture = TextureBase::FromInterface(pTexture);
        if (!texture || texture->OwningDevice() != this) return D3DERR_INVALIDCALL;
        const D3DPOOL pool = texture->Spec().pool;
        if (pool == D3DPOOL_SCRATCH) return D3DERR_INVALIDCALL;
        if (pool == D3DPOOL_SYSTEMMEM && !(creation_.caps.DevCaps & D3DDEVCAPS_TEXTURESYSTEMMEMORY)) {
            return D3DERR_INVALIDCALL;
        }
    }
    if (recording_) return recording_->RecordTexture(slot, texture), D3D_OK;
    textures_[slot] = HoldPtr<TextureBase>(texture);
    return D3D_OK;
}

// SetPaletteEntries: 256 entries, peFlags is the alpha. "If
// D3DPTEXTURECAPS_ALPHAPALETTE is not set, every entry in the palette must
// have alpha set to 1.0 or this method will fail with D3DERR_INVALIDCALL."
// Palette numbers follow the Texture Palettes topic (65,536 palettes) rather
// than a smaller limit; they are stored sparsely.
HRESULT STDMETHODCALLTYPE Device::SetPaletteEntries(UINT PaletteNumber, const PALETTEENTRY* pEntries) {
    if (!pEntries || PaletteNumber >= kPaletteCount) return D3DERR_INVALIDCALL;
    const auto guard = Guard();
    if (!(creation_.caps.TextureCaps & D3DPTEXTURECAPS_ALPHAPALETTE)) {
        for (int i = 0; i < 256; ++i) {
            if (pEntries[i].peFlags != 0xff) return D3DERR_INVALIDCALL;
        }
    }
    return GuardAllocation([&]() -> HRESULT {
        std::array<PALETTEENTRY, 256>& palette = palettes_[PaletteNumber];
        std::copy(pEntries, pEntries + 256, palette.begin());
        return D3D_OK;
    });
}

// A palette never set reads as its documented default: "All entries default
// to 0xFFFFFFFF".
HRESULT STDMETHODCALLTYPE Device::GetPaletteEntries(UINT PaletteNumber, PALETTEENTRY* pEntries) {
    if (!pEntries || PaletteNumber >= kPaletteCount) return D3DERR_INVALIDCALL;
    const auto guard = Guard();
    const auto found = palettes_.find(PaletteNumber);
    if (found == palettes_.end()) {
        for (int i = 0; i < 256; ++i) pEntries[i] = PALETTEENTRY{0xff, 0xff, 0xff, 0xff};
    } else {
        std::copy(found->second.begin(), found->second.end(), pEntries);
    }
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device::SetCurrentTexturePalette(UINT PaletteNumber) {
    if (PaletteNumber >= kPaletteCount) return D3DERR_INVALIDCALL;
    const auto guard = Guard();
    if (recording_) return recording_->RecordCurrentTexturePalette(PaletteNumber), D3D_OK;
    currentPalette_ = PaletteNumber;
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device::GetCurrentTexturePalette(UINT* PaletteNumber) {
    if (!PaletteNumber) return D3DERR_INVALIDCALL;
    const auto guard = Guard();
    *PaletteNumber = currentPalette_;
    return D3D_OK;
}

}  // namespace soft9
