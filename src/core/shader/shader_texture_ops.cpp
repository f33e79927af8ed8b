// The texture instructions over 16 lanes: texld / texldp / texldb / texldl
// / texldd (sampled per quad of four lanes through core/texture's
// SampleQuad*), texkill, and the ps_1_x texture-addressing ops (tex,
// texcoord / texcrd, texbem(l), texreg2*, texm3x2*, texm3x3*, texdp3*,
// texdepth), each as its reference page defines it.
#include "core/shader/shader_interpreter.h"
#include "core/shader/shader_sample_lanes.h"

#include <algorithm>
#include <cmath>

namespace soft9 {
namespace shader_engine {

void Interpreter::Sample(unsigned stage, const LaneVec4& coords, LodInput mode, const float* extra,
                         LaneVec4& out) const {
    const SamplerSetup* setup = samplers_ && stage < SamplerCount() ? samplers_[stage] : nullptr;
    // The sampler writes the quads' channels straight into out's lanes.
    SampleShaderLanes(setup, exec_, coords.c[0], mode, extra, out.c[0]);
}

void Interpreter::WriteDepth(const float* depth) {
    if (p_.depthSlot < 0) return;
    float* z = lanes_[p_.depthSlot].c[0];
    for (unsigned l = 0; l < kShaderLanes; ++l) {
        if ((exec_ >> l) & 1) z[l] = depth[l];
    }
}

// Texture ops: r gets the result, *mask the components it defines; false
// when the op writes no register (texkill, texdepth, texm3x2depth).
bool Interpreter::Texture(const IrOp& op, const Sources& s, LaneVec4& r, unsigned* mask) {
    constexpr unsigned N = kShaderLanes;
    const ShaderVersion& v = p_.io.version;
    *mask = 0xF;
    const auto texcoord = [&](unsigned k) -> const LaneVec4& { return LaneAt(op.texcoordSlot[k]); };
    const auto dot3 = [&](const LaneVec4& a, const LaneVec4& b, float* out) { Dot(a, b, 3, out); };
    LaneVec4 coords;
    switch (op.opcode) {
    case D3DSIO_TEX:
        if (v.pixel && v.major >= 2) {
            if (op.controls & (D3DSI_TEXLD_PROJECT >> D3DSP_OPCODESPECIFICCONTROL_SHIFT)) {
                coords = s[0];
                for (unsigned c = 0; c < 3; ++c)
                    for (unsigned l = 0; l < N; ++l) coords.c[c][l] /= coords.c[3][l];
                Sample(op.stage, coords, LodInput::Implicit, nullptr, r);
            } else if (op.controls & (D3DSI_TEXLD_BIAS >> D3DSP_OPCODESPECIFICCONTROL_SHIFT)) {
                Sample(op.stage, s[0], LodInput::Bias, s[0].c[3], r);
            } else {
                Sample(op.stage, s[0], LodInput::Implicit, nullptr, r);
            }
        } else if (v.pixel && v.minor == 4) {
            Sample(op.stage, s[0], LodInput::Implicit, nullptr, r);  // _dz / _dw applied by the load
        } else if (v.pixel) {
            const unsigned by = op.stage < 8 ? k_.ps1xProjectedComponent[op.stage] : 0;
            if (by >= 1 && by <= 3) {
                coords = texcoord(0);
                for (unsigned c = 0; c < by; ++c)
                    for (unsigned l = 0; l < N; ++l) coords.c[c][l] /= coords.c[by][l];
                Sample(op.stage, coords, LodInput::Implicit, nullptr, r);
            } else {
                Sample(op.stage, texcoord(0), LodInput::Implicit, nullptr, r);
            }
        } else {
            static const float zero[N] = {};
            Sample(op.stage, s[0], LodInput::Explicit, zero, r);
        }
        return true;
    case D3DSIO_TEXLDL:
        Sample(op.stage, s[0], LodInput::Explicit, s[0].c[3], r);
        return true;
    case D3DSIO_TEXLDD: {
        const SamplerSetup* setup = samplers_ && op.stage < SamplerCount() ? samplers_[op.stage] : nullptr;
        float lod[N];
        const unsigned dims = setup && setup->valid && setup->texture && setup->texture->type != TextureType::Texture2D ? 3 : 2;
        for (unsigned l = 0; l < N; ++l) {
            float x2 = 0, y2 = 0;
            for (unsigned c = 0; c < dims; ++c) {
                const float size = setup ? setup->baseSize[c] : 1.0f;
                const float dx = s[2].c[c][l] * size, dy = s[3].c[c][l] * size;
                x2 += dx * dx;
                y2 += dy * dy;
            }
            const float rho2 = std::max(x2, y2);
            lod[l] = rho2 > 0.0f ? 0.5f * std::log2(rho2) : -1000.0f;
        }
        Sample(op.stage, s[0], LodInput::Explicit, lod, r);
        return true;
    }
    case D3DSIO_TEXCOORD:
        if (v.minor == 4) {
            r = s[0];  // texcrd: the coordinate as it is (_dz / _dw applied by the load)
        } else {
            const LaneVec4& t = texcoord(0);  // texcoord: (u, v, w, 1) saturated
            for (unsigned c = 0; c < 3; ++c)
                for (unsigned l = 0; l < N; ++l) r.c[c][l] = sm::Saturate(t.c[c][l]);
            Broadcast(1.0f, r.c[3]);
        }
        return true;
    case D3DSIO_TEXKILL: {
        // ps_1_x: any of x, y, z below 0; 2.0+: any written component.
        const unsigned components = v.major < 2 ? 0x7 : op.dst.mask;
        uint32_t kill = 0;
        for (unsigned c = 0; c < 4; ++c) {
            if (!(components & (1u << c))) continue;
            for (unsigned l = 0; l < N; ++l) kill |= (s[0].c[c][l] < 0.0f ? 1u : 0u) << l;
        }
        killed_ |= kill & exec_;
        return false;
    }
    case D3DSIO_TEXDEPTH: {
        float depth[N];
        for (unsigned l = 0; l < N; ++l) {
            const float g = s[0].c[1][l];
            depth[l] = g == 0.0f ? 1.0f : sm::Saturate(s[0].c[0][l] / g);
        }
        WriteDepth(depth);
        return false;
    }
    case D3DSIO_TEXBEM: case D3DSIO_TEXBEML: {
        static const float none[6] = {};
        const float* m = k_.bumpEnvironment && op.stage < 8 ? k_.bumpEnvironment[op.stage] : none;
        const LaneVec4& t = texcoord(0);
        for (unsigned l = 0; l < N; ++l) {
            const float du = s[0].c[0][l], dv = s[0].c[1][l];
            coords.c[0][l] = t.c[0][l] + m[0] * du + m[2] * dv;
            coords.c[1][l] = t.c[1][l] + m[1] * du + m[3] * dv;
            coords.c[2][l] = t.c[2][l];
            coords.c[3][l] = 1.0f;
        }
        Sample(op.stage, coords, LodInput::Implicit, nullptr, r);
        if (op.opcode == D3DSIO_TEXBEML) {
            // Luminance: rgb * (src.b * LSCALE + LOFFSET).
            for (unsigned l = 0; l < N; ++l) {
                const float lum = s[0].c[2][l] * m[4] + m[5];
                for (unsigned c = 0; c < 3; ++c) r.c[c][l] *= lum;
            }
        }
        return true;
    }
    case D3DSIO_TEXREG2AR: case D3DSIO_TEXREG2GB: case D3DSIO_TEXREG2RGB: {
        const unsigned from[3][3] = {{3, 0, 2}, {1, 2, 2}, {0, 1, 2}};
        const unsigned which = op.opcode == D3DSIO_TEXREG2AR ? 0 : (op.opcode == D3DSIO_TEXREG2GB ? 1 : 2);
        for (unsigned c = 0; c < 3; ++c) std::memcpy(coords.c[c], s[0].c[from[which][c]], sizeof coords.c[c]);
        if (which < 2) Broadcast(0.0f, coords.c[2]);
        Broadcast(1.0f, coords.c[3]);
        Sample(op.stage, coords, LodInput::Implicit, nullptr, r);
        return true;
    }
    case D3DSIO_TEXM3x2PAD: case D3DSIO_TEXM3x3PAD: {
        float d[N];
        dot3(texcoord(0), s[0], d);
        Replicate(r, d);
        return true;
    }
    case D3DSIO_TEXDP3: {
        float d[N];
        dot3(texcoord(0), s[0], d);
        Replicate(r, d);
        return true;
    }
    case D3DSIO_TEXDP3TEX: {
        dot3(texcoord(0), s[0], coords.c[0]);
        Broadcast(0.0f, coords.c[1]);
        Broadcast(0.0f, coords.c[2]);
        Broadcast(1.0f, coords.c[3]);
        Sample(op.stage, coords, LodInput::Implicit, nullptr, r);
        return true;
    }
    case D3DSIO_TEXM3x2TEX: case D3DSIO_TEXM3x2DEPTH: {
        std::memcpy(coords.c[0], LaneAt(op.padSlot[0]).c[0], sizeof coords.c[0]);
        dot3(texcoord(1), s[0], coords.c[1]);
        if (op.opcode == D3DSIO_TEXM3x2DEPTH) {
            // depth = z / w (1 when w is 0).
            float depth[N];
            for (unsigned l = 0; l < N; ++l) {
                const float w = coords.c[1][l];
                depth[l] = w == 0.0f ? 1.0f : coords.c[0][l] / w;
            }
            WriteDepth(depth);
            return false;
        }
        Broadcast(0.0f, coords.c[2]);
        Broadcast(1.0f, coords.c[3]);
        Sample(op.stage, coords, LodInput::Implicit, nullptr, r);
        return true;
    }
    case D3DSIO_TEXM3x3TEX: case D3DSIO_TEXM3x3SPEC: case D3DSIO_TEXM3x3VSPEC: case D3DSIO_TEXM3x3: {
        std::memcpy(coords.c[0], LaneAt(op.padSlot[0]).c[0], sizeof coords.c[0]);
        std::memcpy(coords.c[1], LaneAt(op.padSlot[1]).c[0], sizeof coords.c[1]);
        dot3(texcoord(2), s[0], coords.c[2]);
        Broadcast(1.0f, coords.c[3]);
        if (op.opcode == D3DSIO_TEXM3x3) {
            r = coords;  // (u, v, w, 1)
            return true;
        }
        if (op.opcode != D3DSIO_TEXM3x3TEX) {
            // Reflect the eye vector E about the normal N = (u, v, w):
            // R = 2 N (N.E) / (N.N) - E. texm3x3spec: E is src1;
            // texm3x3vspec: E = the w of the three texture coordinate sets.
            LaneVec4 eye;
            if (op.opcode == D3DSIO_TEXM3x3SPEC) {
                eye = s[1];
            } else {
                for (unsigned k = 0; k < 3; ++k) std::memcpy(eye.c[k], texcoord(k).c[3], sizeof eye.c[k]);
            }
            for (unsigned l = 0; l < N; ++l) {
                const float nx = coords.c[0][l], ny = coords.c[1][l], nz = coords.c[2][l];
                const float ex = eye.c[0][l], ey = eye.c[1][l], ez = eye.c[2][l];
                const float ne = nx * ex + ny * ey + nz * ez, nn = nx * nx + ny * ny + nz * nz;
                const float k = nn != 0.0f ? 2.0f * ne / nn : 0.0f;
                coords.c[0][l] = k * nx - ex;
                coords.c[1][l] = k * ny - ey;
                coords.c[2][l] = k * nz - ez;
            }
        }
        Sample(op.stage, coords, LodInput::Implicit, nullptr, r);
        return true;
    }
    default:
        *mask = 0;
        return false;
    }
}


}  // namespace shader_engine
}  // namespace soft9
