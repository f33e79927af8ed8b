// Four-lane helpers for the per-quad loops of the pixel pipeline, in SSE2
// (every x86-64 has it; no -march flag needed). Each one gives exactly the
// bits of the scalar expression it names, so the images do not depend on
// which form runs; other targets get that scalar form.
#pragma once

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace soft9 {

// v[i] = saturate(v[i]) for four floats: x > 0 ? (x < 1 ? x : 1) : 0, so NaN
// gives 0 and -0 gives +0. MAXPS(x, 0) returns x only when x > 0 (its second
// operand otherwise, NaN included), MINPS(y, 1) y only when y < 1: the same
// two selects, without the branches g++ makes of them.
inline void SaturateFour(float* v) {
#if defined(__SSE2__)
    const __m128 x = _mm_loadu_ps(v);
    _mm_storeu_ps(v, _mm_min_ps(_mm_max_ps(x, _mm_setzero_ps()), _mm_set1_ps(1.0f)));
#else
    for (unsigned i = 0; i < 4; ++i) {
        const float x = v[i] > 0.0f ? v[i] : 0.0f;
        v[i] = x < 1.0f ? x : 1.0f;
    }
#endif
}

// out[i] = saturate(in[i]).
inline void SaturateFour(const float* in, float* out) {
#if defined(__SSE2__)
    const __m128 x = _mm_loadu_ps(in);
    _mm_storeu_ps(out, _mm_min_ps(_mm_max_ps(x, _mm_setzero_ps()), _mm_set1_ps(1.0f)));
#else
    for (unsigned i = 0; i < 4; ++i) {
        const float x = in[i] > 0.0f ? in[i] : 0.0f;
        out[i] = x < 1.0f ? x : 1.0f;
    }
#endif
}

// out[i] = std::clamp(in[i], 0.0f, 1.0f), bit for bit: v < 0 ? 0 : (1 < v ?
// 1 : v), so NaN stays NaN and -0 stays -0 (unlike SaturateFour).
// MAXPS(a, b) is a > b ? a : b and MINPS(a, b) a < b ? a : b, so with the
// constant as the first operand they are exactly those two selects.
#if defined(__SSE2__)
inline __m128 ClampUnitLanes(__m128 x) { return _mm_min_ps(_mm_set1_ps(1.0f), _mm_max_ps(_mm_setzero_ps(), x)); }
#endif

inline void ClampUnitFour(const float* in, float* out) {
#if defined(__SSE2__)
    _mm_storeu_ps(out, ClampUnitLanes(_mm_loadu_ps(in)));
#else
    for (unsigned i = 0; i < 4; ++i) {
        const float x = 0.0f > in[i] ? 0.0f : in[i];
        out[i] = 1.0f < x ? 1.0f : x;
    }
#endif
}

// out[i] = std::clamp(a[i] * b[i], 0.0f, 1.0f), bit for bit (one IEEE
// single product per lane, then ClampUnitFour's selects).
inline void MultiplyClampUnitFour(const float* a, const float* b, float* out) {
#if defined(__SSE2__)
    _mm_storeu_ps(out, ClampUnitLanes(_mm_mul_ps(_mm_loadu_ps(a), _mm_loadu_ps(b))));
#else
    float products[4];
    for (unsigned i = 0; i < 4; ++i) products[i] = a[i] * b[i];
    ClampUnitFour(products, out);
#endif
}

}  // namespace soft9
