// The sampler of one texture for one draw: the D3DSAMP_* values resolved
// once (partD D3-D6, D18-D22; C.40), so the per-quad code makes no decision
// on raw state.
//
// Resolution rules (D3D9's, where the seed is silent the choice is noted):
//   ADDRESSU/V/W  WRAP, MIRROR, CLAMP, BORDER, MIRRORONCE (address_modes.h).
//                 W is used by volume textures only. Cube maps clamp their
//                 face coordinates (the address modes do not apply to them;
//                 soft9's choice, D3D9 leaves it to the driver).
//   BORDERCOLOR   a D3DCOLOR (ARGB, partD D6 [AMBIG]), used as (r, g, b, a)
//                 = channel / 255 whatever the format, and not sRGB-decoded.
//   MAG/MINFILTER POINT or LINEAR. ANISOTROPIC is LINEAR with, for
//                 minification and MAXANISOTROPY > 1, up to MAXANISOTROPY
//                 taps along the footprint's major axis (D21 [INTERPRET]);
//                 PYRAMIDALQUAD and GAUSSIANQUAD are sampled as LINEAR (their
//                 documented fallback); NONE (not valid for these two) as
//                 POINT.
//   MIPFILTER     NONE: no mipmapping, level MAXMIPLEVEL always; POINT: the
//                 level nearest to the LOD; LINEAR (and anything above it):
//                 blend the two nearest levels (D22 [AMBIG]).
//   MIPMAPLODBIAS the DWORD holds a float's bits; added to the LOD.
//   MAXMIPLEVEL   the most detailed level used (clamped to levelCount - 1).
//   SRGBTEXTURE   non-zero: r, g, b of every texel are decoded from sRGB to
//                 linear before filtering (alpha is linear).
// A texture soft9 cannot sample (no levels, a format without a decoder such
// as depth formats, P8 without a palette) gives an invalid setup whose
// samples are (0, 0, 0, 1), what D3D9 returns for a sampler without a
// texture (texldl reference).
#pragma once

#include "core/format/texel_codec.h"
#include "core/texture/address_modes.h"
#include "core/texture/texture_view.h"

#include <d3d9.h>

#include <cstdint>

namespace soft9 {

// The D3DSAMP_* values of one sampler as SetSamplerState stores them, with
// D3D9's defaults.
struct SamplerStates {
    DWORD addressU = D3DTADDRESS_WRAP;
    DWORD addressV = D3DTADDRESS_WRAP;
    DWORD addressW = D3DTADDRESS_WRAP;
    DWORD borderColor = 0;
    DWORD magFilter = D3DTEXF_POINT;
    DWORD minFilter = D3DTEXF_POINT;
    DWORD mipFilter = D3DTEXF_NONE;
    DWORD mipMapLodBias = 0;  // float bits
    DWORD maxMipLevel = 0;
    DWORD maxAnisotropy = 1;
    DWORD srgbTexture = 0;

    // From an array indexed by D3DSAMPLERSTATETYPE (entries 1..11 read),
    // e.g. the device's per-sampler DWORD array.
    static SamplerStates FromArray(const DWORD* states);
};

enum class FilterKind : uint8_t { Point, Linear };
enum class MipMode : uint8_t { None, Point, Linear };

struct SamplerSetup;

// How the LOD of a quad is given to the sampling routine.
enum class LodInput : uint8_t {
    Implicit,  // from the quad's derivatives (texld, fixed function)
    Bias,      // derivatives + a per-lane bias (texldb)
    Explicit,  // a per-lane LOD (texldl)
};

using SampleQuadRoutine = void (*)(const SamplerSetup& setup, const float* u, const float* v, const float* w,
                                   LodInput lodInput, const float* lod, Float4* out);

// The same with the result split by channel: channel c (r, g, b, a) of
// lane l at out[c * channelStride + l].
using SampleQuadChannelsRoutine = void (*)(const SamplerSetup& setup, const float* u, const float* v,
                                           const float* w, LodInput lodInput, const float* lod, float* out,
                                           unsigned channelStride);

// How a texel is read from memory: the 32-bit BGRA formats that dominate
// games have their own loop, and so do the decoded shadows of the other
// formats (decoded_shadow.h: A8R8G8B8 or Float4 texels); what has no shadow
// goes through DecodeBlock per tap.
enum class TexelFetchKind : uint8_t { A8R8G8B8, X8R8G8B8, Float4, Decoded };

// (Members ordered so that padding leaves no gaps: the pixel pipeline
// holds 24 of these per draw.)
struct SamplerSetup {
    const TextureView* texture = nullptr;  // the levels sampled: the bound texture or its decoded shadow
    AddressMode address[3] = {AddressMode::Wrap, AddressMode::Wrap, AddressMode::Wrap};
    bool anyBorder = false;  // an axis the texture type uses is in BORDER mode
    Float4 borderColor = {0, 0, 0, 0};
    FilterKind magFilter = FilterKind::Point;
    FilterKind minFilter = FilterKind::Point;
    MipMode mip = MipMode::None;
    bool valid = false;
    float lodBias = 0.0f;
    unsigned firstLevel = 0;  // MAXMIPLEVEL, clamped
    unsigned lastLevel = 0;   // levelCount - 1
    unsigned anisotropy = 1;  // > 1: anisotropic minification with up to this many taps
    bool srgb = false;
    // False when the LOD cannot matter (MIPFILTER NONE, MAGFILTER ==
    // MINFILTER, no anisotropy): the quad's derivatives are not computed.
    bool needsLod = true;
    // Format facts, looked up once.
    TexelFetchKind fetch = TexelFetchKind::Decoded;
    // The batch entry's common case, decided once (SampleQuadsChannels
    // goes straight to its pass): a 2-D A8R8G8B8 / X8R8G8B8 level without
    // sRGB, read bilinearly whatever the LOD (MINFILTER = MAGFILTER =
    // LINEAR, MIPFILTER NONE, no anisotropy) in WRAP or CLAMP on u and v.
    bool oneLevelBilinear = false;
    unsigned blockWidth = 1, blockHeight = 1, bytesPerBlock = 4;
    const float* colorTable = nullptr;  // 256 entries: byte -> r/g/b value (linear or sRGB-decoded)
    const float* alphaTable = nullptr;  // 256 entries: byte / 255
    // Level-0 size in texels, the scale of the LOD's derivatives.
    float baseSize[3] = {1, 1, 1};
    SampleQuadRoutine routine = nullptr;  // picked for (type, fetch)
    SampleQuadChannelsRoutine channelsRoutine = nullptr;  // the same, channel-split
};

// Builds the setup of `texture` (which must outlive it) under `states`.
// Returns setup.valid. A texture whose format has no direct fetch and that
// offers a decoded shadow (TextureView::shadow) is sampled from the shadow,
// brought up to date here: call it on the thread that sets up the draw,
// before workers sample.
bool BuildSamplerSetup(const TextureView& texture, const SamplerStates& states, SamplerSetup* setup);

}  // namespace soft9
