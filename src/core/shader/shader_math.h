// The per-component formulas of the D3D9 shader instructions, as the
// Microsoft "asm shader reference" pages give them (vs_1_1-3_0,
// ps_1_1-3_0). Scalar functions: the interpreter applies them lane by lane.
#pragma once

#include <d3d9.h>

#include "core/shader/shader_math_exp_log.h"

#include <cfloat>
#include <cmath>
#include <limits>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace soft9 {
namespace shader_math {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

// rcp: 1/x; x == 0 gives +infinity (the reference: "if (f == 0.0) f =
// PLUS_INFINITY"), of either sign of zero.
inline float Rcp(float x) { return x == 0.0f ? kInfinity : (x == 1.0f ? 1.0f : 1.0f / x); }

// rsq: 1/sqrt(|x|); 0 gives +infinity.
inline float Rsq(float x) {
    const float v = std::fabs(x);
    if (v == 0.0f) return kInfinity;
    return v == 1.0f ? 1.0f : 1.0f / std::sqrt(v);
}

// log / logp (log2(|x|), 0 gives -FLT_MAX: the reference pages say -FLT_MAX,
// not -infinity), exp / expp (2.0+: 2^x) and pow (|x|^y): soft9's own
// functions, shader_math_exp_log.h (scalar and 16-lane forms).

// frc: x - floor(x), in [0, 1).
inline float Frac(float x) { return x - std::floor(x); }

// sgn: -1, 0 or 1.
inline float Sign(float x) { return x > 0.0f ? 1.0f : (x < 0.0f ? -1.0f : 0.0f); }

// _sat: [0, 1], NaN to 0.
inline float Saturate(float x) { return x > 0.0f ? (x < 1.0f ? x : 1.0f) : 0.0f; }

// mova / vs_1_1 mov a0: "rounding to nearest" (halves round up), clamped so
// that the int conversion is defined for any float.
inline int RoundToNearest(float x) {
    const float r = std::floor(x + 0.5f);
    if (!(r > -1048576.0f)) return -1048576;  // NaN too
    if (r > 1048576.0f) return 1048576;
    return int(r);
}

// nrm's factor over 16 lanes in place: f = f != 0 ? 1 / sqrt(f) : FLT_MAX.
// SQRTPS / DIVPS round like the scalar SQRTSS / DIVSS (IEEE, correctly
// rounded), so this is the scalar formula; the compiler does not vectorize
// std::sqrt itself (errno).
inline void InverseSqrtOrMax(float* f) {
#if defined(__SSE2__)
    const __m128 one = _mm_set1_ps(1.0f), max = _mm_set1_ps(FLT_MAX), zero = _mm_setzero_ps();
    for (unsigned l = 0; l < 16; l += 4) {
        const __m128 v = _mm_loadu_ps(f + l);
        const __m128 isZero = _mm_cmpeq_ps(v, zero);
        const __m128 q = _mm_div_ps(one, _mm_sqrt_ps(v));
        _mm_storeu_ps(f + l, _mm_or_ps(_mm_and_ps(isZero, max), _mm_andnot_ps(isZero, q)));
    }
#else
    for (unsigned l = 0; l < 16; ++l) f[l] = f[l] != 0.0f ? 1.0f / std::sqrt(f[l]) : FLT_MAX;
#endif
}

// lit's specular power is clamped to +-127.9961 (the reference's MAXPOWER).
constexpr float kLitMaxPower = 127.9961f;

// The comparisons of ifc / breakc / setp (D3DSHADER_COMPARISON).
inline bool Compare(unsigned comparison, float a, float b) {
    switch (comparison) {
    case D3DSPC_GT: return a > b;
    case D3DSPC_EQ: return a == b;
    case D3DSPC_GE: return a >= b;
    case D3DSPC_LT: return a < b;
    case D3DSPC_NE: return a != b;
    case D3DSPC_LE: return a <= b;
    default: return false;
    }
}

// A source modifier applied to one component (D3DSPSM_*; DZ / DW and NOT
// are handled on whole registers by the caller).
inline float ApplySourceModifier(uint32_t modifier, float x) {
    switch (modifier) {
    case D3DSPSM_NEG: return -x;
    case D3DSPSM_BIAS: return x - 0.5f;
    case D3DSPSM_BIASNEG: return -(x - 0.5f);
    case D3DSPSM_SIGN: return 2.0f * (x - 0.5f);
    case D3DSPSM_SIGNNEG: return -2.0f * (x - 0.5f);
    case D3DSPSM_COMP: return 1.0f - x;
    case D3DSPSM_X2: return 2.0f * x;
    case D3DSPSM_X2NEG: return -2.0f * x;
    case D3DSPSM_ABS: return std::fabs(x);
    case D3DSPSM_ABSNEG: return -std::fabs(x);
    case D3DSPSM_NOT: return x != 0.0f ? 0.0f : 1.0f;
    default: return x;
    }
}

}  // namespace shader_math
}  // namespace soft9
