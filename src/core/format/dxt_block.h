// Internal: the S3TC block definitions shared by the DXT decoder and encoder,
// so both derive palettes the same way (the encoder searches the decoder's
// own palettes, hence exact round trips).
//
// Color block (8 bytes, little-endian): color0, color1 as R5G6B5, then 32
// bits of 2-bit codes, texel (x, y) at bits 2 (4y + x). Endpoints expand to
// 8 bits by bit replication (R8 = R5 << 3 | R5 >> 2, G8 = G6 << 2 | G6 >> 4).
// Derived colors, per 8-bit channel, with the seed's integer formulas
// (seed L6540-L6550; Windows documents the same 2/3-1/3 and 1/2-1/2 mixes
// without naming a rounding, so the seed's is kept):
//   color0 > color1 (or any DXT2-5 block): c2 = (2 c0 + c1 + 1) / 3,
//                                          c3 = (c0 + 2 c1 + 1) / 3
//   otherwise (DXT1 only):                 c2 = (c0 + c1) / 2, c3 = transparent black
// Alpha block of DXT4/5 (8 bytes): alpha0, alpha1, 48 bits of 3-bit codes
// (texel i at bit 3 i). alpha0 > alpha1: six interpolated values
// a_i = ((8 - i) a0 + (i - 1) a1) / 7 for codes 2..7; else four,
// a_i = ((6 - i) a0 + (i - 1) a1) / 5 for codes 2..5, code 6 = 0, code 7 = 255.
// The divisions round to nearest (the documents give the weights only).
// Alpha block of DXT2/3: 64 bits of 4-bit alpha, texel i at bit 4 i, a = v / 15.
#pragma once

#include <cstdint>

namespace soft9 {
namespace codec {

struct Rgb8 {
    int r, g, b;
};

inline Rgb8 Expand565(unsigned c) {
    const int r = int((c >> 11) & 31), g = int((c >> 5) & 63), b = int(c & 31);
    return {(r << 3) | (r >> 2), (g << 2) | (g >> 4), (b << 3) | (b >> 2)};
}

// The four colors of a block; transparent (DXT1 3-color code 3) is reported
// through *transparent3.
inline void ColorPalette(unsigned c0, unsigned c1, bool fourColor, Rgb8 out[4]) {
    const Rgb8 a = Expand565(c0), b = Expand565(c1);
    out[0] = a;
    out[1] = b;
    if (fourColor) {
        out[2] = {(2 * a.r + b.r + 1) / 3, (2 * a.g + b.g + 1) / 3, (2 * a.b + b.b + 1) / 3};
        out[3] = {(a.r + 2 * b.r + 1) / 3, (a.g + 2 * b.g + 1) / 3, (a.b + 2 * b.b + 1) / 3};
    } else {
        out[2] = {(a.r + b.r) / 2, (a.g + b.g) / 2, (a.b + b.b) / 2};
        out[3] = {0, 0, 0};
    }
}

inline void AlphaPalette(unsigned a0, unsigned a1, int out[8]) {
    out[0] = int(a0);
    out[1] = int(a1);
    if (a0 > a1) {
        for (int i = 2; i < 8; ++i) out[i] = ((8 - i) * int(a0) + (i - 1) * int(a1) + 3) / 7;
    } else {
        for (int i = 2; i < 6; ++i) out[i] = ((6 - i) * int(a0) + (i - 1) * int(a1) + 2) / 5;
        out[6] = 0;
        out[7] = 255;
    }
}

inline unsigned ReadU16(const uint8_t* p) { return unsigned(p[0]) | (unsigned(p[1]) << 8); }
inline uint64_t ReadU64(const uint8_t* p) {
    uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= uint64_t(p[i]) << (8 * i);
    return v;
}
inline void WriteU16(uint8_t* p, unsigned v) {
    p[0] = uint8_t(v);
    p[1] = uint8_t(v >> 8);
}
inline void WriteU64(uint8_t* p, uint64_t v) {
    for (int i = 0; i < 8; ++i) p[i] = uint8_t(v >> (8 * i));
}

}  // namespace codec
}  // namespace soft9
