// TextureBase: the parts every texture type shares (see base_texture.h).
#include "api/base_texture.h"

#include "api/device.h"
#include "api/surface.h"
#include "api/texture_levels.h"
#include "core/raster/grid_texel.h"

#include <algorithm>
#include <cstring>

namespace soft9 {

// {8c2f4e17-3b6a-4d59-a1e8-6f0b9d2c7a43}
const GUID kTextureImplementationIid = {
    0x8c2f4e17, 0x3b6a, 0x4d59, {0xa1, 0xe8, 0x6f, 0x0b, 0x9d, 0x2c, 0x7a, 0x43}};

namespace {

// More boxes than this are merged into their bounding box: UpdateTexture
// may copy more than was dirtied ("there is no guarantee that only the bytes
// marked dirty will be copied"), never less.
constexpr size_t kMaxDirtyBoxes = 32;

DWORD MinFilterCap(D3DTEXTUREFILTERTYPE filter) {
    switch (filter) {
    case D3DTEXF_POINT: return D3DPTFILTERCAPS_MINFPOINT;
    case D3DTEXF_LINEAR: return D3DPTFILTERCAPS_MINFLINEAR;
    case D3DTEXF_ANISOTROPIC: return D3DPTFILTERCAPS_MINFANISOTROPIC;
    case D3DTEXF_PYRAMIDALQUAD: return D3DPTFILTERCAPS_MINFPYRAMIDALQUAD;
    case D3DTEXF_GAUSSIANQUAD: return D3DPTFILTERCAPS_MINFGAUSSIANQUAD;
    default: return 0;
    }
}

// One level from the next larger one: POINT copies the first texel of each
// 2x2(x2) footprint, every other filter averages the footprint (box filter),
// through the float4 codec with channels on the format's integer grid
// (grid_texel.h). So 10-bit, 16-bit and float levels keep their precision,
// and the average of an integer grid is rounded once, to nearest with halves
// up: for 8-bit-per-channel formats (A8R8G8B8, L8, A8L8, ...) exactly the
// (sum + count / 2) / count of the former D3DCOLOR path. Formats narrower
// than 8 bits (R5G6B5, A4R4G4B4, ...) now average their own stored values
// instead of their 8-bit expansions, which removes a double rounding and can
// change a sub-level texel by one step. Formats without a per-texel codec
// (DXT, palettized) are left as they are.
void Downsample(const FormatInfo& info, const LevelMemory& src, const LevelMemory& dst, bool point) {
    if (!CanDecodeGridTexels(info) || !CanEncodeGridTexels(info)) return;
    const TexelGrid grid = GridOf(info);
    const unsigned bpp = info.bytesPerBlock;
    if (point) {
        // The first texel of each footprint, bit for bit.
        for (UINT z = 0; z < dst.depth; ++z) {
            for (UINT y = 0; y < dst.height; ++y) {
                for (UINT x = 0; x < dst.width; ++x) {
                    const UINT sx = std::min(src.width - 1, x * 2), sy = std::min(src.height - 1, y * 2);
                    const UINT sz = std::min(src.depth - 1, z * 2);
                    std::memcpy(dst.data + z * dst.slicePitch + y * dst.rowPitch + x * bpp,
                                src.data + sz * src.slicePitch + sy * src.rowPitch + sx * bpp, bpp);
                }
            }
        }
        return;
    }
    const UINT zs = src.depth > 1 ? 2 : 1;
    const UINT ys = src.height > 1 ? 2 : 1;
    const UINT xs = src.width > 1 ? 2 : 1;
    for (UINT z = 0; z < dst.depth; ++z) {
        for (UINT y = 0; y < dst.height; ++y) {
            for (UINT x = 0; x < dst.width; ++x) {
                GridTexel sum = {{0, 0, 0, 0}};
                unsigned count = 0;
                for (UINT dz = 0; dz < zs; ++dz) {
                    for (UINT dy = 0; dy < ys; ++dy) {
                        for (UINT dx = 0; dx < xs; ++dx) {
                            const UINT sx = std::min(src.width - 1, x * 2 + dx);
                            const UINT sy = std::min(src.height - 1, y * 2 + dy);
                            const UINT sz = std::min(src.depth - 1, z * 2 + dz);
                            const uint8_t* p = src.data + sz * src.slicePitch + sy * src.rowPitch + sx * bpp;
                            GridTexel texel;
                            if (!DecodeGridTexel(grid, p, &texel)) return;
                            for (int c = 0; c < 4; ++c) sum.c[c] += texel.c[c];
                            ++count;
                        }
                    }
                }
                // count is 1, 2, 4 or 8: the division is exact.
                for (double& c : sum.c) c /= double(count);
                EncodeGridTexel(grid, sum, grid, dst.data + z * dst.slicePitch + y * dst.rowPitch + x * bpp);
            }
        }
    }
}

}  // namespace

TextureBase::TextureBase(Device* device, const TextureSpec& spec, const FormatInfo& info)
    : DeviceChildLifetime(static_cast<IDirect3DDevice9Ex*>(device)),
      device_(device),
      spec_(spec),
      info_(&info),
      autoGenFilter_(spec.autoGen ? ((device->Caps().TextureFilterCaps & D3DPTFILTERCAPS_MINFLINEAR) ||
                                             !(device->Caps().TextureFilterCaps & D3DPTFILTERCAPS_MINFPOINT)
                                         ? D3DTEXF_LINEAR
                                         : D3DTEXF_POINT)
                                  : D3DTEXF_NONE),
      priority_(spec.pool) {}

TextureBase* TextureBase::FromInterface(IDirect3DBaseTexture9* texture) {
    if (!texture) return nullptr;
    void* implementation = nullptr;
    if (FAILED(texture->QueryInterface(kTextureImplementationIid, &implementation))) return nullptr;
    return static_cast<TextureBase*>(implementation);
}

UINT TextureBase::LevelWidth(UINT level) const { return LevelExtent(spec_.width, level); }
UINT TextureBase::LevelHeight(UINT level) const { return LevelExtent(spec_.height, level); }
UINT TextureBase::LevelDepth(UINT level) const { return LevelExtent(spec_.depth, level); }

void TextureBase::StartPublicLife() { AddRefTexture(); }

ULONG TextureBase::AddRefTexture() {
    const ULONG count = AddRefPublic();
    if (count == 1 && spec_.pool == D3DPOOL_DEFAULT) device_->AddDefaultPoolResource();
    return count;
}

ULONG TextureBase::ReleaseTexture() {
    // Uncounted before the last release: that release may drop the last
    // device reference.
    if (PublicRefs() == 1 && spec_.pool == D3DPOOL_DEFAULT) device_->RemoveDefaultPoolResource();
    return ReleasePublic();
}

HRESULT TextureBase::GetDeviceImpl(IDirect3DDevice9** device) {
    if (!device) return D3DERR_INVALIDCALL;
    *device = device_;
    device_->AddRef();
    return D3D_OK;
}

DWORD TextureBase::SetPriorityImpl(DWORD priority) {
    const auto guard = device_->Guard();
    return priority_.Set(priority);
}

DWORD TextureBase::GetPriorityImpl() {
    const auto guard = device_->Guard();
    return priority_.Get();
}

// SetLOD "is used for level-of-detail control of managed textures" and
// returns the previous LOD; "this method returns 0 on nonmanaged textures".
// An LOD past the last level is clamped to it (LODNew "greater than the
// total number of levels ... set to the smallest level").
DWORD TextureBase::SetLODImpl(DWORD lod) {
    const auto guard = device_->Guard();
    if (spec_.pool != D3DPOOL_MANAGED) return 0;
    const DWORD old = lod_;
    const DWORD last = PublicLevels() - 1;
    lod_ = lod > last ? last : lod;
    return old;
}

DWORD TextureBase::GetLODImpl() {
    const auto guard = device_->Guard();
    return spec_.pool == D3DPOOL_MANAGED ? lod_ : 0;
}

// "This method has no effect if the texture is not created with
// D3DUSAGE_AUTOGENMIPMAP. In this case, no failure is returned." D3DTEXF_NONE
// and filters without their D3DPTFILTERCAPS_MINF* cap (TextureFilterCaps, or
// CubeTextureFilterCaps for cube maps) fail. A new filter regenerates.
HRESULT TextureBase::SetAutoGenFilterTypeImpl(D3DTEXTUREFILTERTYPE filter) {
    const auto guard = device_->Guard();
    if (!(spec_.usage & D3DUSAGE_AUTOGENMIPMAP)) return D3D_OK;
    const DWORD caps = spec_.type == D3DRTYPE_CUBETEXTURE ? device_->Caps().CubeTextureFilterCaps
                                                          : device_->Caps().TextureFilterCaps;
    const DWORD needed = MinFilterCap(filter);
    if (!needed || !(caps & needed)) return D3DERR_INVALIDCALL;
    autoGenFilter_ = filter;
    RegenerateIfAutoGen();
    return D3D_OK;
}

// D3DTEXF_NONE for textures made without D3DUSAGE_AUTOGENMIPMAP.
D3DTEXTUREFILTERTYPE TextureBase::GetAutoGenFilterTypeImpl() {
    const auto guard = device_->Guard();
    return (spec_.usage & D3DUSAGE_AUTOGENMIPMAP) ? autoGenFilter_ : D3DTEXF_NONE;
}

void TextureBase::GenerateMipSubLevelsImpl() {
    const auto guard = device_->Guard();
    RegenerateIfAutoGen();
    subLevelsStale_ = false;
}

// soft9 keeps the sub-levels of an AUTOGENMIPMAP texture current at every
// change of level 0 (unlock, UpdateTexture, filter change), so
// GenerateMipSubLevels (a hint that the application wants them now) finds
// them done; it regenerates anyway, which is idempotent. Formats without a
// per-texel float4 codec (DXT, palettized) keep their sub-levels as they are.
TextureBase* TextureBase::OfLevel(const Surface& surface, UINT* face, UINT* level) {
    SurfaceLevelOwner* owner = surface.LevelOwner();
    if (!owner) return nullptr;
    void* implementation = nullptr;
    if (FAILED(owner->CountingObject()->QueryInterface(kTextureImplementationIid, &implementation))) return nullptr;
    TextureBase* texture = static_cast<TextureBase*>(implementation);
    for (UINT f = 0; f < texture->Faces(); ++f) {
        for (UINT l = 0; l < texture->Spec().levels; ++l) {
            if (texture->Level(f, l).data == surface.Data()) {
                *face = f;
                *level = l;
                return texture;
            }
        }
    }
    return nullptr;
}

DecodedShadow* TextureBase::SamplingShadow() {
    if (!DecodedShadow::Shadows(spec_.format)) return nullptr;
    if (spec_.usage & (D3DUSAGE_RENDERTARGET | D3DUSAGE_DEPTHSTENCIL)) return nullptr;
    // DYNAMIC textures are rewritten often (every frame, typically): a
    // whole-texture decode per change would cost more than per-tap decoding.
    if (spec_.usage & D3DUSAGE_DYNAMIC) return nullptr;
    if (spec_.pool != D3DPOOL_DEFAULT && spec_.pool != D3DPOOL_MANAGED) return nullptr;
    for (UINT face = 0; face < Faces(); ++face) {
        for (UINT level = 0; level < spec_.levels; ++level) {
            if (IsLevelLocked(face, level)) return nullptr;
        }
    }
    return &shadow_;
}

// Every caller has just written level 0 (an unlock, UpdateTexture, a copy).
void TextureBase::RegenerateIfAutoGen() {
    NoteContentChanged();
    if (!spec_.autoGen) return;
    const bool point = autoGenFilter_ == D3DTEXF_POINT;
    for (UINT face = 0; face < Faces(); ++face) {
        for (UINT level = 1; level < spec_.levels; ++level) {
            Downsample(*info_, Level(face, level - 1), Level(face, level), point);
        }
    }
}

void TextureBase::AddDirty(UINT face, const D3DBOX* box) {
    NoteContentChanged();  // AddDirtyRect and every copy into a level
    if (face >= Faces()) return;
    Dirty& dirty = dirty_[face];
    if (!box) {
        dirty.whole = true;
        dirty.boxes.clear();
        return;
    }
    if (dirty.whole) return;
    D3DBOX clipped = *box;
    clipped.Right = std::min(clipped.Right, spec_.width);
    clipped.Bottom = std::min(clipped.Bottom, spec_.height);
    clipped.Back = std::min(clipped.Back, spec_.depth);
    if (clipped.Left >= clipped.Right || clipped.Top >= clipped.Bottom || clipped.Front >= clipped.Back) return;
    if (dirty.boxes.size() >= kMaxDirtyBoxes) {
        D3DBOX& bounds = dirty.boxes.front();
        for (const D3DBOX& other : dirty.boxes) {
            bounds.Left = std::min(bounds.Left, other.Left);
            bounds.Top = std::min(bounds.Top, other.Top);
            bounds.Front = std::min(bounds.Front, other.Front);
            bounds.Right = std::max(bounds.Right, other.Right);
            bounds.Bottom = std::max(bounds.Bottom, other.Bottom);
            bounds.Back = std::max(bounds.Back, other.Back);
        }
        dirty.boxes.resize(1);
    }
    dirty.boxes.push_back(clipped);
}

void TextureBase::ClearDirty() {
    for (Dirty& dirty : dirty_) {
        dirty.whole = false;
        dirty.boxes.clear();
    }
}

// "Dirty regions are automatically recorded when LockRect or LockBox is
// called without D3DLOCK_NO_DIRTY_UPDATE or D3DLOCK_READONLY", for level 0
// only (sub-levels follow level 0's regions).
void TextureBase::NoteTopLevelLock(UINT face, UINT level, const D3DBOX* box, DWORD flags) {
    if (level != 0 || (flags & (D3DLOCK_NO_DIRTY_UPDATE | D3DLOCK_READONLY))) return;
    AddDirty(face, box);
}

}  // namespace soft9
