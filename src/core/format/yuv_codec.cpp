// UYVY and YUY2: 4:2:2 Y'CbCr, two texels sharing one Cb/Cr pair per 4-byte
// macro-pixel. Byte order: UYVY = U0 Y0 V0 Y1, YUY2 = Y0 U0 Y1 V0.
//
// D3D9 does not define the color matrix; soft9 uses ITU-R BT.601 (the
// standard-definition video matrix these FOURCCs carry) with studio swing:
//   y = (Y' - 16) / 219, pb = (Cb - 128) / 224, pr = (Cr - 128) / 224
//   R = y + 2 (1 - Kr) pr
//   B = y + 2 (1 - Kb) pb
//   G = (y - Kr R - Kb B) / Kg             with Kr = 0.299, Kb = 0.114, Kg = 0.587
// clamped to [0, 1]; alpha 1. Encoding inverts it (y = Kr R + Kg G + Kb B,
// pb = (B - y) / (2 (1 - Kb)), pr = (R - y) / (2 (1 - Kr))), averages the
// chroma of the two texels and rounds to the nearest code, clamped to 0..255.
#include "core/format/codec_families.h"

#include <cmath>

namespace soft9 {
namespace codec {
namespace {

constexpr double kKr = 0.299;
constexpr double kKb = 0.114;
constexpr double kKg = 1.0 - kKr - kKb;

float Unit(double x) { return float(x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x)); }

double Clamped(float x) {
    if (!(x == x)) return 0.0;
    return x < 0.0f ? 0.0 : (x > 1.0f ? 1.0 : double(x));
}

uint8_t Code(double v) {
    const double r = std::floor(v + 0.5);
    return uint8_t(r < 0.0 ? 0.0 : (r > 255.0 ? 255.0 : r));
}

Float4 ToRgb(unsigned y8, unsigned cb, unsigned cr) {
    const double y = (double(y8) - 16.0) / 219.0;
    const double pb = (double(cb) - 128.0) / 224.0;
    const double pr = (double(cr) - 128.0) / 224.0;
    const double r = y + 2.0 * (1.0 - kKr) * pr;
    const double b = y + 2.0 * (1.0 - kKb) * pb;
    const double g = (y - kKr * r - kKb * b) / kKg;
    return {Unit(r), Unit(g), Unit(b), 1.0f};
}

}  // namespace

bool IsYuv(D3DFORMAT format) { return format == D3DFMT_UYVY || format == D3DFMT_YUY2; }

bool DecodeYuv(D3DFORMAT format, const uint8_t* src, Float4 out[2]) {
    if (!IsYuv(format) || !src || !out) return false;
    const bool uyvy = format == D3DFMT_UYVY;
    const unsigned y0 = uyvy ? src[1] : src[0], y1 = uyvy ? src[3] : src[2];
    const unsigned cb = uyvy ? src[0] : src[1], cr = uyvy ? src[2] : src[3];
    out[0] = ToRgb(y0, cb, cr);
    out[1] = ToRgb(y1, cb, cr);
    return true;
}

bool EncodeYuv(D3DFORMAT format, const Float4 in[2], uint8_t* dst) {
    if (!IsYuv(format) || !in || !dst) return false;
    double y[2], pb = 0.0, pr = 0.0;
    for (int i = 0; i < 2; ++i) {
        const double r = Clamped(in[i].r), g = Clamped(in[i].g), b = Clamped(in[i].b);
        y[i] = kKr * r + kKg * g + kKb * b;
        pb += (b - y[i]) / (2.0 * (1.0 - kKb)) / 2.0;
        pr += (r - y[i]) / (2.0 * (1.0 - kKr)) / 2.0;
    }
    const uint8_t y0 = Code(16.0 + 219.0 * y[0]), y1 = Code(16.0 + 219.0 * y[1]);
    const uint8_t cb = Code(128.0 + 224.0 * pb), cr = Code(128.0 + 224.0 * pr);
    if (format == D3DFMT_UYVY) {
        dst[0] = cb, dst[1] = y0, dst[2] = cr, dst[3] = y1;
    } else {
        dst[0] = y0, dst[1] = cb, dst[2] = y1, dst[3] = cr;
    }
    return true;
}

}  // namespace codec
}  // namespace soft9
