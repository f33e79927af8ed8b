// Test textures for the sampler tests: owned memory behind a TextureView,
// with row and slice pitches larger than the texel data (never tight, as
// partD D41 warns), and helpers that sample one point or a quad.
#pragma once

#include "core/texture/sample_quad.h"
#include "core/texture/sampler_setup.h"
#include "core/texture/texture_view.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

namespace soft9 {
namespace sampling_test {

class TestTexture {
public:
    // A texture of `levels` levels of a format with `blockBytes` bytes per
    // block of blockW x blockH texels (1x1, 4 bytes for A8R8G8B8).
    TestTexture(D3DFORMAT format, TextureType type, unsigned width, unsigned height, unsigned depth, unsigned levels,
                unsigned blockBytes, unsigned blockW = 1, unsigned blockH = 1) {
        view_.format = format;
        view_.type = type;
        view_.levelCount = levels;
        const unsigned faces = type == TextureType::Cube ? 6 : 1;
        for (unsigned f = 0; f < faces; ++f) {
            unsigned w = width, h = height, d = depth;
            for (unsigned l = 0; l < levels; ++l) {
                TextureLevelView& lv = view_.levels[f][l];
                lv.width = w, lv.height = h, lv.depth = d;
                const unsigned blocksX = (w + blockW - 1) / blockW, blocksY = (h + blockH - 1) / blockH;
                lv.rowPitch = blocksX * blockBytes + 12;  // padding: pitch is not the row size
                lv.slicePitch = lv.rowPitch * blocksY + 20;
                storage_.emplace_back(lv.slicePitch * d, uint8_t(0xcd));
                w = w > 1 ? w / 2 : 1, h = h > 1 ? h / 2 : 1, d = d > 1 ? d / 2 : 1;
            }
        }
        size_t i = 0;
        for (unsigned f = 0; f < faces; ++f) {
            for (unsigned l = 0; l < levels; ++l) view_.levels[f][l].data = storage_[i++].data();
        }
    }

    // Address of block (bx, by) of slice z.
    uint8_t* Block(unsigned face, unsigned level, unsigned bx, unsigned by, unsigned z, unsigned blockBytes) {
        const TextureLevelView& lv = view_.levels[face][level];
        return const_cast<uint8_t*>(lv.data) + z * lv.slicePitch + by * lv.rowPitch + bx * blockBytes;
    }
    void SetArgb(unsigned face, unsigned level, unsigned x, unsigned y, unsigned z, D3DCOLOR c) {
        std::memcpy(Block(face, level, x, y, z, 4), &c, 4);  // little-endian: B, G, R, A
    }
    void FillLevel(unsigned face, unsigned level, D3DCOLOR c) {
        const TextureLevelView& lv = view_.levels[face][level];
        for (unsigned z = 0; z < lv.depth; ++z)
            for (unsigned y = 0; y < lv.height; ++y)
                for (unsigned x = 0; x < lv.width; ++x) SetArgb(face, level, x, y, z, c);
    }
    TextureView& view() { return view_; }

private:
    TextureView view_;
    std::vector<std::vector<uint8_t>> storage_;
};

// A D3DCOLOR's channels as the sampler returns an 8-bit UNORM texel.
inline Float4 Unorm(D3DCOLOR c) {
    return {float((c >> 16) & 0xff) / 255.0f, float((c >> 8) & 0xff) / 255.0f, float(c & 0xff) / 255.0f,
            float(c >> 24) / 255.0f};
}

inline Float4 Mix(const Float4& a, const Float4& b, double t) {
    return {float(a.r * (1 - t) + b.r * t), float(a.g * (1 - t) + b.g * t), float(a.b * (1 - t) + b.b * t),
            float(a.a * (1 - t) + b.a * t)};
}

inline ::testing::AssertionResult Same(const Float4& got, const Float4& want, float tolerance = 0.0f) {
    const float g[4] = {got.r, got.g, got.b, got.a}, w[4] = {want.r, want.g, want.b, want.a};
    for (int i = 0; i < 4; ++i) {
        const float diff = g[i] > w[i] ? g[i] - w[i] : w[i] - g[i];
        if (!(diff <= tolerance)) {
            return ::testing::AssertionFailure() << "got (" << got.r << ", " << got.g << ", " << got.b << ", "
                                                 << got.a << ") want (" << want.r << ", " << want.g << ", "
                                                 << want.b << ", " << want.a << ")";
        }
    }
    return ::testing::AssertionSuccess();
}

inline SamplerSetup MakeSampler(const TextureView& view, const SamplerStates& states) {
    SamplerSetup s;
    EXPECT_TRUE(BuildSamplerSetup(view, states, &s));
    return s;
}

// One coordinate in all four lanes: zero derivatives, so it magnifies.
inline Float4 SampleAt(const SamplerSetup& s, float u, float v, float w = 0.0f) {
    const float us[4] = {u, u, u, u}, vs[4] = {v, v, v, v}, ws[4] = {w, w, w, w};
    Float4 out[4];
    SampleQuad(s, us, vs, ws, out);
    return out[0];
}

// A quad whose lane (x, y) has coordinate base + x * dx + y * dy.
struct QuadCoords {
    float u[4], v[4], w[4];
};
inline QuadCoords MakeQuad(const float base[3], const float dx[3], const float dy[3]) {
    QuadCoords q;
    for (int l = 0; l < 4; ++l) {
        const float x = float(l & 1), y = float(l >> 1);
        q.u[l] = base[0] + x * dx[0] + y * dy[0];
        q.v[l] = base[1] + x * dx[1] + y * dy[1];
        q.w[l] = base[2] + x * dx[2] + y * dy[2];
    }
    return q;
}

inline DWORD FloatBits(float f) {
    DWORD d;
    std::memcpy(&d, &f, 4);
    return d;
}

// A fixed pseudo-random sequence (64-bit LCG, top bits), the tests' inputs.
struct Random {
    uint64_t state;
    uint32_t Next() {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return uint32_t(state >> 32);
    }
    float Coordinate(float lo, float hi) { return lo + (hi - lo) * float(Next() >> 8) / float(1u << 24); }
};

// Runs a check with the AVX2 form of the uniform pass (where the CPU has
// it) and with the SSE2 form.
inline void UnderEveryForm(void (*check)()) {
    const bool avx2 = UseSampleQuadAvx2(true);
    {
        SCOPED_TRACE(avx2 ? "AVX2" : "SSE2 (no AVX2 on this CPU)");
        check();
    }
    if (avx2) {
        UseSampleQuadAvx2(false);
        SCOPED_TRACE("SSE2");
        check();
        UseSampleQuadAvx2(true);
    }
}

// A texture's level 0 size and its level count.
struct Size {
    unsigned width, height, levels;
};

}  // namespace sampling_test
}  // namespace soft9
