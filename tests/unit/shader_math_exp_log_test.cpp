// soft9's log2 / 2^x / pow (shader_math_exp_log.h) against the C++
// library's double std::log2 / std::exp2 / std::pow (a reference far more
// precise than a float), over many inputs: the error in float ulps, the
// special cases of the Microsoft reference pages (log: "-FLT_MAX" for 0;
// pow: abs(src0)^src1) and of std::pow (C Annex F) exactly, and the scalar,
// SSE2 and AVX2 forms bit for bit.
#include "core/shader/shader_math_exp_log.h"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace soft9 {
namespace {

namespace sm = shader_math;
namespace detail = shader_math::exp_log_detail;

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

uint32_t Bits(float f) {
    uint32_t u;
    std::memcpy(&u, &f, sizeof u);
    return u;
}
float FromBits(uint32_t u) {
    float f;
    std::memcpy(&f, &u, sizeof f);
    return f;
}

// The float ulp at the magnitude of `reference` (the spacing of the floats
// just below |reference|; 2^-149 among the denormals).
double UlpAt(double reference) {
    int e = 0;
    std::frexp(std::fabs(reference), &e);  // |reference| in [2^(e-1), 2^e)
    return std::ldexp(1.0, std::max(e - 1 - 23, -149));
}

// The error of a float result in ulps of the reference; 0 where both are
// the same infinity.
double UlpError(float result, double reference) {
    if (std::isinf(reference) && double(result) == reference) return 0.0;
    return std::fabs(double(result) - reference) / UlpAt(reference);
}

// Inputs over 16 lanes at a time: the three forms agree bit for bit.
struct Forms {
    void (*sse2)(const float*, float*);
    void (*avx2)(const float*, float*);
    float (*scalar)(float);
};

void ExpectFormsAgree(const Forms& f, const std::vector<float>& inputs, std::vector<float>* results) {
    results->resize(inputs.size());
    const bool avx2 = detail::Avx2Available();
    unsigned mismatches = 0;
    for (size_t i = 0; i + 16 <= inputs.size(); i += 16) {
        float a[16], b[16];
        f.sse2(&inputs[i], a);
        if (avx2) f.avx2(&inputs[i], b);
        for (unsigned l = 0; l < 16; ++l) {
            const float s = f.scalar(inputs[i + l]);
            (*results)[i + l] = s;
            if (Bits(a[l]) != Bits(s) || (avx2 && Bits(b[l]) != Bits(s))) {
                if (++mismatches < 5)
                    ADD_FAILURE() << "input " << inputs[i + l] << " (0x" << std::hex << Bits(inputs[i + l])
                                  << "): scalar 0x" << Bits(s) << " sse2 0x" << Bits(a[l]) << " avx2 0x"
                                  << Bits(b[l]);
            }
        }
    }
    EXPECT_EQ(mismatches, 0u);
}

// Every 65521st float bit pattern of both signs (65,537 of them), and a
// dense sweep of [lo, hi].
std::vector<float> SampleInputs(float lo, float hi, unsigned dense) {
    std::vector<float> v;
    for (uint64_t u = 0; u <= 0xFFFFFFFFull; u += 65521) v.push_back(FromBits(uint32_t(u)));
    for (unsigned i = 0; i < dense; ++i) v.push_back(lo + (hi - lo) * (float(i) / float(dense)));
    while (v.size() % 16) v.push_back(1.0f);
    return v;
}

TEST(ShaderMathExpLog, Log2IsWithinHalfAnUlpOfTheLibraryAndItsFormsAgree) {
    const std::vector<float> inputs = SampleInputs(0.0f, 4.0f, 1 << 20);
    std::vector<float> results;
    ExpectFormsAgree({detail::Log2LanesSse2, detail::Log2LanesAvx2, sm::Log2}, inputs, &results);
    double worst = 0.0;
    float worstInput = 0.0f;
    unsigned counted = 0;
    for (size_t i = 0; i < inputs.size(); ++i) {
        const float v = std::fabs(inputs[i]);
        if (!(v > 0.0f) || std::isinf(v)) continue;  // the special cases, below
        const double e = UlpError(results[i], std::log2(double(v)));
        ++counted;
        if (e > worst) worst = e, worstInput = inputs[i];
    }
    EXPECT_GT(counted, 1000000u);
    RecordProperty("max_ulps", std::to_string(worst));
    EXPECT_LT(worst, 0.501) << "at " << worstInput;
}

TEST(ShaderMathExpLog, Exp2IsWithinHalfAnUlpOfTheLibraryAndItsFormsAgree) {
    const std::vector<float> inputs = SampleInputs(-152.0f, 129.0f, 1 << 20);
    std::vector<float> results;
    ExpectFormsAgree({detail::Exp2LanesSse2, detail::Exp2LanesAvx2, sm::Exp2}, inputs, &results);
    double worst = 0.0;
    float worstInput = 0.0f;
    for (size_t i = 0; i < inputs.size(); ++i) {
        const float x = inputs[i];
        if (std::isnan(x)) continue;
        const double reference = std::exp2(double(x));
        if (reference > double(FLT_MAX)) {
            // Past the largest float (by more than the rounding's half ulp
            // here: x >= 128 exactly): +infinity.
            if (x >= 128.0f) {
                EXPECT_EQ(results[i], kInf) << x;
            }
            continue;
        }
        const double e = UlpError(results[i], reference);
        if (e > worst) worst = e, worstInput = x;
    }
    RecordProperty("max_ulps", std::to_string(worst));
    EXPECT_LT(worst, 0.501) << "at " << worstInput;
}

// pow over x of every magnitude the shaders meet (2^-40 .. 2^40) and y in
// [-8, 8], and x near 1 with large y; the three forms bit for bit.
TEST(ShaderMathExpLog, PowIsWithinHalfAnUlpOfTheLibraryAndItsFormsAgree) {
    std::vector<float> xs, ys;
    uint32_t state = 12345;
    const auto next = [&] { return state = state * 1664525u + 1013904223u; };
    for (unsigned i = 0; i < (1u << 20); ++i) {
        const float e = float(int(next() % 81u) - 40);
        xs.push_back(std::ldexp(1.0f + float(next() >> 8) * 0x1p-24f, int(e)) * ((i & 1) ? -1.0f : 1.0f));
        ys.push_back((float(next() >> 8) * 0x1p-24f - 0.5f) * 16.0f);
    }
    for (unsigned i = 0; i < (1u << 18); ++i) {
        xs.push_back(0.9f + float(next() >> 8) * 0x1p-24f * 0.2f);
        ys.push_back((float(next() >> 8) * 0x1p-24f - 0.5f) * 400.0f);
    }
    const bool avx2 = detail::Avx2Available();
    unsigned mismatches = 0;
    double worst = 0.0;
    float worstX = 0.0f, worstY = 0.0f;
    for (size_t i = 0; i + 16 <= xs.size(); i += 16) {
        float a[16], b[16];
        detail::PowLanesSse2(&xs[i], &ys[i], a);
        if (avx2) detail::PowLanesAvx2(&xs[i], &ys[i], b);
        for (unsigned l = 0; l < 16; ++l) {
            const float x = xs[i + l], y = ys[i + l];
            const float s = sm::Pow(x, y);
            if (Bits(a[l]) != Bits(s) || (avx2 && Bits(b[l]) != Bits(s))) ++mismatches;
            const double reference = std::pow(std::fabs(double(x)), double(y));
            if (reference > double(FLT_MAX) * (1.0 + 0x1p-23)) {
                EXPECT_EQ(s, kInf) << x << "^" << y;
                continue;
            }
            if (reference > double(FLT_MAX)) continue;  // the rounding boundary to infinity
            const double e = UlpError(s, reference);
            if (e > worst) worst = e, worstX = x, worstY = y;
        }
    }
    EXPECT_EQ(mismatches, 0u);
    RecordProperty("max_ulps", std::to_string(worst));
    EXPECT_LT(worst, 0.501) << "at " << worstX << "^" << worstY;
}

// log: "if (v != 0) log(v)/log(2) else -FLT_MAX" of v = abs(src) (the log
// - vs / log - ps reference pages).
TEST(ShaderMathExpLog, Log2SpecialCases) {
    EXPECT_EQ(sm::Log2(0.0f), -FLT_MAX);
    EXPECT_EQ(sm::Log2(-0.0f), -FLT_MAX);
    EXPECT_EQ(sm::Log2(kInf), kInf);
    EXPECT_EQ(sm::Log2(-kInf), kInf);
    EXPECT_TRUE(std::isnan(sm::Log2(kNaN)));
    EXPECT_EQ(sm::Log2(1.0f), 0.0f);
    EXPECT_EQ(sm::Log2(-8.0f), 3.0f);
    // Every power of two, denormals included, exactly.
    for (int k = -149; k <= 127; ++k) EXPECT_EQ(sm::Log2(std::ldexp(1.0f, k)), float(k)) << k;
    EXPECT_EQ(sm::Log2(FLT_MAX), 128.0f);  // 127.99999991 rounds to 128
}

TEST(ShaderMathExpLog, Exp2SpecialCases) {
    EXPECT_EQ(sm::Exp2(0.0f), 1.0f);
    EXPECT_EQ(sm::Exp2(-0.0f), 1.0f);
    EXPECT_EQ(sm::Exp2(kInf), kInf);
    EXPECT_EQ(Bits(sm::Exp2(-kInf)), Bits(0.0f));
    EXPECT_TRUE(std::isnan(sm::Exp2(kNaN)));
    for (int k = -149; k <= 127; ++k) EXPECT_EQ(sm::Exp2(float(k)), std::ldexp(1.0f, k)) << k;
    EXPECT_EQ(sm::Exp2(128.0f), kInf);
    EXPECT_EQ(sm::Exp2(1000.0f), kInf);
    EXPECT_EQ(sm::Exp2(FLT_MAX), kInf);
    // 2^-150 is the midpoint between 0 and the smallest denormal: to even, 0.
    EXPECT_EQ(Bits(sm::Exp2(-150.0f)), Bits(0.0f));
    EXPECT_EQ(sm::Exp2(-149.5f), std::ldexp(1.0f, -149));
    EXPECT_EQ(Bits(sm::Exp2(-1000.0f)), Bits(0.0f));
    EXPECT_EQ(Bits(sm::Exp2(-FLT_MAX)), Bits(0.0f));
}

// pow: "abs(src0)^src1" (the pow reference pages), the special cases as
// std::pow of |x| (C Annex F) defines them.
TEST(ShaderMathExpLog, PowSpecialCases) {
    EXPECT_EQ(sm::Pow(0.0f, 0.0f), 1.0f);
    EXPECT_EQ(sm::Pow(kNaN, 0.0f), 1.0f);
    EXPECT_EQ(sm::Pow(kInf, -0.0f), 1.0f);
    EXPECT_EQ(sm::Pow(1.0f, kNaN), 1.0f);
    EXPECT_EQ(sm::Pow(-1.0f, kInf), 1.0f);
    EXPECT_EQ(sm::Pow(1.0f, -kInf), 1.0f);
    EXPECT_EQ(Bits(sm::Pow(0.0f, 2.0f)), Bits(0.0f));
    EXPECT_EQ(Bits(sm::Pow(-0.0f, 3.0f)), Bits(0.0f));  // |x|: +0
    EXPECT_EQ(sm::Pow(0.0f, -1.0f), kInf);
    EXPECT_EQ(sm::Pow(-0.0f, -3.0f), kInf);
    EXPECT_EQ(sm::Pow(kInf, 2.0f), kInf);
    EXPECT_EQ(Bits(sm::Pow(-kInf, -2.0f)), Bits(0.0f));
    EXPECT_EQ(Bits(sm::Pow(0.5f, kInf)), Bits(0.0f));
    EXPECT_EQ(sm::Pow(2.0f, kInf), kInf);
    EXPECT_EQ(sm::Pow(0.5f, -kInf), kInf);
    EXPECT_EQ(Bits(sm::Pow(2.0f, -kInf)), Bits(0.0f));
    EXPECT_EQ(Bits(sm::Pow(kNaN, 1.0f)), 0x7FC00000u);
    EXPECT_EQ(Bits(sm::Pow(2.0f, kNaN)), 0x7FC00000u);
    EXPECT_EQ(Bits(sm::Pow(kNaN, kNaN)), 0x7FC00000u);
    EXPECT_EQ(sm::Pow(-2.0f, 3.0f), 8.0f);
    EXPECT_EQ(sm::Pow(2.0f, 10.0f), 1024.0f);
    EXPECT_EQ(sm::Pow(4.0f, 0.5f), 2.0f);
    EXPECT_EQ(sm::Pow(2.0f, -149.0f), std::ldexp(1.0f, -149));
    EXPECT_EQ(sm::Pow(2.0f, 128.0f), kInf);
    EXPECT_EQ(sm::Pow(10.0f, 40.0f), kInf);
    EXPECT_EQ(Bits(sm::Pow(10.0f, -50.0f)), Bits(0.0f));
    // x^1 is |x| for floats of every magnitude.
    for (uint32_t u = 0x00000001u; u < 0x7F800000u; u += 0x00012345u) {
        const float x = FromBits(u);
        EXPECT_EQ(sm::Pow(-x, 1.0f), x) << x;
    }
}

// The special cases through the 16-lane forms too (the JIT's and the
// interpreter's path), lanes mixed with ordinary values.
TEST(ShaderMathExpLog, LaneFormsKeepTheSpecialCases) {
    const float x[16] = {0.0f, -0.0f, kInf, -kInf, kNaN, 1.0f, -1.0f, 2.0f, 1e-45f, 3.0f, 0.5f, 1e30f, -7.0f, 0.0f, kNaN, 1.0f};
    const float y[16] = {0.0f, -1.0f, 2.0f, -2.0f, 0.0f, kNaN, kInf, 10.0f, 1.0f, 0.5f, kInf, 2.0f, 3.0f, 5.0f, 1.0f, -kInf};
    float p[16], lg[16], ex[16];
    sm::PowLanes(x, y, p);
    sm::Log2Lanes(x, lg);
    sm::Exp2Lanes(y, ex);
    for (unsigned l = 0; l < 16; ++l) {
        EXPECT_EQ(Bits(p[l]), Bits(sm::Pow(x[l], y[l]))) << l;
        EXPECT_EQ(Bits(lg[l]), Bits(sm::Log2(x[l]))) << l;
        EXPECT_EQ(Bits(ex[l]), Bits(sm::Exp2(y[l]))) << l;
    }
    EXPECT_EQ(p[0], 1.0f);
    EXPECT_EQ(p[1], kInf);
    EXPECT_EQ(p[7], 1024.0f);
    EXPECT_EQ(lg[0], -FLT_MAX);
    EXPECT_EQ(lg[7], 1.0f);
    EXPECT_EQ(ex[7], 1024.0f);
    // In place, as the thunks call them.
    float inPlace[16];
    std::memcpy(inPlace, x, sizeof inPlace);
    sm::PowLanes(inPlace, y, inPlace);
    EXPECT_EQ(std::memcmp(inPlace, p, sizeof p), 0);
}

}  // namespace
}  // namespace soft9
