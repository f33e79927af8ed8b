// Internal to sample_quad.cpp: SSE2 forms (every x86-64 has SSE2; no -march
// flag needed) of the sampler's per-lane steps. Each gives exactly the bits
// of the scalar expression it replaces (same IEEE operations in the same
// order; selects written as compare + and/andnot/or so NaN, -0 and ties
// behave as the scalar ternaries do), so images do not depend on which form
// runs. Other targets keep the scalar code (sample_quad.cpp checks
// kSampleSimd).
//  - FloorFast, Reduce, Address of address_modes.h for WRAP and CLAMP, four
//    lanes at once;
//  - the A8R8G8B8 texel as floats: byte / 255.0f by DIVPS, which is the
//    correctly rounded quotient and so equals UnormByteTable()[byte] =
//    float(byte / 255.0) for every byte (i / 255 has the 8-bit period of i
//    in binary, so the double's extra rounding never decides; the unit
//    tests check all 256 bytes);
//  - Lerp x + f * (y - x) on the four channels of a texel.
#pragma once

#if defined(__SSE2__)
#include <emmintrin.h>
#define SOFT9_SAMPLE_SIMD 1
#else
#define SOFT9_SAMPLE_SIMD 0
#endif

#include <cstdint>
#include <cstring>

namespace soft9 {
namespace sample_simd {

#if SOFT9_SAMPLE_SIMD

inline __m128 Select(__m128 mask, __m128 a, __m128 b) { return _mm_or_ps(_mm_and_ps(mask, a), _mm_andnot_ps(mask, b)); }
inline __m128i Select(__m128i mask, __m128i a, __m128i b) {
    return _mm_or_si128(_mm_and_si128(mask, a), _mm_andnot_si128(mask, b));
}

// FloorFast: |x| >= 2^23 (and NaN) is x; else t = float(int(x)), t > x ? t - 1 : t.
inline __m128 Floor(__m128 x) {
    const __m128 magnitude = _mm_and_ps(x, _mm_castsi128_ps(_mm_set1_epi32(0x7fffffff)));
    const __m128 small = _mm_cmplt_ps(magnitude, _mm_set1_ps(8388608.0f));
    const __m128 t = _mm_cvtepi32_ps(_mm_cvttps_epi32(x));
    const __m128 floored = _mm_sub_ps(t, _mm_and_ps(_mm_cmpgt_ps(t, x), _mm_set1_ps(1.0f)));
    return Select(small, floored, x);
}

// Floor for |x| < 2^23 (no NaN): FloorFast without its range test.
inline __m128 FloorSmall(__m128 x) {
    const __m128 t = _mm_cvtepi32_ps(_mm_cvttps_epi32(x));
    return _mm_sub_ps(t, _mm_and_ps(_mm_cmpgt_ps(t, x), _mm_set1_ps(1.0f)));
}

// c >= lo ? c : lo, then c <= hi ? c : hi (NaN -> lo).
inline __m128 ClampRange(__m128 c, float lo, float hi) {
    const __m128 l = _mm_set1_ps(lo), h = _mm_set1_ps(hi);
    c = Select(_mm_cmpge_ps(c, l), c, l);
    return Select(_mm_cmple_ps(c, h), c, h);
}

// i < 0 ? 0 : (i >= n ? n - 1 : i), with last = n - 1.
inline __m128i ClampIndex(__m128i i, __m128i last) {
    i = _mm_andnot_si128(_mm_cmplt_epi32(i, _mm_setzero_si128()), i);
    return Select(_mm_cmpgt_epi32(i, last), last, i);
}

// Address<WRAP>: i < 0: i += n; i >= n: i -= n. Its final clamp (for
// n == 1 with i == -1 or 2) is left out: after Reduce, T = c * n - 0.5 lies
// in [-0.5, n - 0.5] (c in [0, 1], and c * n <= n in float too), so i0 is
// in [-1, n - 1] and i1 = i0 + 1 in [0, n], both in [0, n - 1] once wrapped.
inline __m128i WrapIndex(__m128i i, __m128i n, __m128i last) {
    i = _mm_add_epi32(i, _mm_and_si128(_mm_cmplt_epi32(i, _mm_setzero_si128()), n));
    return _mm_sub_epi32(i, _mm_and_si128(_mm_cmpgt_epi32(i, last), n));
}

// LinearAxis of address_modes.h for WRAP (kWrap) or CLAMP: T = Reduce(c) *
// n - 0.5, i0 = floor(T) and i0 + 1 addressed, frac = T - floor(T).
// (T stays within +-2^16 after Reduce, so its floor needs no range test.)
template <bool kWrap>
[[gnu::always_inline]] inline void LinearAxisWrapOrClamp(const float c[4], const int size[4], int i0[4], int i1[4], float frac[4]) {
    const __m128i n = _mm_loadu_si128(reinterpret_cast<const __m128i*>(size));
    const __m128i last = _mm_sub_epi32(n, _mm_set1_epi32(1));
    __m128 x = _mm_loadu_ps(c);
    x = kWrap ? ClampRange(_mm_sub_ps(x, Floor(x)), 0.0f, 1.0f) : ClampRange(x, -1.0f, 2.0f);
    const __m128 t = _mm_sub_ps(_mm_mul_ps(x, _mm_cvtepi32_ps(n)), _mm_set1_ps(0.5f));
    const __m128 f = FloorSmall(t);
    _mm_storeu_ps(frac, _mm_sub_ps(t, f));
    const __m128i i = _mm_cvttps_epi32(f);
    const __m128i j = _mm_add_epi32(i, _mm_set1_epi32(1));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(i0), kWrap ? WrapIndex(i, n, last) : ClampIndex(i, last));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(i1), kWrap ? WrapIndex(j, n, last) : ClampIndex(j, last));
}

// x + f * (y - x) per channel.
inline __m128 Lerp(__m128 x, __m128 y, __m128 f) { return _mm_add_ps(x, _mm_mul_ps(f, _mm_sub_ps(y, x))); }

inline uint32_t Load32(const uint8_t* p) {
    uint32_t v;
    std::memcpy(&v, p, 4);
    return v;
}

// Four A8R8G8B8 texels (DWORDs 0xAARRGGBB) as floats byte / 255 in memory
// order (b, g, r, a). orMask is OR-ed into each DWORD first (0xff000000
// reads X8R8G8B8's X byte as alpha 1).
inline void UnormTexels(uint32_t p0, uint32_t p1, uint32_t p2, uint32_t p3, uint32_t orMask, __m128 out[4]) {
    const __m128i pair0 = _mm_unpacklo_epi32(_mm_cvtsi32_si128(int(p0)), _mm_cvtsi32_si128(int(p1)));
    const __m128i pair1 = _mm_unpacklo_epi32(_mm_cvtsi32_si128(int(p2)), _mm_cvtsi32_si128(int(p3)));
    const __m128i v = _mm_or_si128(_mm_unpacklo_epi64(pair0, pair1), _mm_set1_epi32(int(orMask)));
    const __m128i zero = _mm_setzero_si128();
    const __m128i lo = _mm_unpacklo_epi8(v, zero), hi = _mm_unpackhi_epi8(v, zero);
    const __m128 k = _mm_set1_ps(255.0f);
    out[0] = _mm_div_ps(_mm_cvtepi32_ps(_mm_unpacklo_epi16(lo, zero)), k);
    out[1] = _mm_div_ps(_mm_cvtepi32_ps(_mm_unpackhi_epi16(lo, zero)), k);
    out[2] = _mm_div_ps(_mm_cvtepi32_ps(_mm_unpacklo_epi16(hi, zero)), k);
    out[3] = _mm_div_ps(_mm_cvtepi32_ps(_mm_unpackhi_epi16(hi, zero)), k);
}

// (b, g, r, a) -> (r, g, b, a).
inline __m128 BgraToRgba(__m128 v) { return _mm_shuffle_ps(v, v, _MM_SHUFFLE(3, 0, 1, 2)); }

#endif  // SOFT9_SAMPLE_SIMD

}  // namespace sample_simd
}  // namespace soft9
