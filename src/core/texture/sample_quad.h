// Sampling a texture for a 2x2 quad of pixels, shared by the fixed-function
// stages and the shader engine (partD D10-D22, design.md "Textures, formats
// and sampling are table-driven modules shared by both pipelines").
//
// Lanes are the quad's pixels: 0 = (x, y), 1 = (x + 1, y), 2 = (x, y + 1),
// 3 = (x + 1, y + 1). Coordinates are normalized (u, v in [0, 1] span the
// texture; partD D10): (u, v) for 2-D textures (w is not read and may be
// null), (u, v, w) for volume textures, and the direction (x, y, z) = (u, v,
// w) for cube maps. Projected coordinates (D3DTTFF_PROJECTED, texldp) are
// divided by the caller.
//
// Texel mapping (partD D12, D19, D20): linear filtering samples at T = u *
// size - 0.5 of the level (so a quad drawn from -0.5 to size - 0.5 with u
// from 0 to 1 reads its texels exactly), point sampling the texel floor(u *
// size); the address modes apply per tap (address_modes.h).
//
// LOD (partD D22 [INTERPRET]; the texldl reference algorithm): lambda =
// log2(max(|d/dx|, |d/dy|)) of the texel-space coordinates (lane 1 - lane 0,
// lane 2 - lane 0, scaled by the level-0 size; for cube maps the face
// coordinates of lane 0's face) + MIPMAPLODBIAS. lambda <= 0 magnifies
// (MAGFILTER, level MAXMIPLEVEL); otherwise MINFILTER on level(s) of lambda
// clamped to [MAXMIPLEVEL, levels - 1]: MIPFILTER NONE level MAXMIPLEVEL,
// POINT the nearest level (floor(lambda + 0.5)), LINEAR floor and floor + 1
// blended by frac(lambda).
#pragma once

#include "core/format/texel_codec.h"
#include "core/texture/sampler_setup.h"

namespace soft9 {

// texld and the fixed-function stages: LOD from the quad's derivatives.
inline void SampleQuad(const SamplerSetup& s, const float u[4], const float v[4], const float w[4], Float4 out[4]) {
    if (s.valid) {
        s.routine(s, u, v, w, LodInput::Implicit, nullptr, out);
    } else {
        for (int l = 0; l < 4; ++l) out[l] = {0, 0, 0, 1};
    }
}

// texldb: the quad's LOD plus bias[lane] (the coordinate's w / fourth
// component) and MIPMAPLODBIAS.
inline void SampleQuadBias(const SamplerSetup& s, const float u[4], const float v[4], const float w[4],
                           const float bias[4], Float4 out[4]) {
    if (s.valid) {
        s.routine(s, u, v, w, LodInput::Bias, bias, out);
    } else {
        for (int l = 0; l < 4; ++l) out[l] = {0, 0, 0, 1};
    }
}

// texldl (pixel and vertex shaders): lambda = lod[lane] + MIPMAPLODBIAS, no
// derivatives, so the four lanes may be any four points (four vertices).
inline void SampleQuadLod(const SamplerSetup& s, const float u[4], const float v[4], const float w[4],
                          const float lod[4], Float4 out[4]) {
    if (s.valid) {
        s.routine(s, u, v, w, LodInput::Explicit, lod, out);
    } else {
        for (int l = 0; l < 4; ++l) out[l] = {0, 0, 0, 1};
    }
}

// The same three with the result split by channel, the layout of the
// shader engine's lane registers and of StageColors: channel c (0 r, 1 g,
// 2 b, 3 a) of lane l at out[c * channelStride + l]. The same bits as the
// Float4 forms; the common 2-D cases compute in this layout, so these save
// the transposes.
inline void FillChannelsNoTexture(float* out, unsigned channelStride) {
    for (unsigned c = 0; c < 4; ++c)
        for (unsigned l = 0; l < 4; ++l) out[c * channelStride + l] = c == 3 ? 1.0f : 0.0f;
}

inline void SampleQuadChannels(const SamplerSetup& s, const float u[4], const float v[4], const float w[4],
                               float* out, unsigned channelStride) {
    if (s.valid) {
        s.channelsRoutine(s, u, v, w, LodInput::Implicit, nullptr, out, channelStride);
    } else {
        FillChannelsNoTexture(out, channelStride);
    }
}

inline void SampleQuadBiasChannels(const SamplerSetup& s, const float u[4], const float v[4], const float w[4],
                                   const float bias[4], float* out, unsigned channelStride) {
    if (s.valid) {
        s.channelsRoutine(s, u, v, w, LodInput::Bias, bias, out, channelStride);
    } else {
        FillChannelsNoTexture(out, channelStride);
    }
}

inline void SampleQuadLodChannels(const SamplerSetup& s, const float u[4], const float v[4], const float w[4],
                                  const float lod[4], float* out, unsigned channelStride) {
    if (s.valid) {
        s.channelsRoutine(s, u, v, w, LodInput::Explicit, lod, out, channelStride);
    } else {
        FillChannelsNoTexture(out, channelStride);
    }
}

// A batch of up to kSampleBatchQuads quads at once: the bits of
// SampleQuad*Channels on each quad, with the quads' work shared where it
// can be (the common 2-D case works out every quad's level plan first,
// then samples two quads per register, the per-call and per-quad work
// around the filter done once per batch or pair).
constexpr unsigned kSampleBatchQuads = 4;

// The level plan of a quad-uniform 2-D quad (sample_quad.cpp's common
// case): the levels it reads and the weight of level1 (0: level0 alone).
struct UniformPlan {
    unsigned level0, level1;
    float frac;
};

// The plans SampleQuadsChannels works out for a batch's quad-uniform 2-D
// quads (from u, v and the sampler's LOD state, before it samples), kept
// for a second call on the same lanes: another texture stage reading the
// same coordinates (the common multi-texture case of one set of texture
// coordinates) with the same LOD state skips the LOD arithmetic and its
// log2. A call whose state differs works its own plans out (and keeps them).
struct SampleBatchPlans {
    // The caller clears it for each new batch of lanes; the rest is read
    // only while it is set (and left uninitialized: one is made per call).
    bool valid = false;
    // The state they were made under: the sampler's LOD inputs and the call's.
    float baseSize[2], lodBias;
    unsigned firstLevel, lastLevel, quadCount;
    uint32_t quadMask;
    MipMode mip;
    LodInput lodInput;
    bool needsLod;
    uint32_t uniform;  // the quads the plans are for
    UniformPlan plans[kSampleBatchQuads];
};

// The lanes of a batch: quad q's lane l (the lanes of SampleQuad) at [4 * q
// + l] of u, v, w (w may be null for 2-D textures) and lod (LodInput Bias /
// Explicit; else unread); channel c of quad q's lane l written at out[q *
// quadStride + c * channelStride + l]. plans (optional): the batch's kept
// plans, which the caller may pass only with the same u, v and lod lanes
// (values) as the call that kept them.
struct SampleBatchLanes {
    const float* u = nullptr;
    const float* v = nullptr;
    const float* w = nullptr;
    const float* lod = nullptr;
    float* out = nullptr;
    unsigned channelStride = 4;
    unsigned quadStride = 16;
    SampleBatchPlans* plans = nullptr;
};

inline void FillBatchNoTexture(unsigned quadCount, const SampleBatchLanes& lanes) {
    for (unsigned q = 0; q < quadCount; ++q) FillChannelsNoTexture(lanes.out + q * lanes.quadStride, lanes.channelStride);
}

// quadMask bit q (q < quadCount <= kSampleBatchQuads): quad q is sampled
// (as SampleQuadChannels / SampleQuadBiasChannels / SampleQuadLodChannels
// for lodInput Implicit / Bias / Explicit); the batch's other quads, and
// every quad of an invalid setup, read the no-texture value (0, 0, 0, 1).
void SampleQuadsChannels(const SamplerSetup& s, unsigned quadCount, uint32_t quadMask, LodInput lodInput,
                         const SampleBatchLanes& lanes);

// Whether the quad-uniform 2-D pass may use its AVX2 form where the CPU has
// AVX2 (the default) or keeps to SSE2; both give the same bits (for tests
// that check so). Returns whether the AVX2 form is now in use.
bool UseSampleQuadAvx2(bool enable);

// The routines BuildSamplerSetup stores for a texture type and fetch kind.
SampleQuadRoutine PickSampleQuadRoutine(TextureType type, TexelFetchKind fetch);
SampleQuadChannelsRoutine PickSampleQuadChannelsRoutine(TextureType type, TexelFetchKind fetch);

}  // namespace soft9
