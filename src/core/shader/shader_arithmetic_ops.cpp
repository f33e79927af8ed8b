// The arithmetic instructions of vs_1_1-3_0 and ps_1_1-3_0 over 16 lanes,
// with the formulas of the Microsoft "asm shader reference" pages
// (shader_math.h for the scalar ones).
#include "core/shader/shader_interpreter.h"

#include <algorithm>
#include <cmath>

namespace soft9 {
namespace shader_engine {

bool Interpreter::Arithmetic(const IrOp& op, const Sources& s, LaneVec4& r, unsigned* mask) {
    constexpr unsigned N = kShaderLanes;
    *mask = 0xF;
    // Components the destination does not write are not computed: Write
    // copies only op.dst.mask's components of r.
    const unsigned written = op.dst.mask;
    const auto perComponent = [&](auto f) {
        for (unsigned c = 0; c < 4; ++c) {
            if ((written >> c) & 1) EachLane(r.c[c], [&](unsigned l) { return f(c, l); });
        }
    };
    const auto scalar = [&](auto f) {
        float v[N];
        const float* x = Scalar(s[0]);
        for (unsigned l = 0; l < N; ++l) v[l] = f(x[l]);
        Replicate(r, v);
    };
    // The 16-lane forms of shader_math_exp_log.h (the JIT's thunks call the
    // same functions).
    const auto lanes = [&](auto f) {
        float v[N];
        f(Scalar(s[0]), v);
        Replicate(r, v);
    };
    switch (op.opcode) {
    case D3DSIO_MOV: case D3DSIO_MOVA:
        r = s[0];
        return true;
    case D3DSIO_ADD: perComponent([&](unsigned c, unsigned l) { return s[0].c[c][l] + s[1].c[c][l]; }); return true;
    case D3DSIO_SUB: perComponent([&](unsigned c, unsigned l) { return s[0].c[c][l] - s[1].c[c][l]; }); return true;
    case D3DSIO_MUL: perComponent([&](unsigned c, unsigned l) { return s[0].c[c][l] * s[1].c[c][l]; }); return true;
    case D3DSIO_MAD:
        perComponent([&](unsigned c, unsigned l) { return s[0].c[c][l] * s[1].c[c][l] + s[2].c[c][l]; });
        return true;
    case D3DSIO_LRP:  // src0 * (src1 - src2) + src2
        perComponent([&](unsigned c, unsigned l) { return s[0].c[c][l] * (s[1].c[c][l] - s[2].c[c][l]) + s[2].c[c][l]; });
        return true;
    case D3DSIO_MIN:
        perComponent([&](unsigned c, unsigned l) { return s[0].c[c][l] < s[1].c[c][l] ? s[0].c[c][l] : s[1].c[c][l]; });
        return true;
    case D3DSIO_MAX:
        perComponent([&](unsigned c, unsigned l) { return s[0].c[c][l] >= s[1].c[c][l] ? s[0].c[c][l] : s[1].c[c][l]; });
        return true;
    case D3DSIO_SLT:
        perComponent([&](unsigned c, unsigned l) { return s[0].c[c][l] < s[1].c[c][l] ? 1.0f : 0.0f; });
        return true;
    case D3DSIO_SGE:
        perComponent([&](unsigned c, unsigned l) { return s[0].c[c][l] >= s[1].c[c][l] ? 1.0f : 0.0f; });
        return true;
    case D3DSIO_SGN: perComponent([&](unsigned c, unsigned l) { return sm::Sign(s[0].c[c][l]); }); return true;
    case D3DSIO_ABS: perComponent([&](unsigned c, unsigned l) { return std::fabs(s[0].c[c][l]); }); return true;
    case D3DSIO_FRC: perComponent([&](unsigned c, unsigned l) { return sm::Frac(s[0].c[c][l]); }); return true;
    case D3DSIO_CMP:
        perComponent([&](unsigned c, unsigned l) { return s[0].c[c][l] >= 0.0f ? s[1].c[c][l] : s[2].c[c][l]; });
        return true;
    case D3DSIO_CND:
        perComponent([&](unsigned c, unsigned l) { return s[0].c[c][l] > 0.5f ? s[1].c[c][l] : s[2].c[c][l]; });
        return true;
    case D3DSIO_SETP:
        perComponent([&](unsigned c, unsigned l) {
            return sm::Compare(op.controls, s[0].c[c][l], s[1].c[c][l]) ? 1.0f : 0.0f;
        });
        return true;
    case D3DSIO_DP3: { float v[N]; Dot(s[0], s[1], 3, v); Replicate(r, v); return true; }
    case D3DSIO_DP4: { float v[N]; Dot(s[0], s[1], 4, v); Replicate(r, v); return true; }
    case D3DSIO_DP2ADD: {
        float v[N];
        const float* add = Scalar(s[2]);
        for (unsigned l = 0; l < N; ++l) v[l] = s[0].c[0][l] * s[1].c[0][l] + s[0].c[1][l] * s[1].c[1][l] + add[l];
        Replicate(r, v);
        return true;
    }
    case D3DSIO_M4x4: case D3DSIO_M4x3: case D3DSIO_M3x4: case D3DSIO_M3x3: case D3DSIO_M3x2: {
        const unsigned n = op.opcode == D3DSIO_M4x4 || op.opcode == D3DSIO_M4x3 ? 4 : 3;
        const unsigned rows = op.sourceCount - 1u;
        for (unsigned row = 0; row < 4; ++row) {
            if (row < rows) Dot(s[0], s[1 + row], n, r.c[row]);
            else Broadcast(0.0f, r.c[row]);
        }
        *mask = (1u << rows) - 1;
        return true;
    }
    case D3DSIO_RCP: scalar(sm::Rcp); return true;
    case D3DSIO_RSQ: scalar(sm::Rsq); return true;
    case D3DSIO_LOG: case D3DSIO_LOGP: lanes(sm::Log2Lanes); return true;
    case D3DSIO_EXP: lanes(sm::Exp2Lanes); return true;
    case D3DSIO_EXPP:
        if (p_.io.version.major < 2 && !p_.io.version.pixel) {
            // vs_1_1: (2^floor(v), v - floor(v), 2^v, 1).
            const float* x = Scalar(s[0]);
            float f[N];
            for (unsigned l = 0; l < N; ++l) {
                f[l] = std::floor(x[l]);
                r.c[1][l] = x[l] - f[l];
                r.c[3][l] = 1.0f;
            }
            sm::Exp2Lanes(f, r.c[0]);
            sm::Exp2Lanes(x, r.c[2]);
        } else {
            lanes(sm::Exp2Lanes);
        }
        return true;
    case D3DSIO_POW: {
        float v[N];
        const float* x = Scalar(s[0]);
        const float* y = Scalar(s[1]);
        sm::PowLanes(x, y, v);
        Replicate(r, v);
        return true;
    }
    case D3DSIO_LIT: {
        // y^power for every lane (|y|^power: the same where y > 0, the only
        // lanes that keep it).
        float power[N], specular[N];
        for (unsigned l = 0; l < N; ++l)
            power[l] = std::min(sm::kLitMaxPower, std::max(-sm::kLitMaxPower, s[0].c[3][l]));
        sm::PowLanes(s[0].c[1], power, specular);
        for (unsigned l = 0; l < N; ++l) {
            const float x = s[0].c[0][l], y = s[0].c[1][l];
            r.c[0][l] = 1.0f;
            r.c[1][l] = x > 0.0f ? x : 0.0f;
            r.c[2][l] = x > 0.0f && y > 0.0f ? specular[l] : 0.0f;
            r.c[3][l] = 1.0f;
        }
        return true;
    }
    case D3DSIO_DST:  // (1, src0.y * src1.y, src0.z, src1.w)
        for (unsigned l = 0; l < N; ++l) {
            r.c[0][l] = 1.0f;
            r.c[1][l] = s[0].c[1][l] * s[1].c[1][l];
            r.c[2][l] = s[0].c[2][l];
            r.c[3][l] = s[1].c[3][l];
        }
        return true;
    case D3DSIO_NRM: {
        // f = 1 / sqrt(x x + y y + z z) (FLT_MAX for 0), in passes over the
        // lanes that vectorize.
        const LaneVec4& a = s[0];
        float f[N];
        for (unsigned l = 0; l < N; ++l) f[l] = a.c[0][l] * a.c[0][l] + a.c[1][l] * a.c[1][l] + a.c[2][l] * a.c[2][l];
        sm::InverseSqrtOrMax(f);
        perComponent([&](unsigned c, unsigned l) { return a.c[c][l] * f[l]; });
        return true;
    }
    case D3DSIO_CRS:
        for (unsigned l = 0; l < N; ++l) {
            const float ax = s[0].c[0][l], ay = s[0].c[1][l], az = s[0].c[2][l];
            const float bx = s[1].c[0][l], by = s[1].c[1][l], bz = s[1].c[2][l];
            r.c[0][l] = ay * bz - az * by;
            r.c[1][l] = az * bx - ax * bz;
            r.c[2][l] = ax * by - ay * bx;
            r.c[3][l] = 0.0f;
        }
        *mask = 0x7;
        return true;
    case D3DSIO_SINCOS: {
        const float* x = Scalar(s[0]);
        for (unsigned l = 0; l < N; ++l) {
            r.c[0][l] = std::cos(x[l]);
            r.c[1][l] = std::sin(x[l]);
        }
        *mask = 0x3;  // z and w are left as they were
        return true;
    }
    case D3DSIO_BEM: {
        // ps_1_4: dest.r = src0.r + M00 src1.r + M10 src1.g, dest.g = src0.g +
        // M01 src1.r + M11 src1.g, with the matrix of the destination's stage.
        static const float none[6] = {};
        const float* m = k_.bumpEnvironment && op.dst.number < 8 ? k_.bumpEnvironment[op.dst.number] : none;
        for (unsigned l = 0; l < N; ++l) {
            const float du = s[1].c[0][l], dv = s[1].c[1][l];
            r.c[0][l] = s[0].c[0][l] + m[0] * du + m[2] * dv;
            r.c[1][l] = s[0].c[1][l] + m[1] * du + m[3] * dv;
            r.c[2][l] = r.c[3][l] = 0.0f;
        }
        *mask = 0x3;
        return true;
    }
    case D3DSIO_DSX: case D3DSIO_DSY: {
        const bool x = op.opcode == D3DSIO_DSX;
        for (unsigned c = 0; c < 4; ++c) {
            for (unsigned q = 0; q < N; q += 4) {
                const float* v = s[0].c[c] + q;
                float* o = r.c[c] + q;
                if (x) {
                    o[0] = o[1] = v[1] - v[0];
                    o[2] = o[3] = v[3] - v[2];
                } else {
                    o[0] = o[2] = v[2] - v[0];
                    o[1] = o[3] = v[3] - v[1];
                }
            }
        }
        return true;
    }
    default:
        return false;
    }
}


}  // namespace shader_engine
}  // namespace soft9
