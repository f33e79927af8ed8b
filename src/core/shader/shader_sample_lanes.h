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
    // SampleQuad*Channels' own dispatch (valid, then the routine with the
    // mode and its lanes) hoisted out of the quad loop: once per texld.
    const bool sampled = setup && setup->valid;
    const SampleQuadChannelsRoutine routine = sampled ? setup->channelsRoutine : nullptr;
    const float* lodLanes = mode == LodInput::Implicit ? nullptr : extra;
    for (unsigned q = 0; q < kShaderLanes; q += 4) {
        float* texel = out + q;
        if (sampled && ((exec >> q) & 0xF)) {
            routine(*setup, coords + q, coords + kShaderLanes + q, coords + 2 * kShaderLanes + q, mode,
                    lodLanes ? lodLanes + q : nullptr, texel, kShaderLanes);
        } else {
            FillChannelsNoTexture(texel, kShaderLanes);
        }
    }
}

}  // namespace soft9
