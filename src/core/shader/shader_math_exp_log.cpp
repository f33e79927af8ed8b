// log2 / 2^x / pow of shader_math_exp_log.h, three times over: the scalar
// form (the definition), SSE2 over 4 lanes at a time and AVX2 over 8. The
// vector forms are the scalar one operation for operation (the same IEEE
// operations on the same operands, in the same order; selects where the
// scalar form has a ternary), so they give its bits. No FMA anywhere: the
// scalar form rounds every product and sum, and so must the others (the
// AVX2 functions are built for "avx2" only, which does not take in FMA).
//
// log2(v), v = |x| > 0 finite, in double:
//   v = m 2^e with m in [sqrt(1/2), sqrt(2)) (denormals scaled by 2^24
//   first), from the float's bits: e = (bits - bits(sqrt(1/2))) >> 23
//   (arithmetic), m's bits = bits - (e << 23);
//   t = (m - 1) / (m + 1), log2(m) = t Q(t^2), Q(z) = (2 / ln 2)
//   atanh(sqrt(z)) / sqrt(z) on [0, 0.0294373] by a degree-6 polynomial
//   (Chebyshev fit, relative error 2.1e-16);
//   log2(v) = e + t Q(t^2).
// 2^d in double, d clamped to [-160, 130] (beyond, the float result is 0
// or +inf anyway; NaN passes the clamp):
//   k = d rounded to the nearest (d + 1.5 2^52 - 1.5 2^52), f = d - k in
//   [-1/2, 1/2] (exact); 2^f by a degree-10 polynomial (Chebyshev fit,
//   relative error 3.2e-16); 2^k from k's bits, which the low bits of
//   d + 1.5 2^52 hold: ((bits + 1023) << 52); the product rounded to float
//   once (IEEE rounding, denormal results included).
// pow: 2^(y log2(|x|)) with both in double (y log2 |x| has no float
// rounding of the logarithm in it), and the special cases of the header.
#include "core/shader/shader_math_exp_log.h"

// No contraction of a product and a sum into an FMA, whatever the build's
// target flags (-mfma, -march=native): the forms must round each step, as
// the scalar definition does.
#if defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#elif defined(__GNUC__)
#pragma GCC optimize("fp-contract=off")
#endif

#include <cfloat>
#include <cstdint>
#include <cstring>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#include <immintrin.h>
#define SOFT9_EXP_LOG_AVX2 1
#else
#define SOFT9_EXP_LOG_AVX2 0
#endif

// The polynomials' steps unrolled and the 4 / 8-lane helpers inlined: the
// same operations, without a loop counter or a call in between.
#if defined(__GNUC__)
#define SOFT9_UNROLL _Pragma("GCC unroll 16")
#define SOFT9_INLINE inline __attribute__((always_inline))
#else
#define SOFT9_UNROLL
#define SOFT9_INLINE inline
#endif

namespace soft9 {
namespace shader_math {
namespace {

constexpr unsigned kLanes = 16;
constexpr float kInfinity = std::numeric_limits<float>::infinity();
constexpr uint32_t kQuietNaNBits = 0x7FC00000u;
constexpr uint32_t kAbsMask = 0x7FFFFFFFu;
constexpr uint32_t kSmallestNormalBits = 0x00800000u;  // FLT_MIN
constexpr uint32_t kSqrtHalfBits = 0x3F3504F3u;        // sqrt(1/2) as a float
constexpr float kDenormalScale = 0x1p24f;
constexpr int32_t kDenormalExponent = 24;

// Q(z) = (2 / ln 2) atanh(sqrt(z)) / sqrt(z), coefficients of z^0 .. z^6.
constexpr double kLog2Poly[7] = {
    0x1.71547652b82ffp+1, 0x1.ec709dc39ca40p-1, 0x1.2776c516a083cp-1, 0x1.a61756810b0f8p-2,
    0x1.484fa9965bc9cp-2, 0x1.0bb80a92c80ccp-2, 0x1.f17dfd13ae0efp-3,
};
// 2^f on [-1/2, 1/2], coefficients of f^0 .. f^10.
constexpr double kExp2Poly[11] = {
    0x1.0000000000000p+0,  0x1.62e42fefa3a19p-1, 0x1.ebfbdff82c598p-3, 0x1.c6b08d703ce49p-5,
    0x1.3b2ab6fba1ddap-7,  0x1.5d87fe9d7a584p-10, 0x1.430913096fd9fp-13, 0x1.ffcb54062e698p-17,
    0x1.62bfd47773353p-20, 0x1.b675bca4eeebbp-24, 0x1.e6063f7217bc6p-28,
};
constexpr double kRoundMagic = 0x1.8p52;
constexpr double kExp2High = 130.0;
constexpr double kExp2Low = -160.0;
constexpr uint64_t kDoubleBias = 1023;

uint32_t BitsOf(float f) {
    uint32_t u;
    std::memcpy(&u, &f, sizeof u);
    return u;
}
float FloatOf(uint32_t u) {
    float f;
    std::memcpy(&f, &u, sizeof f);
    return f;
}
uint64_t BitsOf(double d) {
    uint64_t u;
    std::memcpy(&u, &d, sizeof u);
    return u;
}
double DoubleOf(uint64_t u) {
    double d;
    std::memcpy(&d, &u, sizeof d);
    return d;
}

// ---- The scalar form --------------------------------------------------

// log2(v) in double for v = |x|: 0 gives -inf, +inf +inf, NaN NaN.
double Log2Double(float v) {
    const bool denormal = BitsOf(v) < kSmallestNormalBits;
    const float scaled = denormal ? v * kDenormalScale : v;
    const uint32_t bits = BitsOf(scaled);
    const int32_t e = int32_t(bits - kSqrtHalfBits) >> 23;
    const float m = FloatOf(bits - (uint32_t(e) << 23));
    const double md = m;
    const double t = (md - 1.0) / (md + 1.0);
    const double z = t * t;
    double q = kLog2Poly[6];
    SOFT9_UNROLL
    for (int i = 5; i >= 0; --i) q = q * z + kLog2Poly[i];
    const double r = double(e - (denormal ? kDenormalExponent : 0)) + t * q;
    const bool finite = v > 0.0f && v < kInfinity;
    return finite ? r : double(v == 0.0f ? -kInfinity : v);
}

// 2^d rounded to float.
float Exp2Float(double d) {
    d = kExp2High < d ? kExp2High : d;
    d = kExp2Low > d ? kExp2Low : d;
    const double s = d + kRoundMagic;
    const double k = s - kRoundMagic;
    const double f = d - k;
    double p = kExp2Poly[10];
    SOFT9_UNROLL
    for (int i = 9; i >= 0; --i) p = p * f + kExp2Poly[i];
    const double scale = DoubleOf((BitsOf(s) + kDoubleBias) << 52);
    return float(p * scale);
}

}  // namespace

float Log2(float x) {
    const float v = FloatOf(BitsOf(x) & kAbsMask);
    const float r = float(Log2Double(v));
    return v == 0.0f ? -FLT_MAX : r;
}

float Exp2(float x) { return Exp2Float(double(x)); }

float Pow(float x, float y) {
    const float v = FloatOf(BitsOf(x) & kAbsMask);
    const float r = Exp2Float(double(y) * Log2Double(v));
    const float n = (v != v || y != y) ? FloatOf(kQuietNaNBits) : r;
    return (y == 0.0f || v == 1.0f) ? 1.0f : n;
}

namespace exp_log_detail {

// ---- SSE2: 4 lanes at a time -------------------------------------------
#if defined(__SSE2__)
namespace {

struct Doubles2 {
    __m128d lo, hi;  // lanes 0-1, 2-3
};

SOFT9_INLINE __m128 Select(__m128 mask, __m128 a, __m128 b) { return _mm_or_ps(_mm_and_ps(mask, a), _mm_andnot_ps(mask, b)); }
SOFT9_INLINE __m128d Select(__m128d mask, __m128d a, __m128d b) {
    return _mm_or_pd(_mm_and_pd(mask, a), _mm_andnot_pd(mask, b));
}

// e + t Q(t^2) of Log2Double.
SOFT9_INLINE __m128d Log2Reduced(__m128d md, __m128d ed) {
    const __m128d one = _mm_set1_pd(1.0);
    const __m128d t = _mm_div_pd(_mm_sub_pd(md, one), _mm_add_pd(md, one));
    const __m128d z = _mm_mul_pd(t, t);
    __m128d q = _mm_set1_pd(kLog2Poly[6]);
    SOFT9_UNROLL
    for (int i = 5; i >= 0; --i) q = _mm_add_pd(_mm_mul_pd(q, z), _mm_set1_pd(kLog2Poly[i]));
    return _mm_add_pd(ed, _mm_mul_pd(t, q));
}

SOFT9_INLINE Doubles2 Log2Double4(__m128 v) {
    const __m128 zero = _mm_setzero_ps(), infinity = _mm_set1_ps(kInfinity);
    const __m128i denormal = _mm_cmplt_epi32(_mm_castps_si128(v), _mm_set1_epi32(int32_t(kSmallestNormalBits)));
    const __m128 scaled = Select(_mm_castsi128_ps(denormal), _mm_mul_ps(v, _mm_set1_ps(kDenormalScale)), v);
    const __m128i bits = _mm_castps_si128(scaled);
    const __m128i e = _mm_srai_epi32(_mm_sub_epi32(bits, _mm_set1_epi32(int32_t(kSqrtHalfBits))), 23);
    const __m128 m = _mm_castsi128_ps(_mm_sub_epi32(bits, _mm_slli_epi32(e, 23)));
    const __m128i exponent = _mm_sub_epi32(e, _mm_and_si128(denormal, _mm_set1_epi32(kDenormalExponent)));
    const __m128 finite = _mm_and_ps(_mm_cmpgt_ps(v, zero), _mm_cmplt_ps(v, infinity));
    const __m128 special = Select(_mm_cmpeq_ps(v, zero), _mm_set1_ps(-kInfinity), v);
    Doubles2 r;
    r.lo = Select(_mm_castps_pd(_mm_unpacklo_ps(finite, finite)),
                  Log2Reduced(_mm_cvtps_pd(m), _mm_cvtepi32_pd(exponent)), _mm_cvtps_pd(special));
    r.hi = Select(_mm_castps_pd(_mm_unpackhi_ps(finite, finite)),
                  Log2Reduced(_mm_cvtps_pd(_mm_movehl_ps(m, m)), _mm_cvtepi32_pd(_mm_shuffle_epi32(exponent, 0xEE))),
                  _mm_cvtps_pd(_mm_movehl_ps(special, special)));
    return r;
}

SOFT9_INLINE __m128 Exp2Float2(__m128d d) {
    d = _mm_min_pd(_mm_set1_pd(kExp2High), d);  // kExp2High < d ? kExp2High : d
    d = _mm_max_pd(_mm_set1_pd(kExp2Low), d);   // kExp2Low > d ? kExp2Low : d
    const __m128d magic = _mm_set1_pd(kRoundMagic);
    const __m128d s = _mm_add_pd(d, magic);
    const __m128d f = _mm_sub_pd(d, _mm_sub_pd(s, magic));
    __m128d p = _mm_set1_pd(kExp2Poly[10]);
    SOFT9_UNROLL
    for (int i = 9; i >= 0; --i) p = _mm_add_pd(_mm_mul_pd(p, f), _mm_set1_pd(kExp2Poly[i]));
    const __m128i scale =
        _mm_slli_epi64(_mm_add_epi64(_mm_castpd_si128(s), _mm_set1_epi64x(int64_t(kDoubleBias))), 52);
    return _mm_cvtpd_ps(_mm_mul_pd(p, _mm_castsi128_pd(scale)));
}

SOFT9_INLINE __m128 Exp2Float4(const Doubles2& d) { return _mm_movelh_ps(Exp2Float2(d.lo), Exp2Float2(d.hi)); }

SOFT9_INLINE __m128 Abs(__m128 x) { return _mm_and_ps(x, _mm_castsi128_ps(_mm_set1_epi32(int32_t(kAbsMask)))); }

}  // namespace

void Log2LanesSse2(const float* x, float* out) {
    for (unsigned l = 0; l < kLanes; l += 4) {
        const __m128 v = Abs(_mm_loadu_ps(x + l));
        const Doubles2 d = Log2Double4(v);
        const __m128 r = _mm_movelh_ps(_mm_cvtpd_ps(d.lo), _mm_cvtpd_ps(d.hi));
        _mm_storeu_ps(out + l, Select(_mm_cmpeq_ps(v, _mm_setzero_ps()), _mm_set1_ps(-FLT_MAX), r));
    }
}

void Exp2LanesSse2(const float* x, float* out) {
    for (unsigned l = 0; l < kLanes; l += 4) {
        const __m128 v = _mm_loadu_ps(x + l);
        _mm_storeu_ps(out + l, Exp2Float4({_mm_cvtps_pd(v), _mm_cvtps_pd(_mm_movehl_ps(v, v))}));
    }
}

void PowLanesSse2(const float* x, const float* y, float* out) {
    for (unsigned l = 0; l < kLanes; l += 4) {
        const __m128 v = Abs(_mm_loadu_ps(x + l));
        const __m128 w = _mm_loadu_ps(y + l);
        const Doubles2 lg = Log2Double4(v);
        const __m128 r = Exp2Float4({_mm_mul_pd(_mm_cvtps_pd(w), lg.lo), _mm_mul_pd(_mm_cvtps_pd(_mm_movehl_ps(w, w)), lg.hi)});
        const __m128 n = Select(_mm_cmpunord_ps(v, w), _mm_castsi128_ps(_mm_set1_epi32(int32_t(kQuietNaNBits))), r);
        const __m128 one = _mm_or_ps(_mm_cmpeq_ps(w, _mm_setzero_ps()), _mm_cmpeq_ps(v, _mm_set1_ps(1.0f)));
        _mm_storeu_ps(out + l, Select(one, _mm_set1_ps(1.0f), n));
    }
}
#else
void Log2LanesSse2(const float* x, float* out) {
    for (unsigned l = 0; l < kLanes; ++l) out[l] = Log2(x[l]);
}
void Exp2LanesSse2(const float* x, float* out) {
    for (unsigned l = 0; l < kLanes; ++l) out[l] = Exp2(x[l]);
}
void PowLanesSse2(const float* x, const float* y, float* out) {
    for (unsigned l = 0; l < kLanes; ++l) out[l] = Pow(x[l], y[l]);
}
#endif

// ---- AVX2: 8 lanes at a time -------------------------------------------
#if SOFT9_EXP_LOG_AVX2
#define SOFT9_AVX2 __attribute__((target("avx2")))
#define SOFT9_AVX2_INLINE inline __attribute__((always_inline, target("avx2")))
namespace {

struct Doubles4x2 {
    __m256d lo, hi;  // lanes 0-3, 4-7
};

SOFT9_AVX2_INLINE __m256d WidenMask(__m128 mask) {  // each 32-bit mask to 64 bits
    return _mm256_castsi256_pd(_mm256_cvtepi32_epi64(_mm_castps_si128(mask)));
}

SOFT9_AVX2_INLINE __m256d Log2Reduced(__m256d md, __m256d ed) {
    const __m256d one = _mm256_set1_pd(1.0);
    const __m256d t = _mm256_div_pd(_mm256_sub_pd(md, one), _mm256_add_pd(md, one));
    const __m256d z = _mm256_mul_pd(t, t);
    __m256d q = _mm256_set1_pd(kLog2Poly[6]);
    SOFT9_UNROLL
    for (int i = 5; i >= 0; --i) q = _mm256_add_pd(_mm256_mul_pd(q, z), _mm256_set1_pd(kLog2Poly[i]));
    return _mm256_add_pd(ed, _mm256_mul_pd(t, q));
}

SOFT9_AVX2_INLINE Doubles4x2 Log2Double8(__m256 v) {
    const __m256 zero = _mm256_setzero_ps();
    const __m256i denormal =
        _mm256_cmpgt_epi32(_mm256_set1_epi32(int32_t(kSmallestNormalBits)), _mm256_castps_si256(v));
    const __m256 scaled =
        _mm256_blendv_ps(v, _mm256_mul_ps(v, _mm256_set1_ps(kDenormalScale)), _mm256_castsi256_ps(denormal));
    const __m256i bits = _mm256_castps_si256(scaled);
    const __m256i e = _mm256_srai_epi32(_mm256_sub_epi32(bits, _mm256_set1_epi32(int32_t(kSqrtHalfBits))), 23);
    const __m256 m = _mm256_castsi256_ps(_mm256_sub_epi32(bits, _mm256_slli_epi32(e, 23)));
    const __m256i exponent = _mm256_sub_epi32(e, _mm256_and_si256(denormal, _mm256_set1_epi32(kDenormalExponent)));
    const __m256 finite = _mm256_and_ps(_mm256_cmp_ps(v, zero, _CMP_GT_OQ),
                                        _mm256_cmp_ps(v, _mm256_set1_ps(kInfinity), _CMP_LT_OQ));
    const __m256 special = _mm256_blendv_ps(v, _mm256_set1_ps(-kInfinity), _mm256_cmp_ps(v, zero, _CMP_EQ_OQ));
    Doubles4x2 r;
    r.lo = _mm256_blendv_pd(_mm256_cvtps_pd(_mm256_castps256_ps128(special)),
                            Log2Reduced(_mm256_cvtps_pd(_mm256_castps256_ps128(m)),
                                        _mm256_cvtepi32_pd(_mm256_castsi256_si128(exponent))),
                            WidenMask(_mm256_castps256_ps128(finite)));
    r.hi = _mm256_blendv_pd(_mm256_cvtps_pd(_mm256_extractf128_ps(special, 1)),
                            Log2Reduced(_mm256_cvtps_pd(_mm256_extractf128_ps(m, 1)),
                                        _mm256_cvtepi32_pd(_mm256_extracti128_si256(exponent, 1))),
                            WidenMask(_mm256_extractf128_ps(finite, 1)));
    return r;
}

SOFT9_AVX2_INLINE __m128 Exp2Float4(__m256d d) {
    d = _mm256_min_pd(_mm256_set1_pd(kExp2High), d);
    d = _mm256_max_pd(_mm256_set1_pd(kExp2Low), d);
    const __m256d magic = _mm256_set1_pd(kRoundMagic);
    const __m256d s = _mm256_add_pd(d, magic);
    const __m256d f = _mm256_sub_pd(d, _mm256_sub_pd(s, magic));
    __m256d p = _mm256_set1_pd(kExp2Poly[10]);
    SOFT9_UNROLL
    for (int i = 9; i >= 0; --i) p = _mm256_add_pd(_mm256_mul_pd(p, f), _mm256_set1_pd(kExp2Poly[i]));
    const __m256i scale =
        _mm256_slli_epi64(_mm256_add_epi64(_mm256_castpd_si256(s), _mm256_set1_epi64x(int64_t(kDoubleBias))), 52);
    return _mm256_cvtpd_ps(_mm256_mul_pd(p, _mm256_castsi256_pd(scale)));
}

SOFT9_AVX2_INLINE __m256 Exp2Float8(const Doubles4x2& d) {
    return _mm256_insertf128_ps(_mm256_castps128_ps256(Exp2Float4(d.lo)), Exp2Float4(d.hi), 1);
}

SOFT9_AVX2_INLINE __m256 Abs(__m256 x) { return _mm256_and_ps(x, _mm256_castsi256_ps(_mm256_set1_epi32(int32_t(kAbsMask)))); }

SOFT9_AVX2_INLINE Doubles4x2 Widen(__m256 v) {
    return {_mm256_cvtps_pd(_mm256_castps256_ps128(v)), _mm256_cvtps_pd(_mm256_extractf128_ps(v, 1))};
}

}  // namespace

bool Avx2Available() {
    static const bool available = [] {
        __builtin_cpu_init();  // in case this runs before libgcc's constructor did
        return __builtin_cpu_supports("avx2") != 0;
    }();
    return available;
}

SOFT9_AVX2 void Log2LanesAvx2(const float* x, float* out) {
    for (unsigned l = 0; l < kLanes; l += 8) {
        const __m256 v = Abs(_mm256_loadu_ps(x + l));
        const Doubles4x2 d = Log2Double8(v);
        const __m256 r = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm256_cvtpd_ps(d.lo)), _mm256_cvtpd_ps(d.hi), 1);
        const __m256 zero = _mm256_cmp_ps(v, _mm256_setzero_ps(), _CMP_EQ_OQ);
        _mm256_storeu_ps(out + l, _mm256_blendv_ps(r, _mm256_set1_ps(-FLT_MAX), zero));
    }
}

SOFT9_AVX2 void Exp2LanesAvx2(const float* x, float* out) {
    for (unsigned l = 0; l < kLanes; l += 8) _mm256_storeu_ps(out + l, Exp2Float8(Widen(_mm256_loadu_ps(x + l))));
}

SOFT9_AVX2 void PowLanesAvx2(const float* x, const float* y, float* out) {
    for (unsigned l = 0; l < kLanes; l += 8) {
        const __m256 v = Abs(_mm256_loadu_ps(x + l));
        const __m256 w = _mm256_loadu_ps(y + l);
        const Doubles4x2 lg = Log2Double8(v);
        const Doubles4x2 wd = Widen(w);
        const __m256 r = Exp2Float8({_mm256_mul_pd(wd.lo, lg.lo), _mm256_mul_pd(wd.hi, lg.hi)});
        const __m256 n = _mm256_blendv_ps(r, _mm256_castsi256_ps(_mm256_set1_epi32(int32_t(kQuietNaNBits))),
                                          _mm256_cmp_ps(v, w, _CMP_UNORD_Q));
        const __m256 one = _mm256_or_ps(_mm256_cmp_ps(w, _mm256_setzero_ps(), _CMP_EQ_OQ),
                                        _mm256_cmp_ps(v, _mm256_set1_ps(1.0f), _CMP_EQ_OQ));
        _mm256_storeu_ps(out + l, _mm256_blendv_ps(n, _mm256_set1_ps(1.0f), one));
    }
}
#undef SOFT9_AVX2
#undef SOFT9_AVX2_INLINE
#else
bool Avx2Available() { return false; }
void Log2LanesAvx2(const float* x, float* out) { Log2LanesSse2(x, out); }
void Exp2LanesAvx2(const float* x, float* out) { Exp2LanesSse2(x, out); }
void PowLanesAvx2(const float* x, const float* y, float* out) { PowLanesSse2(x, y, out); }
#endif

}  // namespace exp_log_detail

void Log2Lanes(const float* x, float* out) {
    if (exp_log_detail::Avx2Available()) exp_log_detail::Log2LanesAvx2(x, out);
    else exp_log_detail::Log2LanesSse2(x, out);
}

void Exp2Lanes(const float* x, float* out) {
    if (exp_log_detail::Avx2Available()) exp_log_detail::Exp2LanesAvx2(x, out);
    else exp_log_detail::Exp2LanesSse2(x, out);
}

void PowLanes(const float* x, const float* y, float* out) {
    if (exp_log_detail::Avx2Available()) exp_log_detail::PowLanesAvx2(x, y, out);
    else exp_log_detail::PowLanesSse2(x, y, out);
}

}  // namespace shader_math
}  // namespace soft9
