// The thunks compiled routines call (shader_jit_thunks.h). Each is the
// interpreter's own code over the 16 lanes: SampleShaderLanes for the
// texture reads, shader_math for the maths (the 16-lane forms of
// shader_math_exp_log.h for log / exp / pow).
#include "core/shader/shader_jit_thunks.h"

#include "core/shader/shader_math.h"
#include "core/shader/shader_sample_lanes.h"

#include <cmath>

extern "C" {

void soft9_jit_sample(const soft9::ShaderJitArgs* args, uint32_t stage, uint32_t mode, const float* coords,
                      const float* extra, float* out) {
    using namespace soft9;
    const SamplerSetup* setup = args->samplers && stage < args->samplerCount ? args->samplers[stage] : nullptr;
    SampleShaderLanes(setup, args->exec, coords, LodInput(mode), extra, out);
}

void soft9_jit_constant_relative(const soft9::ShaderJitArgs* args, uint32_t index, const int32_t* offsets,
                                 float* out) {
    using namespace soft9;
    const ShaderProgramData& p = *args->program;
    const ShaderConstants& k = *args->constantFile;
    for (unsigned l = 0; l < kShaderLanes; ++l) {
        const long n = long(index) + offsets[l];
        float v[4] = {0, 0, 0, 0};
        // Interpreter::ConstantValue: def'd, else the device's file, else 0;
        // ps_1_x clamps (never here: the JIT does not take ps_1_x).
        if (n >= 0 && n < long(kMaxFloatConstants)) {
            if (size_t(n) < p.floatDefSlot.size() && p.floatDefSlot[size_t(n)] >= 0) {
                const auto& d = p.defFloatValue[size_t(p.floatDefSlot[size_t(n)])];
                for (unsigned c = 0; c < 4; ++c) v[c] = d[c];
            } else if (k.f && unsigned(n) < k.fCount) {
                for (unsigned c = 0; c < 4; ++c) v[c] = k.f[n][c];
            }
        }
        for (unsigned c = 0; c < 4; ++c) out[c * kShaderLanes + l] = v[c];
    }
}

void soft9_jit_log2(float* v) { soft9::shader_math::Log2Lanes(v, v); }

void soft9_jit_exp2(float* v) { soft9::shader_math::Exp2Lanes(v, v); }

void soft9_jit_pow(float* x, const float* y) { soft9::shader_math::PowLanes(x, y, x); }

// |y|^power, as the interpreter's lit (the routine keeps it where y > 0).
void soft9_jit_lit_pow(float* y, const float* power) { soft9::shader_math::PowLanes(y, power, y); }

void soft9_jit_sincos(const float* x, float* cosine, float* sine) {
    for (unsigned l = 0; l < soft9::kShaderLanes; ++l) {
        cosine[l] = std::cos(x[l]);
        sine[l] = std::sin(x[l]);
    }
}

}  // extern "C"

namespace soft9 {
namespace shader_jit {

const Thunk* Thunks(unsigned* count) {
    static const Thunk thunks[] = {
        {"soft9_jit_sample", reinterpret_cast<void*>(&soft9_jit_sample)},
        {"soft9_jit_constant_relative", reinterpret_cast<void*>(&soft9_jit_constant_relative)},
        {"soft9_jit_log2", reinterpret_cast<void*>(&soft9_jit_log2)},
        {"soft9_jit_exp2", reinterpret_cast<void*>(&soft9_jit_exp2)},
        {"soft9_jit_pow", reinterpret_cast<void*>(&soft9_jit_pow)},
        {"soft9_jit_lit_pow", reinterpret_cast<void*>(&soft9_jit_lit_pow)},
        {"soft9_jit_sincos", reinterpret_cast<void*>(&soft9_jit_sincos)},
    };
    *count = sizeof thunks / sizeof thunks[0];
    return thunks;
}

}  // namespace shader_jit
}  // namespace soft9
