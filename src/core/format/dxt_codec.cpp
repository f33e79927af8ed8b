// DXT1-5 block decoding (definitions in dxt_block.h). DXT1 blocks choose
// their mode per block by comparing color0 and color1 as unsigned 16-bit
// integers; the color block of DXT2-5 is always read in 4-color mode. DXT2
// and DXT4 store premultiplied colors: they decode to the stored values (the
// sampler blends them as they are, like Windows' drivers).
#include "core/format/codec_families.h"
#include "core/format/dxt_block.h"

namespace soft9 {
namespace codec {
namespace {

void DecodeColors(const uint8_t* block, bool dxt1, Float4 out[16]) {
    const unsigned c0 = ReadU16(block), c1 = ReadU16(block + 2);
    const bool fourColor = !dxt1 || c0 > c1;
    Rgb8 palette[4];
    ColorPalette(c0, c1, fourColor, palette);
    const uint32_t codes = uint32_t(ReadU16(block + 4)) | (uint32_t(ReadU16(block + 6)) << 16);
    for (int i = 0; i < 16; ++i) {
        const unsigned code = (codes >> (2 * i)) & 3u;
        const Rgb8& c = palette[code];
        const float alpha = (!fourColor && code == 3) ? 0.0f : 1.0f;
        out[i] = {float(c.r) / 255.0f, float(c.g) / 255.0f, float(c.b) / 255.0f, alpha};
    }
}

}  // namespace

bool IsDxt(D3DFORMAT format) {
    return format == D3DFMT_DXT1 || format == D3DFMT_DXT2 || format == D3DFMT_DXT3 || format == D3DFMT_DXT4 ||
           format == D3DFMT_DXT5;
}

bool DecodeDxt(D3DFORMAT format, const uint8_t* src, Float4 out[16]) {
    if (!IsDxt(format) || !src || !out) return false;
    if (format == D3DFMT_DXT1) {
        DecodeColors(src, true, out);
        return true;
    }
    DecodeColors(src + 8, false, out);
    const uint64_t alphaBits = ReadU64(src);
    if (format == D3DFMT_DXT2 || format == D3DFMT_DXT3) {
        for (int i = 0; i < 16; ++i) out[i].a = float((alphaBits >> (4 * i)) & 15u) / 15.0f;
    } else {
        int palette[8];
        AlphaPalette(src[0], src[1], palette);
        const uint64_t codes = alphaBits >> 16;
        for (int i = 0; i < 16; ++i) out[i].a = float(palette[(codes >> (3 * i)) & 7u]) / 255.0f;
    }
    return true;
}

}  // namespace codec
}  // namespace soft9
