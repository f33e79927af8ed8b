// What the sampler reads: a plain description of one texture's memory,
// independent of src/api (the device fills one per bound texture and draw).
//
// Levels run from 0 (the most detailed) to levelCount - 1, each half the
// previous one, clamped at 1 (partD D23). A cube texture has six faces in
// D3DCUBEMAP_FACES order (POSITIVE_X, NEGATIVE_X, POSITIVE_Y, NEGATIVE_Y,
// POSITIVE_Z, NEGATIVE_Z); 2-D and volume textures use face 0 only.
//
// Memory layout of a level is the format's (format_info.h): rows of blocks
// (one texel for plain formats, 4x4 for DXT, 2x1 for UYVY/YUY2) rowPitch
// bytes apart, slices (volume textures) slicePitch bytes apart. The memory
// must stay valid and unchanged while a draw samples it.
#pragma once

#include <d3d9.h>

#include <cstddef>
#include <cstdint>

namespace soft9 {

class DecodedShadow;  // decoded_shadow.h

enum class TextureType : uint8_t { Texture2D, Cube, Volume };

struct TextureLevelView {
    const uint8_t* data = nullptr;  // the first block of the level (of the face)
    size_t rowPitch = 0;            // bytes from one row of blocks to the next
    size_t slicePitch = 0;          // bytes from one depth slice to the next (volume)
    unsigned width = 0, height = 0, depth = 1;
};

struct TextureView {
    // 2^15 = 32768 texels is more than any D3D9 texture size soft9 allows.
    static constexpr unsigned kMaxLevels = 16;
    static constexpr unsigned kMaxFaces = 6;

    D3DFORMAT format = D3DFMT_UNKNOWN;
    TextureType type = TextureType::Texture2D;
    unsigned levelCount = 0;
    TextureLevelView levels[kMaxFaces][kMaxLevels] = {};  // [face][level]
    const PALETTEENTRY* palette = nullptr;                // 256 entries, required for P8/A8P8
    // The texture resource's decoded copy, where it offers one (not for
    // textures a draw can write): BuildSamplerSetup samples it instead of
    // the levels above for formats without a direct fetch.
    DecodedShadow* shadow = nullptr;
};

}  // namespace soft9
