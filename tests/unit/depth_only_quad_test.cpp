// The depth test without the stencil test on fixed-point formats of up to
// 24 bits (depth_only_quad.h, which MakeDepthStencilSetup picks for that
// state), against the definition worked out here on the raw bits: the
// incoming z plus the offset (a float sum) clamped to 0..1 (NaN -> 0),
// quantized as round(z * (2^n - 1)) (partB2 section 1's fixed-point depth;
// depth_stencil_test.h), compared `incoming ZFUNC stored`, written where
// it passed with ZWRITEENABLE; the stencil and unused bits, the pixels that
// are not live and everything outside the quad keep their bytes. Random
// surfaces, depths (NaN, infinities, -0, out of range, exact codes),
// offsets and live masks; quads inside the surface and on the last row and
// column of odd-sized ones.
#include "core/raster/depth_stencil_test.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

namespace soft9 {
namespace {

struct FormatBits {
    D3DFORMAT format;
    unsigned bytes, depthShift, depthBits;
};

constexpr FormatBits kFormats[] = {
    {D3DFMT_D16, 2, 0, 16},   {D3DFMT_D16_LOCKABLE, 2, 0, 16}, {D3DFMT_D15S1, 2, 1, 15},
    {D3DFMT_D24S8, 4, 8, 24}, {D3DFMT_D24X8, 4, 8, 24},        {D3DFMT_D24X4S4, 4, 8, 24},
};

constexpr DWORD kFuncs[] = {D3DCMP_NEVER,   D3DCMP_LESS,     D3DCMP_EQUAL,        D3DCMP_LESSEQUAL,
                            D3DCMP_GREATER, D3DCMP_NOTEQUAL, D3DCMP_GREATEREQUAL, D3DCMP_ALWAYS};

bool Holds(DWORD func, uint32_t incoming, uint32_t stored) {
    switch (func) {
        case D3DCMP_NEVER: return false;
        case D3DCMP_LESS: return incoming < stored;
        case D3DCMP_EQUAL: return incoming == stored;
        case D3DCMP_LESSEQUAL: return incoming <= stored;
        case D3DCMP_GREATER: return incoming > stored;
        case D3DCMP_NOTEQUAL: return incoming != stored;
        case D3DCMP_GREATEREQUAL: return incoming >= stored;
        default: return true;
    }
}

struct Random {
    uint64_t state;
    uint32_t Next() {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return uint32_t(state >> 32);
    }
};

uint32_t Code(float z, float offset, unsigned bits) {
    float c = z + offset;
    if (!(c > 0.0f)) c = 0.0f;  // NaN and -0 too
    if (!(c < 1.0f)) c = 1.0f;
    const double max = double((1u << bits) - 1u);
    return uint32_t(std::floor(double(c) * max + 0.5));
}

float SomeDepth(Random& random, unsigned bits) {
    switch (random.Next() % 12) {
        case 0: return std::numeric_limits<float>::quiet_NaN();
        case 1: return std::numeric_limits<float>::infinity();
        case 2: return -std::numeric_limits<float>::infinity();
        case 3: return -0.0f;
        case 4: return 1.0f;
        case 5: {
            // The depth of some stored code, to exercise EQUAL.
            const uint32_t code = random.Next() & ((1u << bits) - 1u);
            return float(double(code) / double((1u << bits) - 1u));
        }
        default: return float(random.Next() >> 8) / float(1u << 24) * 1.5f - 0.25f;
    }
}

uint32_t Load(const uint8_t* p, unsigned bytes) {
    uint32_t v = 0;
    std::memcpy(&v, p, bytes);
    return v;
}

TEST(DepthOnlyQuad, MatchesTheDefinitionOnEveryFormatFunctionAndWriteState) {
    Random random{0x5eed};
    for (const FormatBits& f : kFormats) {
        for (const DWORD func : kFuncs) {
            for (const bool write : {false, true}) {
                const unsigned width = 7, height = 5;  // odd: quads on the last column / row hang over
                const size_t pitch = width * f.bytes + 6;
                std::vector<uint8_t> memory(pitch * height + 16);
                for (uint8_t& b : memory) b = uint8_t(random.Next());
                DepthStencilSurfaceView view{memory.data(), pitch, width, height, f.format};
                DepthStencilState state;
                state.zFunc = func;
                state.zWriteEnable = write;
                DepthStencilSetup setup;
                ASSERT_TRUE(MakeDepthStencilSetup(state, &view, &setup));
                ASSERT_NE(setup.run, nullptr);
                const uint32_t depthMax = (1u << f.depthBits) - 1u;
                const uint32_t field = depthMax << f.depthShift;
                for (int round = 0; round < 200; ++round) {
                    const unsigned qx = 2 * (random.Next() % 4), qy = 2 * (random.Next() % 3);
                    QuadMask live = random.Next() & 15u;
                    if (qx + 1 >= width) live &= ~0xAu;  // pixels outside the surface are never live
                    if (qy + 1 >= height) live &= ~0xCu;
                    float depth[4];
                    for (float& d : depth) d = SomeDepth(random, f.depthBits);
                    const float offset = (random.Next() % 3 == 0) ? float(int(random.Next() % 200) - 100) * 1e-3f : 0.0f;
                    std::vector<uint8_t> expected = memory;
                    QuadMask expectedPassed = 0;
                    for (unsigned i = 0; i < 4; ++i) {
                        if (!((live >> i) & 1u)) continue;
                        uint8_t* p = expected.data() + (qy + (i >> 1)) * pitch + (qx + (i & 1)) * f.bytes;
                        const uint32_t pixel = Load(p, f.bytes);
                        const uint32_t code = Code(depth[i], offset, f.depthBits);
                        if (!Holds(func, code, (pixel >> f.depthShift) & depthMax)) continue;
                        expectedPassed |= QuadMask(1u << i);
                        if (write) {
                            const uint32_t updated = (pixel & ~field) | (code << f.depthShift);
                            std::memcpy(p, &updated, f.bytes);
                        }
                    }
                    const QuadMask passed = setup.run(setup, qx, qy, live, depth, offset, false);
                    ASSERT_EQ(passed, expectedPassed) << f.format << " func " << func << " write " << write;
                    ASSERT_EQ(memory, expected) << f.format << " func " << func << " write " << write;
                }
            }
        }
    }
}

}  // namespace
}  // namespace soft9
