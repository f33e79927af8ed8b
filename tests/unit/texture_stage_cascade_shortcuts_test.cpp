// The cascade's shortcuts (SELECTARG and MODULATE of unmodified arguments,
// the one-stage selection; texture_stage_cascade.cpp) must give the bits of
// the D3DTEXTUREOP formulas with fixed function's saturation written here in
// scalar form, std::clamp(formula, 0, 1) (texture_ops.h), compared bit for
// bit over values that exercise the saturation's edges (NaN, -0, values past
// 1 and below 0, as a bump-perturbed or specular-added input may be).
#include "api/texture_stage_state.h"
#include "core/pixel/texture_stage_cascade.h"
#include "core/pixel/texture_stage_setup.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace soft9 {
namespace {

constexpr unsigned kLanes = kTextureStageLanes;

uint32_t Bits(float f) {
    uint32_t bits;
    std::memcpy(&bits, &f, sizeof bits);
    return bits;
}

// Inputs with one awkward value per lane and channel.
StageColors Awkward(float shift) {
    const float values[] = {std::numeric_limits<float>::quiet_NaN(), -0.0f, 1.5f, -0.25f, 0.5f, 1.0f, 0.0f,
                            0.75f, std::numeric_limits<float>::infinity(), 0.125f, 2.0f, -1.0f,
                            0.999f, 0.3f, -std::numeric_limits<float>::infinity(), 0.6f};
    StageColors colors;
    for (unsigned i = 0; i < kLanes; ++i) {
        colors.r[i] = values[(i + 0) % 16] + shift;
        colors.g[i] = values[(i + 4) % 16] * (1.0f + shift);
        colors.b[i] = values[(i + 8) % 16];
        colors.a[i] = values[(i + 12) % 16] - shift;
    }
    return colors;
}

void ExpectSameBits(const StageColors& expected, const StageColors& actual) {
    for (unsigned c = 0; c < 4; ++c)
        for (unsigned i = 0; i < kLanes; ++i)
            EXPECT_EQ(Bits(expected.Channel(c)[i]), Bits(actual.Channel(c)[i])) << "channel " << c << " lane " << i;
}

TextureStageStateValues DefaultStates() {
    TextureStageState state;
    state.Reset();
    return state.stages;
}

// The cascade of one stage colorOp(colorArg1, colorArg2) / alphaOp(...)
// against ApplyTextureOp on the same two sources.
void CheckOneStage(D3DTEXTUREOP colorOp, D3DTEXTUREOP alphaOp) {
    TextureStageStateValues states = DefaultStates();
    states[0][D3DTSS_COLOROP] = colorOp;
    states[0][D3DTSS_COLORARG1] = D3DTA_TEXTURE;
    states[0][D3DTSS_COLORARG2] = D3DTA_DIFFUSE;
    states[0][D3DTSS_ALPHAOP] = alphaOp;
    states[0][D3DTSS_ALPHAARG1] = D3DTA_TEXTURE;
    states[0][D3DTSS_ALPHAARG2] = D3DTA_DIFFUSE;
    const TextureStageSetup setup = BuildTextureStageSetup(states, 0xFFFFFFFF, 1u);

    const StageColors texel = Awkward(0.0f), diffuse = Awkward(0.1f);
    TextureStageQuadInputs inputs;
    inputs.diffuse = &diffuse;
    inputs.texture[0] = &texel;
    StageColors actual;
    RunTextureStageCascade(setup, inputs, actual);

    // Arg1 = texture, Arg2 = diffuse; the formula of each operation.
    auto formula = [](D3DTEXTUREOP op, float x1, float x2) {
        switch (op) {
        case D3DTOP_SELECTARG1: return x1;
        case D3DTOP_SELECTARG2: return x2;
        case D3DTOP_MODULATE: return x1 * x2;
        case D3DTOP_ADD: return x1 + x2;
        default: ADD_FAILURE() << "no formula for op " << op; return 0.0f;
        }
    };
    StageColors expected;
    for (unsigned c = 0; c < 4; ++c) {
        const D3DTEXTUREOP op = c < 3 ? colorOp : alphaOp;
        for (unsigned i = 0; i < kLanes; ++i)
            expected.Channel(c)[i] = std::clamp(formula(op, texel.Channel(c)[i], diffuse.Channel(c)[i]), 0.0f, 1.0f);
    }
    ExpectSameBits(expected, actual);
}

TEST(TextureStageCascadeShortcuts, SelectArgumentsGiveTheGeneralOperationsBits) {
    CheckOneStage(D3DTOP_SELECTARG1, D3DTOP_SELECTARG2);
    CheckOneStage(D3DTOP_SELECTARG2, D3DTOP_SELECTARG1);
}

TEST(TextureStageCascadeShortcuts, ModulateGivesTheGeneralOperationsBits) {
    CheckOneStage(D3DTOP_MODULATE, D3DTOP_MODULATE);
    CheckOneStage(D3DTOP_MODULATE, D3DTOP_SELECTARG1);
}

// The general path (ADD has no shortcut) next to a shortcut in the same
// stage, so both kinds of operation write their own channels only.
TEST(TextureStageCascadeShortcuts, ShortcutAndGeneralOperationInOneStage) {
    CheckOneStage(D3DTOP_ADD, D3DTOP_MODULATE);
    CheckOneStage(D3DTOP_MODULATE, D3DTOP_ADD);
}

// Two stages, the second reading CURRENT: the result buffers alternate, so
// the second stage must read the first stage's result, not its own output.
TEST(TextureStageCascadeShortcuts, SecondStageReadsTheFirstStagesResult) {
    TextureStageStateValues states = DefaultStates();
    states[0][D3DTSS_COLOROP] = D3DTOP_MODULATE;  // texture0 * diffuse
    states[0][D3DTSS_ALPHAOP] = D3DTOP_SELECTARG1;
    states[0][D3DTSS_ALPHAARG1] = D3DTA_TEXTURE;
    states[1][D3DTSS_COLOROP] = D3DTOP_MODULATE;  // texture1 * current
    states[1][D3DTSS_COLORARG1] = D3DTA_TEXTURE;
    states[1][D3DTSS_COLORARG2] = D3DTA_CURRENT;
    states[1][D3DTSS_ALPHAOP] = D3DTOP_MODULATE;
    states[1][D3DTSS_ALPHAARG1] = D3DTA_TEXTURE;
    states[1][D3DTSS_ALPHAARG2] = D3DTA_CURRENT;
    const TextureStageSetup setup = BuildTextureStageSetup(states, 0xFFFFFFFF, 3u);

    const StageColors diffuse = BroadcastStageColor(0.5f, 0.25f, 1.0f, 0.8f);
    const StageColors texel0 = BroadcastStageColor(0.5f, 0.5f, 0.5f, 0.5f);
    const StageColors texel1 = BroadcastStageColor(0.5f, 1.0f, 0.25f, 0.5f);
    TextureStageQuadInputs inputs;
    inputs.diffuse = &diffuse;
    inputs.texture[0] = &texel0;
    inputs.texture[1] = &texel1;
    StageColors out;
    RunTextureStageCascade(setup, inputs, out);
    // Stage 0: (0.25, 0.125, 0.5, 0.5); stage 1: times texel1, alpha 0.5 * 0.5.
    for (unsigned i = 0; i < kLanes; ++i) {
        EXPECT_FLOAT_EQ(out.r[i], 0.125f);
        EXPECT_FLOAT_EQ(out.g[i], 0.125f);
        EXPECT_FLOAT_EQ(out.b[i], 0.125f);
        EXPECT_FLOAT_EQ(out.a[i], 0.25f);
    }
}

}  // namespace
}  // namespace soft9
