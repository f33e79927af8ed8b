// Internal to sample_quad.cpp: the AVX2 form of sample_soa.h's quad-uniform
// bilinear / trilinear pass over A8R8G8B8 / X8R8G8B8 (no sRGB), compiled
// for AVX2 by function attribute and chosen at run time
// (__builtin_cpu_supports), so the library still runs on any x86-64. No
// FMA: every multiply and add rounds on its own, as in the SSE2 and scalar
// forms, and each lane goes through the same IEEE operations in the same
// order (sample_soa.h explains the address arithmetic), so the bits are the
// same whichever form runs.
//
// Eight lanes hold two sets of the quad's four lanes:
//  - trilinear: level 0 in lanes 0-3, level 1 in lanes 4-7, so both
//    levels' address arithmetic, taps, conversions and lerps run at once,
//    and the mip blend mixes the two halves;
//  - bilinear: the x axis in lanes 0-3 and the y axis in lanes 4-7 for
//    the address arithmetic, then the y0 row in lanes 0-3 and the y1 row
//    in lanes 4-7 for the taps, and the row blend mixes the halves.
// Taps are read with VPGATHERDD (32-bit offsets from one base: level 1's
// offsets include its distance from level 0, so the caller checks that it
// fits).
//
// The batch entry's pair passes (BilinearPair, TrilinearPair) instead hold
// two quads in the eight lanes (quad 2p in lanes 0-3, 2p + 1 in lanes 4-7),
// each axis and level in registers of its own, and read a row's two taps
// as one 8-byte gather element where x1 = x0 + 1 in every lane.
#pragma once

#include "core/format/texel_codec.h"
#include "core/texture/address_modes.h"
#include "core/texture/sample_soa.h"
#include "core/texture/texture_view.h"

#if SOFT9_SAMPLE_SIMD && defined(__GNUC__)
#define SOFT9_SAMPLE_AVX2 1
#include <immintrin.h>
#define SOFT9_AVX2_FUNCTION __attribute__((target("avx2"), always_inline)) inline
#else
#define SOFT9_SAMPLE_AVX2 0
#endif

#if SOFT9_SAMPLE_AVX2

#include <cstddef>
#include <cstdint>

namespace soft9 {
namespace sample_avx2 {

SOFT9_AVX2_FUNCTION __m256 Lerp(__m256 x, __m256 y, __m256 f) {
    return _mm256_add_ps(x, _mm256_mul_ps(f, _mm256_sub_ps(y, x)));
}
SOFT9_AVX2_FUNCTION __m128 Lerp(__m128 x, __m128 y, __m128 f) {
    return _mm_add_ps(x, _mm_mul_ps(f, _mm_sub_ps(y, x)));
}

SOFT9_AVX2_FUNCTION __m256i Pair(int low, int high) {
    return _mm256_setr_epi32(low, low, low, low, high, high, high, high);
}

// Two axes of n (lanes 0-3) and m texels (lanes 4-7), both in `mode` (WRAP
// or CLAMP): the constants of their address arithmetic.
struct AxisPair {
    __m256 size;
    __m256i count, last;
    AddressMode mode;
    bool powersOfTwo;
};

SOFT9_AVX2_FUNCTION AxisPair MakeAxisPair(AddressMode mode, int n, int m) {
    AxisPair a;
    a.count = Pair(n, m);
    a.size = _mm256_cvtepi32_ps(a.count);
    a.last = Pair(n - 1, m - 1);
    a.mode = mode;
    a.powersOfTwo = (n & (n - 1)) == 0 && (m & (m - 1)) == 0;
    return a;
}

// The taps of the two sets of four lanes: sample_soa.h's LinearTaps.
struct Taps {
    __m256i i0, i1;
    __m256 frac;
};

SOFT9_AVX2_FUNCTION Taps LinearTaps(const AxisPair& axes, __m256 reduced) {
    Taps taps;
    const __m256 t = _mm256_sub_ps(_mm256_mul_ps(reduced, axes.size), _mm256_set1_ps(0.5f));
    const __m256i truncated = _mm256_cvttps_epi32(t);
    const __m256 above = _mm256_cmp_ps(_mm256_cvtepi32_ps(truncated), t, _CMP_GT_OQ);
    const __m256i i = _mm256_add_epi32(truncated, _mm256_castps_si256(above));
    taps.frac = _mm256_sub_ps(t, _mm256_cvtepi32_ps(i));
    const __m256i j = _mm256_add_epi32(i, _mm256_set1_epi32(1));
    const __m256i last = axes.last;
    if (axes.mode == AddressMode::Clamp) {
        const __m256i zero = _mm256_setzero_si256();
        taps.i0 = _mm256_min_epi32(_mm256_max_epi32(i, zero), last);
        taps.i1 = _mm256_min_epi32(_mm256_max_epi32(j, zero), last);
    } else if (axes.powersOfTwo) {
        taps.i0 = _mm256_and_si256(i, last);
        taps.i1 = _mm256_and_si256(j, last);
    } else {
        // i < 0: i += n; i > n - 1: i -= n (i in [-1, n]).
        const __m256i count = axes.count, zero = _mm256_setzero_si256();
        taps.i0 = _mm256_add_epi32(i, _mm256_and_si256(_mm256_cmpgt_epi32(zero, i), count));
        taps.i1 = _mm256_sub_epi32(j, _mm256_and_si256(_mm256_cmpgt_epi32(j, last), count));
    }
    return taps;
}

SOFT9_AVX2_FUNCTION __m256 Both(__m128 low, __m128 high) { return _mm256_set_m128(high, low); }

// One channel of eight A8R8G8B8 DWORDs as byte / 255: byte `shift / 8`.
template <int kShift>
SOFT9_AVX2_FUNCTION __m256 UnormChannel(__m256i texels) {
    __m256i bytes;
    if constexpr (kShift == 24) {
        bytes = _mm256_srli_epi32(texels, 24);
    } else {
        constexpr char b = char(kShift / 8), z = char(0x80);
        bytes = _mm256_shuffle_epi8(texels, _mm256_setr_epi8(b, z, z, z, b + 4, z, z, z, b + 8, z, z, z, b + 12, z, z,
                                                             z, b, z, z, z, b + 4, z, z, z, b + 8, z, z, z, b + 12, z,
                                                             z, z));
    }
    return _mm256_div_ps(_mm256_cvtepi32_ps(bytes), _mm256_set1_ps(255.0f));
}

// (r, g, b, a) of eight DWORDs; kOpaque leaves alpha out.
template <bool kOpaque>
SOFT9_AVX2_FUNCTION void UnormChannels(__m256i texels, __m256 c[4]) {
    c[0] = UnormChannel<16>(texels);
    c[1] = UnormChannel<8>(texels);
    c[2] = UnormChannel<0>(texels);
    if (!kOpaque) c[3] = UnormChannel<24>(texels);
}

SOFT9_AVX2_FUNCTION __m256i Gather(const uint8_t* base, __m256i offset) {
    return _mm256_i32gather_epi32(reinterpret_cast<const int*>(base), offset, 1);
}

// One quad's work (UniformBytes, the per-quad entries; the batch entry
// uses the pair passes below) in three steps:
//  1. AddressQuad: the address arithmetic, giving the taps' 32-bit offsets
//     from one base and the weights (MakeLevelSetup the part that depends
//     on the levels only, AddressQuadWith the quad's own);
//  2. GatherQuad: the taps' DWORDs;
//  3. BlendQuad: byte / 255 and the lerps, as channel registers.
// Trilinear: level 0 in lanes 0-3 and level 1 in lanes 4-7 of every
// register, the taps (x0, y0), (x1, y0), (x0, y1), (x1, y1), blended along
// x (fx), y (fy), then the halves by the mip weight. Bilinear: rows y0
// (lanes 0-3) and y1 (lanes 4-7), the taps x0 and x1, blended along x
// (fx, the same in both halves), then the halves by fy (lanes 0-3).
struct QuadTaps {
    const uint8_t* base;
    __m256i offset[4];  // trilinear 4, bilinear 2
    __m256 fx, fy;
    float mip;  // trilinear: weight of level 1
    bool trilinear;
};

// The constants of a quad's address arithmetic, those of its levels (so
// that a batch whose quads read the same levels works them out once).
struct LevelSetup {
    const uint8_t* base;
    AxisPair x, y;  // trilinear: x (level a | level b), y likewise; bilinear: x is (width | height)
    __m256i pitch, start;
    AddressMode modeU, modeV;
    bool trilinear;
};

// False: a case this form leaves to the SSE2 one (an address mode other
// than WRAP and CLAMP, bilinear with different modes on u and v, levels
// too far apart for 32-bit offsets). level1 and frac as in the uniform
// plan: frac > 0 blends level1 in.
SOFT9_AVX2_FUNCTION bool MakeLevelSetup(const TextureView& view, const AddressMode address[2], unsigned level0,
                                        unsigned level1, float frac, LevelSetup* setup) {
    const auto vectorMode = [](AddressMode m) { return m == AddressMode::Wrap || m == AddressMode::Clamp; };
    if (!vectorMode(address[0]) || !vectorMode(address[1])) return false;
    const TextureLevelView& a = view.levels[0][level0];
    setup->base = a.data;
    setup->modeU = address[0];
    setup->modeV = address[1];
    const int wa = int(a.width > 1 ? a.width : 1), ha = int(a.height > 1 ? a.height : 1);
    if (!(frac > 0.0f)) {
        if (address[0] != address[1]) return false;
        setup->x = MakeAxisPair(address[0], wa, ha);
        setup->pitch = _mm256_set1_epi32(int(a.rowPitch));
        setup->trilinear = false;
        return true;
    }
    const TextureLevelView& b = view.levels[0][level1];
    // (As integers: the levels may be separate allocations.)
    const ptrdiff_t distance = ptrdiff_t(reinterpret_cast<uintptr_t>(b.data) - reinterpret_cast<uintptr_t>(a.data));
    if (!(distance > -(ptrdiff_t(1) << 30) && distance < (ptrdiff_t(1) << 30))) return false;
    const int wb = int(b.width > 1 ? b.width : 1), hb = int(b.height > 1 ? b.height : 1);
    setup->x = MakeAxisPair(address[0], wa, wb);
    setup->y = MakeAxisPair(address[1], ha, hb);
    setup->pitch = Pair(int(a.rowPitch), int(b.rowPitch));
    setup->start = Pair(0, int(distance));
    setup->trilinear = true;
    return true;
}

// The quad's taps under its levels' setup; frac is the plan's (the weight
// of level 1 where trilinear).
SOFT9_AVX2_FUNCTION void AddressQuadWith(const LevelSetup& setup, float frac, const float* u, const float* v,
                                         QuadTaps* q) {
    q->base = setup.base;
    const sample_soa::AxisCoord cu = sample_soa::ReduceAxis(setup.modeU, u);
    const sample_soa::AxisCoord cv = sample_soa::ReduceAxis(setup.modeV, v);
    if (!setup.trilinear) {
        const Taps xy = LinearTaps(setup.x, Both(cu.reduced, cv.reduced));
        // Rows y0 (lanes 0-3) and y1 (lanes 4-7); x0 and x1 in both halves.
        const __m256i y = _mm256_permute2x128_si256(xy.i0, xy.i1, 0x31);
        const __m256i rows = _mm256_mullo_epi32(y, setup.pitch);
        const __m256i x0 = _mm256_permute2x128_si256(xy.i0, xy.i0, 0x00);
        const __m256i x1 = _mm256_permute2x128_si256(xy.i1, xy.i1, 0x00);
        q->offset[0] = _mm256_add_epi32(rows, _mm256_slli_epi32(x0, 2));
        q->offset[1] = _mm256_add_epi32(rows, _mm256_slli_epi32(x1, 2));
        q->fx = _mm256_permute2f128_ps(xy.frac, xy.frac, 0x00);
        q->fy = _mm256_permute2f128_ps(xy.frac, xy.frac, 0x11);
        q->mip = 0.0f;
        q->trilinear = false;
        return;
    }
    const Taps x = LinearTaps(setup.x, Both(cu.reduced, cu.reduced));
    const Taps y = LinearTaps(setup.y, Both(cv.reduced, cv.reduced));
    const __m256i row0 = _mm256_add_epi32(_mm256_mullo_epi32(y.i0, setup.pitch), setup.start);
    const __m256i row1 = _mm256_add_epi32(_mm256_mullo_epi32(y.i1, setup.pitch), setup.start);
    const __m256i x0 = _mm256_slli_epi32(x.i0, 2), x1 = _mm256_slli_epi32(x.i1, 2);
    q->offset[0] = _mm256_add_epi32(row0, x0);
    q->offset[1] = _mm256_add_epi32(row0, x1);
    q->offset[2] = _mm256_add_epi32(row1, x0);
    q->offset[3] = _mm256_add_epi32(row1, x1);
    q->fx = x.frac;
    q->fy = y.frac;
    q->mip = frac;
    q->trilinear = true;
}

SOFT9_AVX2_FUNCTION bool AddressQuad(const TextureView& view, const AddressMode address[2], unsigned level0,
                                     unsigned level1, float frac, const float* u, const float* v, QuadTaps* q) {
    LevelSetup setup;
    if (!MakeLevelSetup(view, address, level0, level1, frac, &setup)) return false;
    AddressQuadWith(setup, frac, u, v, q);
    return true;
}

SOFT9_AVX2_FUNCTION void GatherQuad(const QuadTaps& q, __m256i texels[4]) {
    texels[0] = Gather(q.base, q.offset[0]);
    texels[1] = Gather(q.base, q.offset[1]);
    if (q.trilinear) {
        texels[2] = Gather(q.base, q.offset[2]);
        texels[3] = Gather(q.base, q.offset[3]);
    }
}

// Whether every tap's alpha byte is 0xff (an opaque texture's, A8R8G8B8 or
// a decoded DXT1 without transparent blocks, the common case).
SOFT9_AVX2_FUNCTION bool OpaqueTaps(const QuadTaps& q, const __m256i texels[4]) {
    __m256i all = _mm256_and_si256(texels[0], texels[1]);
    if (q.trilinear) all = _mm256_and_si256(all, _mm256_and_si256(texels[2], texels[3]));
    const unsigned ones = unsigned(_mm256_movemask_epi8(_mm256_cmpeq_epi8(all, _mm256_set1_epi8(-1))));
    return (ones & 0x88888888u) == 0x88888888u;
}

// X8R8G8B8's alpha is 1, and so is that of taps whose alpha bytes are all
// 0xff: every tap's alpha is 255 / 255 = 1, and so is every lerp of them (1
// + f * (1 - 1) = 1 + f * 0 = 1, the weights being finite), so those skip
// the alpha channel's conversions and lerps.
template <bool kOpaque>
SOFT9_AVX2_FUNCTION void BlendQuad(const QuadTaps& q, const __m256i texels[4], __m128 out[4]) {
    if constexpr (!kOpaque) {
        if (OpaqueTaps(q, texels)) {
            BlendQuad<true>(q, texels, out);
            return;
        }
    }
    if (q.trilinear) {
        __m256 t00[4], t10[4], t01[4], t11[4];
        UnormChannels<kOpaque>(texels[0], t00);
        UnormChannels<kOpaque>(texels[1], t10);
        UnormChannels<kOpaque>(texels[2], t01);
        UnormChannels<kOpaque>(texels[3], t11);
        const __m128 f = _mm_set1_ps(q.mip);
#pragma GCC unroll 4
        for (int c = 0; c < (kOpaque ? 3 : 4); ++c) {
            const __m256 plane = Lerp(Lerp(t00[c], t10[c], q.fx), Lerp(t01[c], t11[c], q.fx), q.fy);
            out[c] = Lerp(_mm256_castps256_ps128(plane), _mm256_extractf128_ps(plane, 1), f);
        }
    } else {
        __m256 left[4], right[4];
        UnormChannels<kOpaque>(texels[0], left);
        UnormChannels<kOpaque>(texels[1], right);
        const __m128 fy = _mm256_castps256_ps128(q.fy);
#pragma GCC unroll 4
        for (int c = 0; c < (kOpaque ? 3 : 4); ++c) {
            const __m256 rowsBlended = Lerp(left[c], right[c], q.fx);
            out[c] = Lerp(_mm256_castps256_ps128(rowsBlended), _mm256_extractf128_ps(rowsBlended, 1), fy);
        }
    }
    if (kOpaque) out[3] = _mm_set1_ps(1.0f);
}

// Channel registers of a quad stored as channel c of lane l at
// channels[c * stride + l].
SOFT9_AVX2_FUNCTION void StoreChannels(const __m128 out[4], float* channels, unsigned stride) {
    _mm_storeu_ps(channels, out[0]);
    _mm_storeu_ps(channels + stride, out[1]);
    _mm_storeu_ps(channels + 2 * stride, out[2]);
    _mm_storeu_ps(channels + 3 * stride, out[3]);
}

// The bilinear pass over a batch whose quads all read one level (always
// so where the LOD cannot matter): two quads per register, quad 2p in
// lanes 0-3 and quad 2p + 1 in lanes 4-7, each axis in its own registers
// (so u and v may differ in mode), the four taps (x0, y0), (x1, y0), (x0,
// y1), (x1, y1) blended along x (fx), then y (fy). Each lane goes through
// the operations of the one-quad forms in the same order (ReduceAxis,
// LinearTaps, the nested lerps), so the bits are theirs; what this saves
// is the per-quad work around them (half the reductions and address
// steps, no tap records kept between steps, one store per channel and
// pair where the quads' channels are adjacent).
struct PairLevel {
    const uint8_t* base;
    AxisPair x, y;  // the level's width (x) and height (y) in both halves
    __m256i pitch;
};

// False: a case left to the other forms (an address mode other than WRAP
// and CLAMP); *setup is filled in either way.
SOFT9_AVX2_FUNCTION bool MakePairLevel(const TextureView& view, const AddressMode address[2], unsigned level,
                                       PairLevel* setup) {
    const TextureLevelView& lv = view.levels[0][level];
    const int w = int(lv.width > 1 ? lv.width : 1), h = int(lv.height > 1 ? lv.height : 1);
    setup->base = lv.data;
    setup->x = MakeAxisPair(address[0], w, w);
    setup->y = MakeAxisPair(address[1], h, h);
    setup->pitch = _mm256_set1_epi32(int(lv.rowPitch));
    const auto vectorMode = [](AddressMode m) { return m == AddressMode::Wrap || m == AddressMode::Clamp; };
    return vectorMode(address[0]) && vectorMode(address[1]);
}

// sample_soa.h's ReduceAxis over eight lanes (WRAP: c - floor(c) for |c| <
// 2^23, else 0; CLAMP: MAXPS / MINPS to [-1, 2]).
SOFT9_AVX2_FUNCTION __m256 ReduceAxis8(AddressMode mode, __m256 x) {
    if (mode == AddressMode::Wrap) {
        const __m256 magnitude = _mm256_and_ps(x, _mm256_castsi256_ps(_mm256_set1_epi32(0x7fffffff)));
        const __m256 small = _mm256_cmp_ps(magnitude, _mm256_set1_ps(8388608.0f), _CMP_LT_OQ);
        // sample_simd::FloorSmall: trunc(x), minus 1 where it lies above x.
        const __m256 t = _mm256_cvtepi32_ps(_mm256_cvttps_epi32(x));
        const __m256 floor = _mm256_sub_ps(t, _mm256_and_ps(_mm256_cmp_ps(t, x, _CMP_GT_OQ), _mm256_set1_ps(1.0f)));
        return _mm256_and_ps(small, _mm256_sub_ps(x, floor));
    }
    return _mm256_min_ps(_mm256_max_ps(x, _mm256_set1_ps(-1.0f)), _mm256_set1_ps(2.0f));
}

// The four taps of two quads' lanes on one level, from the reduced
// coordinates (ReduceAxis8), and their weights.
struct PairTexels {
    __m256i t[4];  // (x0, y0), (x1, y0), (x0, y1), (x1, y1)
    __m256 fx, fy;
};

// The DWORDs at offset and offset + 4 of the eight lanes: left and right.
// The 8-byte reads go in lane order (0, 1, 4, 5) and (2, 3, 6, 7), so that
// one SHUFPS per tap puts the lanes back in order.
SOFT9_AVX2_FUNCTION void GatherAdjacent(const uint8_t* base, __m256i offset, __m256i* left, __m256i* right) {
    const __m256i order = _mm256_permutevar8x32_epi32(offset, _mm256_setr_epi32(0, 1, 4, 5, 2, 3, 6, 7));
    const auto* pairs = reinterpret_cast<const long long*>(base);
    const __m256 a = _mm256_castsi256_ps(_mm256_i32gather_epi64(pairs, _mm256_castsi256_si128(order), 1));
    const __m256 b = _mm256_castsi256_ps(_mm256_i32gather_epi64(pairs, _mm256_extracti128_si256(order, 1), 1));
    *left = _mm256_castps_si256(_mm256_shuffle_ps(a, b, _MM_SHUFFLE(2, 0, 2, 0)));
    *right = _mm256_castps_si256(_mm256_shuffle_ps(a, b, _MM_SHUFFLE(3, 1, 3, 1)));
}

SOFT9_AVX2_FUNCTION PairTexels GatherPair(const PairLevel& level, __m256 ru, __m256 rv) {
    PairTexels p;
    const Taps x = LinearTaps(level.x, ru);
    const Taps y = LinearTaps(level.y, rv);
    const __m256i row0 = _mm256_mullo_epi32(y.i0, level.pitch), row1 = _mm256_mullo_epi32(y.i1, level.pitch);
    const __m256i x0 = _mm256_slli_epi32(x.i0, 2);
    const __m256i at0 = _mm256_add_epi32(row0, x0), at1 = _mm256_add_epi32(row1, x0);
    const __m256i adjacent = _mm256_cmpeq_epi32(x.i1, _mm256_add_epi32(x.i0, _mm256_set1_epi32(1)));
    if (_mm256_movemask_epi8(adjacent) == -1) {
        // x1 = x0 + 1 in every lane: each lane's two taps of a row are one
        // 8-byte read (inside the row, as x0 + 1 is), half the gathered
        // elements (gathers dominate this pass's cycles).
        GatherAdjacent(level.base, at0, &p.t[0], &p.t[1]);
        GatherAdjacent(level.base, at1, &p.t[2], &p.t[3]);
    } else {
        const __m256i x1 = _mm256_slli_epi32(x.i1, 2);
        p.t[0] = Gather(level.base, at0);
        p.t[1] = Gather(level.base, _mm256_add_epi32(row0, x1));
        p.t[2] = Gather(level.base, at1);
        p.t[3] = Gather(level.base, _mm256_add_epi32(row1, x1));
    }
    p.fx = x.frac;
    p.fy = y.frac;
    return p;
}

// Whether every alpha byte of the DWORDs AND-ed into `all` is 0xff.
SOFT9_AVX2_FUNCTION bool OpaqueBytes(__m256i all) {
    const unsigned ones = unsigned(_mm256_movemask_epi8(_mm256_cmpeq_epi8(all, _mm256_set1_epi8(-1))));
    return (ones & 0x88888888u) == 0x88888888u;
}

SOFT9_AVX2_FUNCTION __m256i AndTexels(const PairTexels& p) {
    return _mm256_and_si256(_mm256_and_si256(p.t[0], p.t[1]), _mm256_and_si256(p.t[2], p.t[3]));
}

// One channel (byte kShift / 8) of the level's bilinear blend: along x,
// then y.
template <int kShift>
SOFT9_AVX2_FUNCTION __m256 PlaneChannel(const PairTexels& p) {
    return Lerp(Lerp(UnormChannel<kShift>(p.t[0]), UnormChannel<kShift>(p.t[1]), p.fx),
                Lerp(UnormChannel<kShift>(p.t[2]), UnormChannel<kShift>(p.t[3]), p.fx), p.fy);
}

// The channels (r, g, b, a) of two quads' lanes at (u, v) on the level. As
// BlendQuad, taps whose alpha bytes are all 0xff blend to alpha 1.
template <bool kOpaque>
SOFT9_AVX2_FUNCTION void BilinearPair(const PairLevel& level, __m256 u, __m256 v, __m256 out[4]) {
    const PairTexels p = GatherPair(level, ReduceAxis8(level.x.mode, u), ReduceAxis8(level.y.mode, v));
    out[0] = PlaneChannel<16>(p);
    out[1] = PlaneChannel<8>(p);
    out[2] = PlaneChannel<0>(p);
    out[3] = kOpaque || OpaqueBytes(AndTexels(p)) ? _mm256_set1_ps(1.0f) : PlaneChannel<24>(p);
}

// The same on two levels (a and b, in the same address modes), blended by
// mip per lane (the weight of b): both levels' bilinear blends, then the
// mip lerp, as BlendQuad's trilinear form. A lane whose mip is 0 keeps a's
// value exactly (the texels are finite: a + 0 * (b - a) = a).
template <bool kOpaque>
SOFT9_AVX2_FUNCTION void TrilinearPair(const PairLevel& a, const PairLevel& b, __m256 u, __m256 v, __m256 mip,
                                       __m256 out[4]) {
    const __m256 ru = ReduceAxis8(a.x.mode, u), rv = ReduceAxis8(a.y.mode, v);
    const PairTexels pa = GatherPair(a, ru, rv);
    const PairTexels pb = GatherPair(b, ru, rv);
    out[0] = Lerp(PlaneChannel<16>(pa), PlaneChannel<16>(pb), mip);
    out[1] = Lerp(PlaneChannel<8>(pa), PlaneChannel<8>(pb), mip);
    out[2] = Lerp(PlaneChannel<0>(pa), PlaneChannel<0>(pb), mip);
    out[3] = kOpaque || OpaqueBytes(_mm256_and_si256(AndTexels(pa), AndTexels(pb)))
                 ? _mm256_set1_ps(1.0f)
                 : Lerp(PlaneChannel<24>(pa), PlaneChannel<24>(pb), mip);
}

// The quad-uniform pass of an A8R8G8B8 / X8R8G8B8 texture (no sRGB):
// levels level0 and level1 blended by frac, stored as channels (channel c
// of lane l at channels[c * stride + l]) or, with channels null, as (r, g,
// b, a) per lane in aos. False (nothing written): AddressQuad's cases.
template <bool kOpaque>
__attribute__((target("avx2"))) bool UniformBytes(const TextureView& view, const AddressMode address[2],
                                                  unsigned level0, unsigned level1, float frac, const float* u,
                                                  const float* v, float* channels, unsigned stride, Float4* aos) {
    QuadTaps q;
    if (!AddressQuad(view, address, level0, level1, frac, u, v, &q)) return false;
    __m256i texels[4];
    GatherQuad(q, texels);
    __m128 out[4];
    BlendQuad<kOpaque>(q, texels, out);
    if (channels) {
        StoreChannels(out, channels, stride);
    } else {
        _MM_TRANSPOSE4_PS(out[0], out[1], out[2], out[3]);
        _mm_storeu_ps(&aos[0].r, out[0]);
        _mm_storeu_ps(&aos[1].r, out[1]);
        _mm_storeu_ps(&aos[2].r, out[2]);
        _mm_storeu_ps(&aos[3].r, out[3]);
    }
    return true;
}

}  // namespace sample_avx2
}  // namespace soft9

#endif  // SOFT9_SAMPLE_AVX2
