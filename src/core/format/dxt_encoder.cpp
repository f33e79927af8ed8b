// DXT1-5 block encoding, for UpdateSurface-style format conversion and
// D3DX-style loaders. Goals, in order:
//   1. a block that decode() produces is encoded to a block that decodes to
//      exactly the same texels (candidate endpoints are solved from the
//      block's own colors and checked against the decoder's palettes);
//   2. other blocks get a close approximation (principal-axis endpoints,
//      then a greedy per-channel refinement), never a failure.
// DXT1 texels with alpha < 0.5 become transparent (3-color mode, code 3).
// DXT2/DXT4 are encoded like DXT3/DXT5: the caller supplies premultiplied
// colors.
#include "core/format/codec_families.h"
#include "core/format/dxt_block.h"

#include <cmath>
#include <cstring>

namespace soft9 {
namespace codec {
namespace {

int ToByte(float x) {
    if (!(x > 0.0f)) return 0;
    if (x >= 1.0f) return 255;
    return int(std::floor(double(x) * 255.0 + 0.5));
}

int Clamp(int v, int lo, int hi) { return v < lo ? lo : (v > hi ? hi : v); }

// Nearest 5- or 6-bit code to an 8-bit value under bit-replication expansion.
int Quantize(int v, int bits) {
    const int max = (1 << bits) - 1;
    int best = 0, bestError = 1 << 30;
    const int guess = Clamp(int(std::lround(double(Clamp(v, 0, 255)) * max / 255.0)), 0, max);
    for (int q = Clamp(guess - 1, 0, max); q <= Clamp(guess + 1, 0, max); ++q) {
        const int expanded = bits == 5 ? (q << 3) | (q >> 2) : (q << 2) | (q >> 4);
        const int error = std::abs(expanded - v);
        if (error < bestError) best = q, bestError = error;
    }
    return best;
}

unsigned Pack565(int r5, int g6, int b5) { return unsigned((r5 << 11) | (g6 << 5) | b5); }
unsigned Quantize565(double r, double g, double b) {
    auto q = [](double v, int bits) { return Quantize(int(std::lround(v < 0 ? 0 : (v > 255 ? 255 : v))), bits); };
    return Pack565(q(r, 5), q(g, 6), q(b, 5));
}

int Distance(const Rgb8& a, const Rgb8& b) {
    const int dr = a.r - b.r, dg = a.g - b.g, db = a.b - b.b;
    return dr * dr + dg * dg + db * db;
}

struct ColorInput {
    Rgb8 texel[16];
    bool transparent[16];
    bool anyTransparent;
    bool dxt1;
};

struct ColorChoice {
    unsigned c0 = 0, c1 = 0;
    uint32_t codes = 0;
    long error = -1;  // < 0: nothing chosen yet
};

// Tries endpoints (e0, e1) in every mode the format allows and keeps the best.
void TryEndpoints(const ColorInput& in, unsigned e0, unsigned e1, ColorChoice* best) {
    for (int mode = 0; mode < 2; ++mode) {
        const bool fourColor = mode == 0;
        unsigned c0 = e0, c1 = e1;
        if (in.dxt1) {
            if (fourColor) {
                if (in.anyTransparent || c0 == c1) continue;
                if (c0 < c1) std::swap(c0, c1);
            } else if (c0 > c1) {
                std::swap(c0, c1);
            }
        } else if (!fourColor) {
            continue;  // DXT2-5 color blocks are always 4-color
        }
        Rgb8 palette[4];
        ColorPalette(c0, c1, fourColor, palette);
        const int choices = fourColor ? 4 : 3;
        long error = 0;
        uint32_t codes = 0;
        for (int i = 0; i < 16; ++i) {
            int code = 3;
            if (!in.transparent[i]) {
                int bestDistance = 1 << 30;
                for (int c = 0; c < choices; ++c) {
                    const int d = Distance(in.texel[i], palette[c]);
                    if (d < bestDistance) bestDistance = d, code = c;
                }
                error += bestDistance;
            }
            codes |= uint32_t(code) << (2 * i);
        }
        if (best->error < 0 || error < best->error) *best = {c0, c1, codes, error};
    }
}

int Expand(int q, int bits) { return bits == 5 ? (q << 3) | (q >> 2) : (q << 2) | (q >> 4); }

// A block of one color that is only a mix (code 2) of two endpoints: per
// channel, the endpoint pair whose mix is nearest (the channels are
// independent when every texel uses the same code).
void TrySingleColorMixes(const ColorInput& in, const Rgb8& p, ColorChoice* best) {
    const int bits[3] = {5, 6, 5};
    const int target[3] = {p.r, p.g, p.b};
    for (int mode = 0; mode < 2; ++mode) {
        if (mode == 1 && !in.dxt1) break;  // the 1/2 mix exists in DXT1 3-color blocks only
        int a[3] = {0, 0, 0}, b[3] = {0, 0, 0};
        for (int c = 0; c < 3; ++c) {
            int bestError = 1 << 30;
            const int max = (1 << bits[c]) - 1;
            for (int x = 0; x <= max; ++x) {
                for (int y = 0; y <= max; ++y) {
                    const int ex = Expand(x, bits[c]), ey = Expand(y, bits[c]);
                    const int mix = mode == 0 ? (2 * ex + ey + 1) / 3 : (ex + ey) / 2;
                    const int error = std::abs(mix - target[c]);
                    if (error < bestError) bestError = error, a[c] = x, b[c] = y;
                }
            }
        }
        TryEndpoints(in, Pack565(a[0], a[1], a[2]), Pack565(b[0], b[1], b[2]), best);
    }
}

void EncodeColors(const ColorInput& in, uint8_t out[8]) {
    ColorChoice best;
    Rgb8 distinct[16];
    int count = 0;
    double mean[3] = {0, 0, 0};
    for (int i = 0; i < 16; ++i) {
        if (in.transparent[i]) continue;
        bool seen = false;
        for (int j = 0; j < count; ++j) seen |= Distance(distinct[j], in.texel[i]) == 0;
        if (!seen) distinct[count++] = in.texel[i];
    }
    if (count == 0) {  // all transparent (DXT1 only)
        TryEndpoints(in, 0, 0, &best);
    }
    // Exactly representable blocks hold at most four colors, each at weight
    // w of c0 in c1 + w (c0 - c1): solve the endpoints from every pair of
    // the block's colors and every pair of weights.
    if (count <= 4) {
        static const double kWeights[] = {1.0, 2.0 / 3.0, 0.5, 1.0 / 3.0, 0.0};
        for (int i = 0; i < count; ++i) {
            const Rgb8& p = distinct[i];
            const unsigned single = Quantize565(p.r, p.g, p.b);
            TryEndpoints(in, single, single, &best);
            if (count == 1 && best.error != 0) TrySingleColorMixes(in, p, &best);
            for (int j = 0; j < count; ++j) {
                if (j == i) continue;
                const Rgb8& q = distinct[j];
                for (double wp : kWeights) {
                    for (double wq : kWeights) {
                        if (wp <= wq) continue;
                        const double k = 1.0 / (wp - wq);
                        auto c1of = [&](int pv, int qv) { return qv - wq * (pv - qv) * k; };
                        auto c0of = [&](int pv, int qv) { return c1of(pv, qv) + (pv - qv) * k; };
                        TryEndpoints(in, Quantize565(c0of(p.r, q.r), c0of(p.g, q.g), c0of(p.b, q.b)),
                                     Quantize565(c1of(p.r, q.r), c1of(p.g, q.g), c1of(p.b, q.b)), &best);
                        if (best.error == 0) break;
                    }
                    if (best.error == 0) break;
                }
                if (best.error == 0) break;
            }
            if (best.error == 0) break;
        }
    }
    if (best.error != 0 && count > 0) {
        // Principal axis of the colors (power iteration on the covariance),
        // endpoints at the extreme projections.
        int opaque = 0;
        for (int i = 0; i < 16; ++i) {
            if (in.transparent[i]) continue;
            mean[0] += in.texel[i].r, mean[1] += in.texel[i].g, mean[2] += in.texel[i].b;
            ++opaque;
        }
        for (double& m : mean) m /= opaque;
        double cov[3][3] = {};
        for (int i = 0; i < 16; ++i) {
            if (in.transparent[i]) continue;
            const double d[3] = {in.texel[i].r - mean[0], in.texel[i].g - mean[1], in.texel[i].b - mean[2]};
            for (int a = 0; a < 3; ++a)
                for (int b = 0; b < 3; ++b) cov[a][b] += d[a] * d[b];
        }
        double axis[3] = {1, 1, 1};
        for (int iteration = 0; iteration < 8; ++iteration) {
            double next[3];
            for (int a = 0; a < 3; ++a) next[a] = cov[a][0] * axis[0] + cov[a][1] * axis[1] + cov[a][2] * axis[2];
            const double norm = std::sqrt(next[0] * next[0] + next[1] * next[1] + next[2] * next[2]);
            if (!(norm > 1e-9)) break;
            for (int a = 0; a < 3; ++a) axis[a] = next[a] / norm;
        }
        double lo = 1e30, hi = -1e30;
        for (int i = 0; i < 16; ++i) {
            if (in.transparent[i]) continue;
            const double t = (in.texel[i].r - mean[0]) * axis[0] + (in.texel[i].g - mean[1]) * axis[1] +
                             (in.texel[i].b - mean[2]) * axis[2];
            lo = t < lo ? t : lo;
            hi = t > hi ? t : hi;
        }
        TryEndpoints(in, Quantize565(mean[0] + hi * axis[0], mean[1] + hi * axis[1], mean[2] + hi * axis[2]),
                     Quantize565(mean[0] + lo * axis[0], mean[1] + lo * axis[1], mean[2] + lo * axis[2]), &best);
        // Greedy refinement: nudge each endpoint channel by one step while
        // that lowers the error.
        static const unsigned kSteps[] = {1u << 11, 1u << 5, 1u};
        static const unsigned kMasks[] = {31u << 11, 63u << 5, 31u};
        for (int pass = 0; pass < 4 && best.error > 0; ++pass) {
            const long before = best.error;
            for (int endpoint = 0; endpoint < 2; ++endpoint) {
                for (int channel = 0; channel < 3; ++channel) {
                    for (int sign = -1; sign <= 1; sign += 2) {
                        unsigned e[2] = {best.c0, best.c1};
                        const unsigned field = e[endpoint] & kMasks[channel];
                        if (sign < 0 && field == 0) continue;
                        if (sign > 0 && field == kMasks[channel]) continue;
                        e[endpoint] = sign < 0 ? e[endpoint] - kSteps[channel] : e[endpoint] + kSteps[channel];
                        TryEndpoints(in, e[0], e[1], &best);
                    }
                }
            }
            if (best.error == before) break;
        }
    }
    WriteU16(out, best.c0);
    WriteU16(out + 2, best.c1);
    WriteU16(out + 4, unsigned(best.codes & 0xffffu));
    WriteU16(out + 6, unsigned(best.codes >> 16));
}

struct AlphaChoice {
    int a0 = 0, a1 = 0;
    uint64_t codes = 0;
    long error = -1;
};

void TryAlpha(const int alpha[16], int a0, int a1, AlphaChoice* best) {
    if (a0 < 0 || a0 > 255 || a1 < 0 || a1 > 255) return;
    int palette[8];
    AlphaPalette(unsigned(a0), unsigned(a1), palette);
    long error = 0;
    uint64_t codes = 0;
    for (int i = 0; i < 16; ++i) {
        int code = 0, bestDistance = 1 << 30;
        for (int c = 0; c < 8; ++c) {
            const int d = (alpha[i] - palette[c]) * (alpha[i] - palette[c]);
            if (d < bestDistance) bestDistance = d, code = c;
        }
        error += bestDistance;
        codes |= uint64_t(code) << (3 * i);
    }
    if (best->error < 0 || error < best->error) *best = {a0, a1, codes, error};
}

// Interpolated alpha (DXT4/5): the 8-value mode spans [min, max]; the
// 6-value mode spans the values other than 0 and 255, which it has as
// codes. For exactness, the smallest and largest value are also tried at
// every pair of palette positions with the endpoints solved from them.
void EncodeInterpolatedAlpha(const int alpha[16], uint8_t out[8]) {
    AlphaChoice best;
    int lo = 255, hi = 0, innerLo = 255, innerHi = 0;
    for (int i = 0; i < 16; ++i) {
        lo = alpha[i] < lo ? alpha[i] : lo;
        hi = alpha[i] > hi ? alpha[i] : hi;
        if (alpha[i] != 0 && alpha[i] != 255) {
            innerLo = alpha[i] < innerLo ? alpha[i] : innerLo;
            innerHi = alpha[i] > innerHi ? alpha[i] : innerHi;
        }
    }
    if (innerLo > innerHi) innerLo = innerHi = lo;
    TryAlpha(alpha, hi, lo, &best);            // 8 values (or equal endpoints)
    TryAlpha(alpha, innerLo, innerHi, &best);  // 6 values plus 0 and 255
    for (int mode = 0; mode < 2 && best.error != 0; ++mode) {
        // Positions t/steps from the lower endpoint: 8-value mode has a1
        // below a0 (steps 7), 6-value mode a0 below a1 (steps 5).
        const int steps = mode == 0 ? 7 : 5;
        const int m = mode == 0 ? lo : innerLo, mm = mode == 0 ? hi : innerHi;
        for (int s = 0; s <= steps && best.error != 0; ++s) {
            for (int u = s + 1; u <= steps && best.error != 0; ++u) {
                const double d = double(mm - m) * steps / (u - s);
                const double low = m - d * s / steps;
                const int l = int(std::lround(low)), h = int(std::lround(low + d));
                for (int dl = -1; dl <= 1; ++dl) {
                    for (int dh = -1; dh <= 1; ++dh) {
                        if (mode == 0) TryAlpha(alpha, h + dh, l + dl, &best);
                        else TryAlpha(alpha, l + dl, h + dh, &best);
                    }
                }
            }
        }
    }
    out[0] = uint8_t(best.a0);
    out[1] = uint8_t(best.a1);
    for (int i = 0; i < 6; ++i) out[2 + i] = uint8_t(best.codes >> (8 * i));
}

}  // namespace

bool EncodeDxt(D3DFORMAT format, const Float4 in[16], uint8_t* dst) {
    if (!IsDxt(format) || !in || !dst) return false;
    ColorInput colors;
    colors.dxt1 = format == D3DFMT_DXT1;
    colors.anyTransparent = false;
    int alpha[16];
    for (int i = 0; i < 16; ++i) {
        colors.texel[i] = {ToByte(in[i].r), ToByte(in[i].g), ToByte(in[i].b)};
        alpha[i] = ToByte(in[i].a);
        colors.transparent[i] = colors.dxt1 && alpha[i] < 128;
        colors.anyTransparent |= colors.transparent[i];
    }
    if (colors.dxt1) {
        EncodeColors(colors, dst);
        return true;
    }
    EncodeColors(colors, dst + 8);
    if (format == D3DFMT_DXT2 || format == D3DFMT_DXT3) {
        uint64_t bits = 0;
        for (int i = 0; i < 16; ++i) {
            const uint64_t v = uint64_t(std::floor(double(alpha[i]) * 15.0 / 255.0 + 0.5));
            bits |= v << (4 * i);
        }
        WriteU64(dst, bits);
    } else {
        EncodeInterpolatedAlpha(alpha, dst);
    }
    return true;
}

}  // namespace codec
}  // namespace soft9
