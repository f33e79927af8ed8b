// Internal to sample_quad.cpp: the bilinear level pass of a 2-D A8R8G8B8 /
// X8R8G8B8 level (no sRGB) for a whole quad that reads one level, in
// SSE2 with the four lanes in one register and the channels in separate
// registers (structure of arrays). Each step gives exactly the bits of the
// scalar formulation (address_modes.h, sample_quad.cpp's LevelPassFor):
//
//  - WRAP's reduction frac(c) is c - floor(c) for |c| < 2^23 and 0 for
//    larger, infinite and NaN c (FloorFast returns those unchanged, so the
//    scalar c - c is 0 or NaN, and NaN clamps to 0); c - floor(c) lies in
//    [0, 1] already, so its clamp is a no-op.
//  - CLAMP's reduction clamp(c, -1, 2) is MAXPS / MINPS: MAXPS(c, -1) is
//    c > -1 ? c : -1 (NaN -> -1) and equals c >= -1 ? c : -1 also at c = -1.
//  - T = c * n - 0.5 and floor(T) (|T| < 2^16: truncation, minus 1 where
//    the truncation lies above T); frac = T - floor(T).
//  - WRAP's index on a power-of-two n is i & (n - 1) (i lies in [-1, n]);
//    CLAMP's clamp to [0, n - 1] is PMAXSW / PMINSW on the 32-bit lanes:
//    for |i| < 2^15 the high halves are 0 or -1 and come out 0, the low
//    halves are the signed 16-bit clamp.
//  - byte / 255 by DIVPS (sample_simd.h), channel by channel.
//  - the lerps x + f * (y - x): rows along x, then the rows along y.
#pragma once

#include "core/texture/address_modes.h"
#include "core/texture/sample_simd.h"
#include "core/texture/texture_view.h"

#include <algorithm>
#include <cstdint>

#if SOFT9_SAMPLE_SIMD

namespace soft9 {
namespace sample_soa {

using sample_simd::Select;

// One axis of the quad: the coordinate after the address mode's reduction
// (WRAP and CLAMP; the other modes keep the raw coordinate and go through
// address_modes.h per level).
struct AxisCoord {
    AddressMode mode;
    __m128 reduced;
    const float* raw;
};

[[gnu::always_inline]] inline AxisCoord ReduceAxis(AddressMode mode, const float* c) {
    const __m128 x = _mm_loadu_ps(c);
    __m128 reduced = x;
    if (mode == AddressMode::Wrap) {
        const __m128 magnitude = _mm_and_ps(x, _mm_castsi128_ps(_mm_set1_epi32(0x7fffffff)));
        const __m128 small = _mm_cmplt_ps(magnitude, _mm_set1_ps(8388608.0f));
        reduced = _mm_and_ps(small, _mm_sub_ps(x, sample_simd::FloorSmall(x)));
    } else if (mode == AddressMode::Clamp) {
        reduced = _mm_min_ps(_mm_max_ps(x, _mm_set1_ps(-1.0f)), _mm_set1_ps(2.0f));
    }
    return {mode, reduced, c};
}

// The two taps of the four lanes on one axis of n texels.
struct AxisTaps {
    __m128i i0, i1;
    __m128 frac;  // weight of i1
};

[[gnu::always_inline]] inline AxisTaps LinearTaps(const AxisCoord& axis, int n) {
    AxisTaps taps;
    if (axis.mode != AddressMode::Wrap && axis.mode != AddressMode::Clamp) {
        alignas(16) int i0[4], i1[4];
        alignas(16) float frac[4];
        uint8_t in0[4], in1[4];  // no BORDER here: always inside
        const int size[4] = {n, n, n, n};
        AddressLinearAxis(axis.mode, axis.raw, size, i0, i1, frac, in0, in1);
        taps.i0 = _mm_load_si128(reinterpret_cast<const __m128i*>(i0));
        taps.i1 = _mm_load_si128(reinterpret_cast<const __m128i*>(i1));
        taps.frac = _mm_load_ps(frac);
        return taps;
    }
    const __m128 t = _mm_sub_ps(_mm_mul_ps(axis.reduced, _mm_set1_ps(float(n))), _mm_set1_ps(0.5f));
    const __m128i truncated = _mm_cvttps_epi32(t);
    // floor(T) = trunc(T) - 1 where trunc(T) > T (the mask is -1 there).
    const __m128i i = _mm_add_epi32(truncated, _mm_castps_si128(_mm_cmpgt_ps(_mm_cvtepi32_ps(truncated), t)));
    taps.frac = _mm_sub_ps(t, _mm_cvtepi32_ps(i));
    const __m128i j = _mm_add_epi32(i, _mm_set1_epi32(1));
    const __m128i last = _mm_set1_epi32(n - 1);
    if (axis.mode == AddressMode::Clamp) {
        if (n < 16384) {
            const __m128i zero = _mm_setzero_si128();
            taps.i0 = _mm_min_epi16(_mm_max_epi16(i, zero), last);
            taps.i1 = _mm_min_epi16(_mm_max_epi16(j, zero), last);
        } else {
            taps.i0 = sample_simd::ClampIndex(i, last);
            taps.i1 = sample_simd::ClampIndex(j, last);
        }
    } else if ((n & (n - 1)) == 0) {
        taps.i0 = _mm_and_si128(i, last);
        taps.i1 = _mm_and_si128(j, last);
    } else {
        const __m128i count = _mm_set1_epi32(n);
        taps.i0 = sample_simd::WrapIndex(i, count, last);
        taps.i1 = sample_simd::WrapIndex(j, count, last);
    }
    return taps;
}

// The low 32 bits of i * k per lane (SSE2 has no PMULLD).
inline __m128i MultiplyLow(__m128i i, uint32_t k) {
    const __m128i kk = _mm_set1_epi32(int(k));
    const __m128i even = _mm_mul_epu32(i, kk);
    const __m128i odd = _mm_mul_epu32(_mm_srli_epi64(i, 32), kk);
    return _mm_unpacklo_epi32(_mm_shuffle_epi32(even, _MM_SHUFFLE(0, 0, 2, 0)),
                              _mm_shuffle_epi32(odd, _MM_SHUFFLE(0, 0, 2, 0)));
}

inline __m128i Load32(const uint8_t* p) { return _mm_cvtsi32_si128(int(sample_simd::Load32(p))); }

// Four DWORDs, one per lane, into one register.
inline __m128i Gather4(const uint8_t* base, const uint32_t* offset) {
    const __m128i a = _mm_unpacklo_epi32(Load32(base + offset[0]), Load32(base + offset[1]));
    const __m128i b = _mm_unpacklo_epi32(Load32(base + offset[2]), Load32(base + offset[3]));
    return _mm_unpacklo_epi64(a, b);
}

// The four taps of every lane: t[0] (x0, y0), t[1] (x1, y0), t[2] (x0,
// y1), t[3] (x1, y1), each a register of the lanes' DWORDs.
[[gnu::always_inline]] inline void GatherTaps(const TextureLevelView& lv, const AxisTaps& x, const AxisTaps& y,
                                              __m128i t[4]) {
    const uint32_t pitch = uint32_t(lv.rowPitch);
    const __m128i row0 = MultiplyLow(y.i0, pitch), row1 = MultiplyLow(y.i1, pitch);
    const __m128i x0 = _mm_slli_epi32(x.i0, 2);
    alignas(16) uint32_t offset[16];
    _mm_store_si128(reinterpret_cast<__m128i*>(offset), _mm_add_epi32(row0, x0));
    _mm_store_si128(reinterpret_cast<__m128i*>(offset + 4), _mm_add_epi32(row1, x0));
    const int adjacent = _mm_movemask_epi8(_mm_cmpeq_epi32(x.i1, _mm_add_epi32(x.i0, _mm_set1_epi32(1))));
    if (adjacent == 0xffff) {
        // x1 = x0 + 1 in every lane: one 8-byte load per lane and row
        // reads both taps (x0 + 1 is inside the row, so the load is too).
        const uint8_t* base = lv.data;
        const auto pair = [&](unsigned k) {
            return _mm_loadl_epi64(reinterpret_cast<const __m128i*>(base + offset[k]));
        };
        const __m128 r0a = _mm_castsi128_ps(_mm_unpacklo_epi64(pair(0), pair(1)));
        const __m128 r0b = _mm_castsi128_ps(_mm_unpacklo_epi64(pair(2), pair(3)));
        const __m128 r1a = _mm_castsi128_ps(_mm_unpacklo_epi64(pair(4), pair(5)));
        const __m128 r1b = _mm_castsi128_ps(_mm_unpacklo_epi64(pair(6), pair(7)));
        t[0] = _mm_castps_si128(_mm_shuffle_ps(r0a, r0b, _MM_SHUFFLE(2, 0, 2, 0)));
        t[1] = _mm_castps_si128(_mm_shuffle_ps(r0a, r0b, _MM_SHUFFLE(3, 1, 3, 1)));
        t[2] = _mm_castps_si128(_mm_shuffle_ps(r1a, r1b, _MM_SHUFFLE(2, 0, 2, 0)));
        t[3] = _mm_castps_si128(_mm_shuffle_ps(r1a, r1b, _MM_SHUFFLE(3, 1, 3, 1)));
        return;
    }
    const __m128i x1 = _mm_slli_epi32(x.i1, 2);
    _mm_store_si128(reinterpret_cast<__m128i*>(offset + 8), _mm_add_epi32(row0, x1));
    _mm_store_si128(reinterpret_cast<__m128i*>(offset + 12), _mm_add_epi32(row1, x1));
    t[0] = Gather4(lv.data, offset);
    t[1] = Gather4(lv.data, offset + 8);
    t[2] = Gather4(lv.data, offset + 4);
    t[3] = Gather4(lv.data, offset + 12);
}

inline __m128 UnormChannel(__m128i bytes) { return _mm_div_ps(_mm_cvtepi32_ps(bytes), _mm_set1_ps(255.0f)); }

// The channels (r, g, b, a) of four A8R8G8B8 DWORDs (0xAARRGGBB) as byte /
// 255; kOpaque (X8R8G8B8) leaves alpha out (the caller's alpha is 1).
template <bool kOpaque>
inline void UnormChannels(__m128i texels, __m128 c[4]) {
    const __m128i low = _mm_set1_epi32(0xff);
    c[0] = UnormChannel(_mm_and_si128(_mm_srli_epi32(texels, 16), low));
    c[1] = UnormChannel(_mm_and_si128(_mm_srli_epi32(texels, 8), low));
    c[2] = UnormChannel(_mm_and_si128(texels, low));
    if (!kOpaque) c[3] = UnormChannel(_mm_srli_epi32(texels, 24));
}

inline __m128 Lerp(__m128 x, __m128 y, __m128 f) { return sample_simd::Lerp(x, y, f); }

// One bilinear level for the quad: out[c] holds channel c (r, g, b, a) of
// the four lanes. X8R8G8B8's alpha is 1 (every tap's alpha is 1, and so is
// every lerp of them: 1 + f * (1 - 1) = 1).
template <bool kOpaque>
[[gnu::always_inline]] inline void BilinearLevel(const TextureLevelView& lv, const AxisCoord& u, const AxisCoord& v,
                                                 __m128 out[4]) {
    const int w = int(std::max(lv.width, 1u)), h = int(std::max(lv.height, 1u));
    const AxisTaps x = LinearTaps(u, w);
    const AxisTaps y = LinearTaps(v, h);
    __m128i taps[4];
    GatherTaps(lv, x, y, taps);
    __m128 t00[4], t10[4], t01[4], t11[4];
    UnormChannels<kOpaque>(taps[0], t00);
    UnormChannels<kOpaque>(taps[1], t10);
    UnormChannels<kOpaque>(taps[2], t01);
    UnormChannels<kOpaque>(taps[3], t11);
    constexpr int kChannels = kOpaque ? 3 : 4;
#pragma GCC unroll 4
    for (int c = 0; c < kChannels; ++c) {
        out[c] = Lerp(Lerp(t00[c], t10[c], x.frac), Lerp(t01[c], t11[c], x.frac), y.frac);
    }
    if (kOpaque) out[3] = _mm_set1_ps(1.0f);
}

// Four registers of four (r, g, b, a) texels <-> four channel registers.
inline void Transpose(__m128 m[4]) { _MM_TRANSPOSE4_PS(m[0], m[1], m[2], m[3]); }

}  // namespace sample_soa
}  // namespace soft9

#endif  // SOFT9_SAMPLE_SIMD
