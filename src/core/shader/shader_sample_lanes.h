// Sampling for the texld family over one batch's 16 lanes, shared by the
// interpreter (Interpreter::Sample) and the JIT's sampling thunk, so that
// both paths read textures through the same code: per quad of four lanes
// through core/texture's channel-split SampleQuad*Channels, the result
// written channel by channel into a [4][16] lane register. Quads with no
// running lane, and stages with no sampler, read the no-texture value.
#pragma once

#include "core/shader/shader_ir.h"
#include "core/texture/sample_quad.h"

#include <cstdint>

namespace soft9 {

// coords: [3][kShaderLanes] (u, v, w rows); extra: the bias or LOD lanes
// (Bias / Explicit), else unread; out: [4][kShaderLanes].
inline void SampleShaderLanes(const SamplerSetup* setup, uint32_t exec, const float* coords, LodInput mode,
                              const float* extra, float* out) {
    for (unsigned q = 0; q < kShaderLanes; q += 4) {
        float* texel = out + q;
        if (setup && ((exec >> q) & 0xF)) {
            const float* u = coords + q;
            const float* v = coords + kShaderLanes + q;
            const float* w = coords + 2 * kShaderLanes + q;
            switch (mode) {
            case LodInput::Implicit: SampleQuadChannels(*setup, u, v, w, texel, kShaderLanes); break;
            case LodInput::Bias: SampleQuadBiasChannels(*setup, u, v, w, extra + q, texel, kShaderLanes); break;
            case LodInput::Explicit: SampleQuadLodChannels(*setup, u, v, w, extra + q, texel, kShaderLanes); break;
            }
        } else {
            FillChannelsNoTexture(texel, kShaderLanes);
        }
    }
}

}  // namespace soft9
