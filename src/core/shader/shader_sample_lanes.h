// Sampling for the texld family over one batch's 16 lanes, shared by the
// interpreter (Interpreter::Sample) and the JIT's sampling thunk, so that
// both paths read textures through the same code: the four quads of four
// lanes in one call of core/texture's batch entry (SampleQuadsChannels, the
// quads' work interleaved), the result written channel by channel into a
// [4][16] lane register. Quads with no running lane, and stages with no
// sampler, read the no-texture value.
#pragma once

#include "core/shader/shader_ir.h"
#include "core/texture/sample_quad.h"

#include <cstdint>

namespace soft9 {

static_assert(kShaderLanes == 4 * kSampleBatchQuads, "one texld samples one batch of quads");

// coords: [3][kShaderLanes] (u, v, w rows); extra: the bias or LOD lanes
// (Bias / Explicit), else unread; out: [4][kShaderLanes].
inline void SampleShaderLanes(const SamplerSetup* setup, uint32_t exec, const float* coords, LodInput mode,
                              const float* extra, float* out) {
    SampleBatchLanes lanes;
    lanes.u = coords;
    lanes.v = coords + kShaderLanes;
    lanes.w = coords + 2 * kShaderLanes;
    lanes.lod = mode == LodInput::Implicit ? nullptr : extra;
    lanes.out = out;
    lanes.channelStride = kShaderLanes;
    lanes.quadStride = 4;
    if (!setup) {
        FillBatchNoTexture(kSampleBatchQuads, lanes);
        return;
    }
    // Quad q runs when any of its four lanes does.
    // (Each nibble folded onto its low bit, then those bits gathered.)
    static_assert(kSampleBatchQuads == 4, "four nibbles");
    const uint32_t any = exec | (exec >> 1) | (exec >> 2) | (exec >> 3);
    const uint32_t quads = (any & 1u) | ((any >> 3) & 2u) | ((any >> 6) & 4u) | ((any >> 9) & 8u);
    SampleQuadsChannels(*setup, kSampleBatchQuads, quads, mode, lanes);
}

}  // namespace soft9
