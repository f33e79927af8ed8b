// The pixel pipeline's fused textured fill path
// (core/render/pixel_pipeline_texture_fill): fixed-function stages of
// SELECTARG and MODULATE of TEXTURE, DIFFUSE, CURRENT and TFACTOR, blended
// SRCALPHA / INVSRCALPHA or written as is into A8R8G8B8 and X8R8G8B8
// targets, with and without a depth test and an occlusion count. Each case
// draws a triangle's raster quads with ShadeTriangleQuads (the fused path)
// and, on a second copy of the frame buffer, with InterpolateQuad per quad
// followed by ShadeQuadsGeneral (every stage as the general pipeline runs
// it); the two frame buffers, depth buffers and counts must be equal bit for
// bit. Textures: a mip-mapped A8R8G8B8 texture with varied texels, a
// floating-point texture with NaN, -0, infinities and values outside 0..1
// (which exercise the cascade's clamps), and a volume texture (three
// coordinates); planes with and without a perspective weight, Gouraud and
// flat diffuse colors, including NaN and out-of-range ones.
#include "api/texture_stage_state.h"
#include "core/pixel/texture_stage_setup.h"
#include "core/render/fill_quad_pairs.h"
#include "core/render/pixel_pipeline.h"
#include "core/render/pixel_pipeline_fill_merge.h"
#include "core/render/pixel_pipeline_texture_fill.h"

#include "fill_path_test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <vector>

namespace soft9 {
namespace {

using namespace fill_path_test;

constexpr unsigned kSize = 16;  // the target is kSize x kSize pixels
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

// The textures the stages sample (owned here; the views point into them).
struct Textures {
    std::vector<uint32_t> argb;   // 8x8, 4x4, 2x2, 1x1 levels, one after the other
    std::vector<float> floats;    // 4x4 A32B32G32R32F
    std::vector<uint32_t> volume; // 4x4x4 A8R8G8B8
    TextureView argbView, floatView, volumeView;

    Textures() {
        uint32_t seed = 12345;
        const auto next = [&] { return seed = seed * 1664525u + 1013904223u; };
        argb.resize(64 + 16 + 4 + 1);
        for (uint32_t& texel : argb) texel = next();
        argbView.format = D3DFMT_A8R8G8B8;
        argbView.levelCount = 4;
        size_t offset = 0;
        for (unsigned level = 0, size = 8; level < 4; ++level, size /= 2) {
            argbView.levels[0][level] = {reinterpret_cast<const uint8_t*>(argb.data() + offset), size * 4, 0, size,
                                         size, 1};
            offset += size * size;
        }
        const float awkward[] = {kNaN, -0.0f, 1.5f, -0.25f, 0.5f, 1.0f, 0.0f, 0.75f, kInf, 0.125f, 2.0f, -1.0f,
                                 0.999f, 0.3f, -kInf, 0.6f, 0.0039f, 0.998f, 0.502f};
        floats.resize(16 * 4);
        for (unsigned i = 0; i < floats.size(); ++i) floats[i] = awkward[(i * 7) % (sizeof awkward / sizeof *awkward)];
        floatView.format = D3DFMT_A32B32G32R32F;
        floatView.levelCount = 1;
        floatView.levels[0][0] = {reinterpret_cast<const uint8_t*>(floats.data()), 4 * 16, 0, 4, 4, 1};
        volume.resize(64);
        for (uint32_t& texel : volume) texel = next();
        volumeView.format = D3DFMT_A8R8G8B8;
        volumeView.type = TextureType::Volume;
        volumeView.levelCount = 1;
        volumeView.levels[0][0] = {reinterpret_cast<const uint8_t*>(volume.data()), 4 * 4, 4 * 16, 4, 4, 4};
    }
};

// alphaOne: alpha blended ONE / INVSRCALPHA (SEPARATEALPHABLENDENABLE), as
// Dear ImGui's dx9 backend draws.
enum class Tex { Argb, Float, Volume };

struct StageCase {
    DWORD colorOp, colorArg1, colorArg2, alphaOp, alphaArg1, alphaArg2;
    Tex texture;
    bool trilinear;
    float lodBias = 0.0f;  // D3DSAMP_MIPMAPLODBIAS (trilinear stages)
};

struct CascadeCase {
    const char* name;
    std::vector<StageCase> stages;
};

const std::vector<CascadeCase>& Cascades() {
    static const std::vector<CascadeCase> cases = {
        // bench/fill_texture's states.
        {"modulate two stages",
         {{D3DTOP_MODULATE, D3DTA_TEXTURE, D3DTA_DIFFUSE, D3DTOP_SELECTARG1, D3DTA_DIFFUSE, D3DTA_CURRENT, Tex::Argb,
           true},
          {D3DTOP_MODULATE, D3DTA_TEXTURE, D3DTA_CURRENT, D3DTOP_SELECTARG1, D3DTA_CURRENT, D3DTA_CURRENT, Tex::Float,
           false}}},
        // Two stages on the same texture and sampler state: with shared
        // coordinates (Planes' sharedCoordinates) their level plans are shared.
        {"modulate two stages, one texture",
         {{D3DTOP_MODULATE, D3DTA_TEXTURE, D3DTA_DIFFUSE, D3DTOP_SELECTARG1, D3DTA_DIFFUSE, D3DTA_CURRENT, Tex::Argb,
           true},
          {D3DTOP_MODULATE, D3DTA_TEXTURE, D3DTA_CURRENT, D3DTOP_MODULATE, D3DTA_TEXTURE, D3DTA_CURRENT, Tex::Argb,
           true}}},
        // The same, the second stage's LOD biased: its plans are its own.
        {"modulate two stages, one texture, biased",
         {{D3DTOP_MODULATE, D3DTA_TEXTURE, D3DTA_DIFFUSE, D3DTOP_SELECTARG1, D3DTA_DIFFUSE, D3DTA_CURRENT, Tex::Argb,
           true},
          {D3DTOP_MODULATE, D3DTA_TEXTURE, D3DTA_CURRENT, D3DTOP_MODULATE, D3DTA_TEXTURE, D3DTA_CURRENT, Tex::Argb,
           true, 0.75f}}},
        {"select texture",
         {{D3DTOP_SELECTARG1, D3DTA_TEXTURE, D3DTA_DIFFUSE, D3DTOP_SELECTARG1, D3DTA_TEXTURE, D3DTA_DIFFUSE, Tex::Float,
           false}}},
        {"modulate color and alpha",
         {{D3DTOP_MODULATE, D3DTA_TEXTURE, D3DTA_DIFFUSE, D3DTOP_MODULATE, D3DTA_TEXTURE, D3DTA_DIFFUSE, Tex::Argb,
           true}}},
        {"select diffuse, texture alpha, then factor",
         {{D3DTOP_SELECTARG2, D3DTA_TEXTURE, D3DTA_DIFFUSE, D3DTOP_SELECTARG1, D3DTA_TEXTURE, D3DTA_DIFFUSE, Tex::Float,
           false},
          {D3DTOP_MODULATE, D3DTA_CURRENT, D3DTA_TFACTOR, D3DTOP_MODULATE, D3DTA_TEXTURE, D3DTA_CURRENT, Tex::Argb,
           true}}},
        // Out-of-range texels selected, then multiplied: the selection's clamp matters.
        {"select texture, then modulate",
         {{D3DTOP_SELECTARG1, D3DTA_TEXTURE, D3DTA_DIFFUSE, D3DTOP_SELECTARG1, D3DTA_TEXTURE, D3DTA_DIFFUSE, Tex::Float,
           false},
          {D3DTOP_MODULATE, D3DTA_TEXTURE, D3DTA_CURRENT, D3DTOP_MODULATE, D3DTA_CURRENT, D3DTA_TEXTURE, Tex::Argb,
           true}}},
        {"volume texture",
         {{D3DTOP_MODULATE, D3DTA_DIFFUSE, D3DTA_TEXTURE, D3DTOP_SELECTARG2, D3DTA_DIFFUSE, D3DTA_TEXTURE, Tex::Volume,
           true}}},
    };
    return cases;
}

// A frame buffer, its depth buffer and the pipeline setup that draws into it.
struct Scene {
    Textures textures;
    std::vector<uint32_t> color = std::vector<uint32_t>(kSize * kSize);
    std::vector<float> depth = std::vector<float>(kSize * kSize);
    PixelPipelineSetup setup;

    Scene(const CascadeCase& cascade, D3DFORMAT format, bool blend, bool depthTest, bool alphaOne = false) {
        for (unsigned i = 0; i < color.size(); ++i) color[i] = 0x01000000u * (i * 37u % 256u) + i * 0x00010203u * 7u;
        // The top half passes a LESS test of the planes' z everywhere (whole
        // quads and pairs pass), the bottom half in two of three pixels.
        for (unsigned i = 0; i < depth.size(); ++i) depth[i] = (i % 3 == 0 && i >= depth.size() / 2) ? 0.25f : 0.75f;
        TextureStageState stageState;
        stageState.Reset();
        TextureStageStateValues states = stageState.stages;
        unsigned bound = 0;
        for (unsigned s = 0; s < cascade.stages.size(); ++s) {
            const StageCase& stage = cascade.stages[s];
            states[s][D3DTSS_COLOROP] = stage.colorOp;
            states[s][D3DTSS_COLORARG1] = stage.colorArg1;
            states[s][D3DTSS_COLORARG2] = stage.colorArg2;
            states[s][D3DTSS_ALPHAOP] = stage.alphaOp;
            states[s][D3DTSS_ALPHAARG1] = stage.alphaArg1;
            states[s][D3DTSS_ALPHAARG2] = stage.alphaArg2;
            bound |= 1u << s;
            const TextureView& view = stage.texture == Tex::Argb    ? textures.argbView
                                      : stage.texture == Tex::Float ? textures.floatView
                                                                    : textures.volumeView;
            setup.sampling[s].texture = view;
            SamplerStates sampler;
            if (stage.trilinear) {
                sampler.magFilter = sampler.minFilter = sampler.mipFilter = D3DTEXF_LINEAR;
                std::memcpy(&sampler.mipMapLodBias, &stage.lodBias, sizeof(float));
            } else {
                sampler.addressU = sampler.addressV = D3DTADDRESS_CLAMP;
            }
            sampler.maxMipLevel = 0;
            EXPECT_TRUE(BuildSamplerSetup(setup.sampling[s].texture, sampler, &setup.sampling[s].sampler));
        }
        const unsigned count = unsigned(cascade.stages.size());
        states[count][D3DTSS_COLOROP] = D3DTOP_DISABLE;
        states[count][D3DTSS_ALPHAOP] = D3DTOP_DISABLE;
        setup.stages = BuildTextureStageSetup(states, 0xC0806040u, bound);
        setup.layout.activeVaryings = 1u << kVaryingDiffuse;
        for (unsigned s = 0; s < count; ++s) setup.layout.activeVaryings |= 1u << (kVaryingTexCoord0 + s);
        setup.clip = {0, 0, int32_t(kSize), int32_t(kSize)};
        OutputMergerTargets targets;
        targets.color[0] = {reinterpret_cast<uint8_t*>(color.data()), kSize * 4, kSize, kSize, format};
        DepthStencilSurfaceView depthView{reinterpret_cast<uint8_t*>(depth.data()), kSize * 4, kSize, kSize,
                                          D3DFMT_D32F_LOCKABLE};
        if (depthTest) targets.depthStencil = &depthView;
        EXPECT_TRUE(BuildOutputMergerSetup(FillRenderStates(blend, depthTest, alphaOne).data(), targets, OutputMergerDrawInputs{},
                                           &setup.merger));
        setup.fill = ChooseFillPath(setup);
    }
};

// A triangle's planes: diffuse as planes (Gouraud) or constants (flat),
// four texture coordinate components per stage (with sharedCoordinates
// every stage's the same, as TEXCOORDINDEX 0 on every stage gives), q = 1
// or a perspective weight.
TriangleInterpolants Planes(unsigned stages, bool unitWeight, bool flat, unsigned variant,
                            bool sharedCoordinates = false) {
    TriangleInterpolants planes{};
    planes.originX = 3;
    planes.originY = 5;
    planes.z = {0.3f, 0.011f, -0.007f};
    planes.rhw = {1.0f, 0.0f, 0.0f};
    planes.weight = unitWeight ? AttributePlane{1.0f, 0.0f, 0.0f} : AttributePlane{0.9f, -0.031f, 0.017f};
    planes.minimumWeight = unitWeight ? 0.5f : 0.2f;
    planes.unitWeight = unitWeight;
    planes.readsRhw = false;
    const AttributePlane diffuse[2][4] = {
        {{0.2f, 0.07f, -0.01f}, {1.2f, -0.09f, 0.03f}, {-0.1f, 0.013f, 0.05f}, {0.6f, -0.02f, 0.041f}},
        {{0.9f, -0.05f, 0.02f}, {0.4f, 0.03f, 0.03f}, {0.5f, -0.04f, -0.02f}, {1.1f, -0.08f, 0.01f}}};
    const float flatDiffuse[2][4] = {{-0.0f, kNaN, 1.5f, 0.8f}, {0.75f, 0.5f, -0.25f, 2.0f}};
    if (flat) {
        for (unsigned c = 0; c < 4; ++c) {
            planes.constant[planes.constantCount] = flatDiffuse[variant % 2][c];
            planes.constantComponent[planes.constantCount++] = uint8_t(kVaryingDiffuse * 4 + c);
        }
    } else {
        for (unsigned c = 0; c < 4; ++c) {
            planes.perspective[planes.perspectiveCount] = diffuse[variant % 2][3 - c];  // in any order
            planes.perspectiveComponent[planes.perspectiveCount++] = uint8_t(kVaryingDiffuse * 4 + 3 - c);
        }
    }
    for (unsigned s = 0; s < stages; ++s) {
        // Gradients from magnification to a few texels per pixel, so the
        // LOD varies over the quads; one coordinate far outside 0..1.
        const float scale = variant % 2 ? 0.7f : 0.09f;
        const float k = sharedCoordinates ? 0.0f : float(s);
        const AttributePlane coordinate[4] = {{-0.3f + 0.2f * k, scale * (1.0f + k), 0.011f},
                                              {5.1f, -0.013f, scale * 0.8f},
                                              {0.4f, 0.02f, -0.03f},
                                              {1.0f, 0.0f, 0.0f}};
        for (unsigned c = 0; c < 4; ++c) {
            planes.perspective[planes.perspectiveCount] = coordinate[c];
            planes.perspectiveComponent[planes.perspectiveCount++] = uint8_t((kVaryingTexCoord0 + s) * 4 + c);
        }
    }
    return planes;
}

std::vector<RasterQuad> RasterQuads() {
    std::vector<RasterQuad> raster;
    // Rows 0, 6 and 12 fully covered (adjacent full quads: the pair
    // merge), the others with every partial mask.
    for (int32_t qy = 0; qy < int32_t(kSize); qy += 2)
        for (int32_t qx = 0; qx < int32_t(kSize); qx += 2)
            raster.push_back({qx, qy, qy % 6 == 0 ? 15u : uint32_t(1 + (qx * 3 + qy * 5) % 15)});
    raster.push_back({4, 4, 0});   // an uncovered quad draws nothing
    raster.push_back({2, 6, 15});  // a quad drawn twice (depth and blending see the first)
    return raster;
}

// The general pipeline's result for the same quads.
void DrawGeneral(Scene& scene, const TriangleInterpolants& planes, const std::vector<RasterQuad>& raster) {
    std::vector<QuadInterpolants> quads;
    std::vector<int32_t> x, y;
    std::vector<uint32_t> coverage;
    for (const RasterQuad& quad : raster) {
        QuadInterpolants interpolated{};
        InterpolateQuad(planes, quad.x, quad.y, &interpolated);
        quads.push_back(interpolated);
        x.push_back(quad.x);
        y.push_back(quad.y);
        coverage.push_back(quad.coverage);
    }
    ShadeQuadsGeneral(scene.setup, MergePrimitive{}, quads.data(), x.data(), y.data(), coverage.data(),
                      unsigned(raster.size()));
}

struct Target {
    D3DFORMAT format;
    bool blend, depthTest, count;
    bool alphaOne = false;
};

const Target kTargets[] = {
    {D3DFMT_A8R8G8B8, false, false, false}, {D3DFMT_X8R8G8B8, false, false, false},
    {D3DFMT_A8R8G8B8, true, false, false},  {D3DFMT_X8R8G8B8, true, false, true},
    {D3DFMT_A8R8G8B8, true, true, true},    {D3DFMT_X8R8G8B8, false, true, false},
    {D3DFMT_A8R8G8B8, true, false, false, true}, {D3DFMT_X8R8G8B8, true, false, false, true},
    {D3DFMT_A8R8G8B8, true, true, true, true},
};

TEST(TextureFillPath, TakenForTheStatesItCovers) {
    for (const CascadeCase& cascade : Cascades()) {
        for (const Target& target : kTargets) {
            auto scene = std::make_unique<Scene>(cascade, target.format, target.blend, target.depthTest,
                                                     target.alphaOne);
            EXPECT_TRUE(TextureFillApplies(scene->setup)) << cascade.name;
            EXPECT_EQ(scene->setup.fill.stages, FillStages::Texture) << cascade.name;
            EXPECT_EQ(scene->setup.fill.merge, FillMergePathOf(scene->setup.merger)) << cascade.name;
            if (target.alphaOne) {
                EXPECT_EQ(FillMergePathOf(scene->setup.merger), target.format == D3DFMT_A8R8G8B8
                                                                    ? FillMergePath::BlendArgbAlphaOne
                                                                    : FillMergePath::BlendXrgb);
            }
        }
    }
}

TEST(TextureFillPath, NotTakenForOtherStates) {
    const CascadeCase& bench = Cascades()[0];
    const auto fresh = [&] { return std::make_unique<Scene>(bench, D3DFMT_A8R8G8B8, true, false); };
    auto alphaTest = fresh();
    alphaTest->setup.merger.alphaTest.enabled = true;
    EXPECT_FALSE(TextureFillApplies(alphaTest->setup));
    auto partialMask = fresh();
    partialMask->setup.merger.targets[0].writeMask = 0x7;
    EXPECT_FALSE(TextureFillApplies(partialMask->setup));
    auto wBuffer = fresh();
    wBuffer->setup.merger.compareW = true;
    EXPECT_FALSE(TextureFillApplies(wBuffer->setup));
    auto projected = fresh();
    projected->setup.sampling[1].projected = true;
    EXPECT_FALSE(TextureFillApplies(projected->setup));
    // No texture sampled: the diffuse fill path's or the general one's.
    auto untextured = fresh();
    untextured->setup.stages.textureReadMask = 0;
    EXPECT_FALSE(TextureFillApplies(untextured->setup));

    const auto withStage1 = [&](DWORD colorOp, DWORD arg1, DWORD arg2) {
        CascadeCase other = bench;
        other.stages[1].colorOp = colorOp;
        other.stages[1].colorArg1 = arg1;
        other.stages[1].colorArg2 = arg2;
        return std::make_unique<Scene>(other, D3DFMT_A8R8G8B8, true, false);
    };
    EXPECT_FALSE(TextureFillApplies(withStage1(D3DTOP_ADD, D3DTA_TEXTURE, D3DTA_CURRENT)->setup));
    EXPECT_FALSE(TextureFillApplies(
        withStage1(D3DTOP_MODULATE, D3DTA_TEXTURE | D3DTA_COMPLEMENT, D3DTA_CURRENT)->setup));
    EXPECT_FALSE(TextureFillApplies(withStage1(D3DTOP_MODULATE, D3DTA_TEXTURE, D3DTA_SPECULAR)->setup));
    EXPECT_FALSE(TextureFillApplies(withStage1(D3DTOP_SELECTARG1, D3DTA_TEMP, D3DTA_CURRENT)->setup));
    auto bump = fresh();
    bump->setup.stages.stages[1].perturbedByPreviousStage = true;
    EXPECT_FALSE(TextureFillApplies(bump->setup));
}

// The fused path against InterpolateQuad + the general path, every
// cascade, target, weight and diffuse form.
// With the two-quad AVX2 form (fill_quad_pairs.h) on and off.
TEST(TextureFillPath, TriangleQuadsMatchInterpolatedGeneralPath) {
    const std::vector<RasterQuad> raster = RasterQuads();
    for (bool pairs : {true, false})
    for (const CascadeCase& cascade : Cascades()) {
        UseFillQuadPairs(pairs);
        for (const Target& target : kTargets) {
            for (unsigned variant = 0; variant < 16; ++variant) {
                const bool unitWeight = variant & 1, flat = (variant >> 1) & 1, shared = (variant >> 3) & 1;
                const TriangleInterpolants planes =
                    Planes(unsigned(cascade.stages.size()), unitWeight, flat, (variant >> 2) & 1, shared);
                auto fused = std::make_unique<Scene>(cascade, target.format, target.blend, target.depthTest,
                                                     target.alphaOne);
                auto general = std::make_unique<Scene>(cascade, target.format, target.blend, target.depthTest,
                                                     target.alphaOne);
                std::atomic<uint64_t> fusedCount{0}, generalCount{0};
                if (target.count) {
                    fused->setup.occlusionSamples = &fusedCount;
                    general->setup.occlusionSamples = &generalCount;
                }
                ASSERT_TRUE(TextureFillApplies(fused->setup));
                const std::vector<uint32_t> before = fused->color;
                ShadeTriangleQuads(fused->setup, planes, MergePrimitive{}, raster.data(), unsigned(raster.size()));
                DrawGeneral(*general, planes, raster);
                const std::string where = std::string(cascade.name) + ", variant " + std::to_string(variant) +
                                          ", format " + std::to_string(target.format) + ", blend " +
                                          std::to_string(target.blend) + ", depth " + std::to_string(target.depthTest) +
                                          ", alpha one " + std::to_string(target.alphaOne) + ", pairs " +
                                          std::to_string(pairs);
                EXPECT_EQ(fused->color, general->color) << where;
                EXPECT_NE(fused->color, before) << where;  // something was drawn
                EXPECT_EQ(0, std::memcmp(fused->depth.data(), general->depth.data(), fused->depth.size() * 4))
                    << where;
                EXPECT_EQ(fusedCount.load(), generalCount.load()) << where;
                if (target.count) {
                    EXPECT_GT(fusedCount.load(), 0u) << where;
                }
            }
        }
    }
    UseFillQuadPairs(true);
}

// D3DRS_SPECULARENABLE and the merger's fog on the fused path: the
// specular color added after the cascade (Gouraud planes or flat
// constants) and table fog (LINEAR, EXP, EXP2, from z or w, LINEAR with
// FOGSTART == FOGEND) or vertex fog (with and without an interpolated fog
// factor), each against InterpolateQuad + the general path, bit for bit.
std::vector<FogCase> FogCases() {
    const PixelFogState vertex = VertexFog();
    return {
        {"no fog", PixelFogState{}, false},
        {"linear z", TableFog(D3DFOG_LINEAR, false, 0.25f, 0.4f, 1.0f), false},
        {"linear w", TableFog(D3DFOG_LINEAR, true, 2.0f, 6.0f, 1.0f), false},
        {"linear z, start == end", TableFog(D3DFOG_LINEAR, false, 0.3f, 0.3f, 1.0f), false},
        {"exp z", TableFog(D3DFOG_EXP, false, 0.0f, 1.0f, 3.0f), false},
        {"exp2 w", TableFog(D3DFOG_EXP2, true, 0.0f, 1.0f, 0.3f), false},
        {"exp w", TableFog(D3DFOG_EXP, true, 0.0f, 1.0f, 0.2f), false},
        {"vertex", vertex, true},
        {"vertex, no factor interpolated", vertex, false},
    };
}

// The planes of Planes() with the specular color (planes, or constants
// when flat), eye w (rhw, read by the general path) and the fog factor.
void AddSpecularAndFog(TriangleInterpolants* planes, bool flat, bool factorVarying) {
    planes->readsRhw = true;
    planes->rhw = {0.4f, -0.02f, 0.015f};  // w from about 1.6 to 15 over the target
    const AttributePlane specular[4] = {
        {0.3f, 0.05f, -0.02f}, {0.8f, 0.04f, 0.01f}, {-0.2f, 0.06f, 0.03f}, {0.5f, 0.0f, 0.0f}};
    const float flatSpecular[4] = {0.6f, kNaN, -0.5f, 0.2f};
    for (unsigned c = 0; c < 4; ++c) {
        if (flat) {
            planes->constant[planes->constantCount] = flatSpecular[c];
            planes->constantComponent[planes->constantCount++] = uint8_t(kVaryingSpecular * 4 + c);
        } else {
            planes->perspective[planes->perspectiveCount] = specular[c];
            planes->perspectiveComponent[planes->perspectiveCount++] = uint8_t(kVaryingSpecular * 4 + c);
        }
    }
    if (factorVarying) {
        // Crosses 0 and 1 over the target: the factor's clamp matters.
        const AttributePlane fog[4] = {{0.9f, -0.08f, 0.03f}, {0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}};
        for (unsigned c = 0; c < 4; ++c) {
            planes->perspective[planes->perspectiveCount] = fog[c];
            planes->perspectiveComponent[planes->perspectiveCount++] = uint8_t(kVaryingFog * 4 + c);
        }
    }
}

void SetSpecularAndFog(Scene& scene, bool specular, const FogCase& fog) {
    PixelPipelineSetup& setup = scene.setup;
    setup.specularEnable = specular;
    if (specular) setup.layout.activeVaryings |= 1u << kVaryingSpecular;
    if (fog.factorVarying) setup.layout.activeVaryings |= 1u << kVaryingFog;
    setup.merger.fog = MakePixelFogSetup(fog.state);
    setup.fill = ChooseFillPath(setup);
}

TEST(TextureFillPath, SpecularAndFogMatchInterpolatedGeneralPath) {
    const std::vector<RasterQuad> raster = RasterQuads();
    const CascadeCase* cascades[] = {&Cascades()[0], &Cascades()[3]};
    const Target targets[] = {kTargets[0], kTargets[3], kTargets[4], kTargets[8]};
    for (const CascadeCase* cascade : cascades) {
        for (const Target& target : targets) {
            for (const FogCase& fog : FogCases()) {
                for (unsigned variant = 0; variant < 8; ++variant) {
                    const bool unitWeight = variant & 1, flat = (variant >> 1) & 1, specular = (variant >> 2) & 1;
                    TriangleInterpolants planes = Planes(unsigned(cascade->stages.size()), unitWeight, flat, variant);
                    AddSpecularAndFog(&planes, flat, fog.factorVarying);
                    auto fused = std::make_unique<Scene>(*cascade, target.format, target.blend, target.depthTest,
                                                         target.alphaOne);
                    auto general = std::make_unique<Scene>(*cascade, target.format, target.blend,
                                                           target.depthTest, target.alphaOne);
                    SetSpecularAndFog(*fused, specular, fog);
                    SetSpecularAndFog(*general, specular, fog);
                    std::atomic<uint64_t> fusedCount{0}, generalCount{0};
                    if (target.count) {
                        fused->setup.occlusionSamples = &fusedCount;
                        general->setup.occlusionSamples = &generalCount;
                    }
                    const std::string where = std::string(cascade->name) + ", " + fog.name + ", variant " +
                                              std::to_string(variant) + ", format " + std::to_string(target.format) +
                                              ", blend " + std::to_string(target.blend) + ", depth " +
                                              std::to_string(target.depthTest);
                    ASSERT_EQ(fused->setup.fill.stages, FillStages::Texture) << where;
                    const std::vector<uint32_t> before = fused->color;
                    uint64_t passed = 0;
                    ASSERT_TRUE(ShadeTextureFillRasterQuads(fused->setup.fill.merge, fused->setup, planes,
                                                            MergePrimitive{}, raster.data(), unsigned(raster.size()),
                                                            &passed))
                        << where;
                    DrawGeneral(*general, planes, raster);
                    EXPECT_EQ(fused->color, general->color) << where;
                    EXPECT_NE(fused->color, before) << where;
                    EXPECT_EQ(0, std::memcmp(fused->depth.data(), general->depth.data(), fused->depth.size() * 4))
                        << where;
                    if (target.count) {
                        EXPECT_EQ(passed, generalCount.load()) << where;
                    }
                }
            }
        }
    }
}

}  // namespace
}  // namespace soft9
