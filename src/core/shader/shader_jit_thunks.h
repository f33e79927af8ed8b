// The C++ functions compiled routines call (shader_jit.h): sampling through
// core/texture/sample_quad.h as Interpreter::Sample does, and the maths the
// interpreter applies (shader_math.h; log / exp / pow through the 16-lane
// forms of shader_math_exp_log.h, as the interpreter calls them), so that
// both paths give the same bits. Each works on 16 lanes in memory the
// routine owns. extern "C": the runtime defines their addresses to the JIT
// under these names.
#pragma once

#include "core/shader/shader_jit.h"

extern "C" {

// mode: LodInput (Implicit, Bias, Explicit); coords [3][16] (u, v, w);
// extra [16] (bias / lod) or null; out [4][16]. Quads with no lane in
// args->exec are not sampled and read (0, 0, 0, 1), as in the interpreter.
void soft9_jit_sample(const soft9::ShaderJitArgs* args, uint32_t stage, uint32_t mode, const float* coords,
                      const float* extra, float* out);
// c[index + offsets[lane]] (a0 relative) per lane as Interpreter::LoadInto
// reads it: out [4][16], unswizzled; outside the constant file (0, 0, 0, 0).
void soft9_jit_constant_relative(const soft9::ShaderJitArgs* args, uint32_t index, const int32_t* offsets,
                                 float* out);
void soft9_jit_log2(float* v);                  // in place: shader_math::Log2Lanes
void soft9_jit_exp2(float* v);                  // in place: shader_math::Exp2Lanes
void soft9_jit_pow(float* x, const float* y);   // x = shader_math::PowLanes(x, y)
void soft9_jit_lit_pow(float* y, const float* power);  // y = PowLanes(y, power) (used where y > 0)
void soft9_jit_sincos(const float* x, float* cosine, float* sine);  // std::cos, std::sin

}  // extern "C"

namespace soft9 {
namespace shader_jit {

struct Thunk {
    const char* name;
    void* address;
};
// Every thunk, for the runtime to define.
const Thunk* Thunks(unsigned* count);

}  // namespace shader_jit
}  // namespace soft9
