// log, exp and pow of the shader instructions (log / logp, exp / expp, pow,
// lit's specular power) as soft9's own functions: a fixed sequence of IEEE
// float / double operations and no libm call, so that the result does not
// depend on the machine's libm, and so that the scalar form, the 16-lane
// SSE2 form and the 16-lane AVX2 form (picked at run time) give the same
// bits. The interpreter and the JIT's thunks both call the 16-lane forms.
//
// Precision: the reference pages ask for "full precision" (pow: "not lower
// than 15 bits", vs exp: 21 bits); these evaluate log2 / 2^x in double with
// a range reduction and polynomials (relative error about 3e-16) and round
// once to float, so a result is the correctly rounded float but for inputs
// within about 2^-28 ulp of a rounding midpoint (max error 0.5 ulp + that).
//
// Definitions (the formulas of shader_math.h):
//   Log2(x)   = log2(|x|); |x| == 0 gives -FLT_MAX (the log reference page),
//               +inf gives +inf, NaN gives NaN.
//   Exp2(x)   = 2^x; results past FLT_MAX give +inf, below half the smallest
//               denormal 0 (denormal results are rounded, not flushed);
//               -inf gives 0, NaN gives NaN.
//   Pow(x, y) = |x|^y as std::pow(|x|, y) defines the special cases: y == 0
//               or |x| == 1 gives 1 (0^0 and NaN^0 too); |x| == 0 gives +0
//               for y > 0, +inf for y < 0; otherwise NaN in x or y gives
//               the quiet NaN 0x7FC00000 (one NaN, whichever input held one:
//               the operand order of a NaN pair is not fixed in C++).
#pragma once

namespace soft9 {
namespace shader_math {

float Log2(float x);
float Exp2(float x);
float Pow(float x, float y);

// The same over 16 lanes: out[l] = f(x[l]) (f(x[l], y[l])). out may be x
// (or y): each block of lanes is read before it is written.
void Log2Lanes(const float* x, float* out);
void Exp2Lanes(const float* x, float* out);
void PowLanes(const float* x, const float* y, float* out);

namespace exp_log_detail {
// Each implementation on its own, for the tests that compare them. The
// SSE2 ones are the scalar loop where SSE2 is not built in; the AVX2 ones
// run only where Avx2Available().
bool Avx2Available();
void Log2LanesSse2(const float* x, float* out);
void Exp2LanesSse2(const float* x, float* out);
void PowLanesSse2(const float* x, const float* y, float* out);
void Log2LanesAvx2(const float* x, float* out);
void Exp2LanesAvx2(const float* x, float* out);
void PowLanesAvx2(const float* x, const float* y, float* out);
}  // namespace exp_log_detail

}  // namespace shader_math
}  // namespace soft9
