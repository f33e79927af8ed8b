// The pixel pipeline's fused fill path (core/render/pixel_pipeline_diffuse_fill):
// Gouraud-shaded diffuse color selected by stage 0 (SELECTARG1 DIFFUSE),
// blended SRCALPHA / INVSRCALPHA or written as is into A8R8G8B8 and
// X8R8G8B8 targets, with and without a depth test. Each case is checked
// bit for bit against
//   - the general pipeline (ShadeQuadsGeneral, and InterpolateQuad per quad
//     for ShadeTriangleQuads), and
//   - the D3D9 formulas computed here: the diffuse color saturated (fixed
//     function's range, NaN -> 0), blended as partB2 section 12 defines
//     SRCALPHA / INVSRCALPHA ADD, color = src * As + dst * (1 - As) per
//     channel, alpha too, saturated, stored as round(x * 255); the X byte
//     of X8R8G8B8 written as ones.
// Inputs include NaN, -0, infinities and values outside 0..1, covered,
// partly covered and uncovered quads.
#include "api/texture_stage_state.h"
#include "core/pixel/texture_stage_setup.h"
#include "core/render/pixel_pipeline.h"
#include "core/render/pixel_pipeline_diffuse_fill.h"
#include "core/render/fill_quad_pairs.h"
#include "core/render/pixel_pipeline_diffuse_fill_pairs.h"

#include "fill_path_test_support.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace soft9 {
namespace {

using namespace fill_path_test;

constexpr unsigned kSize = 16;  // the target is kSize x kSize pixels
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

// A frame buffer and the pipeline setup that draws into it.
struct Scene {
    std::vector<uint32_t> color = std::vector<uint32_t>(kSize * kSize);
    std::vector<float> depth = std::vector<float>(kSize * kSize, 0.5f);
    PixelPipelineSetup setup;

    Scene(D3DFORMAT format, bool blend, bool depthTest) {
        for (unsigned i = 0; i < color.size(); ++i) color[i] = 0x01000000u * (i * 37u % 256u) + i * 0x00010203u * 7u;
        for (unsigned i = 0; i < depth.size(); ++i) depth[i] = (i % 3 == 0) ? 0.25f : 0.75f;
        TextureStageState stageState;
        stageState.Reset();
        TextureStageStateValues states = stageState.stages;
        states[0][D3DTSS_COLOROP] = D3DTOP_SELECTARG1;
        states[0][D3DTSS_COLORARG1] = D3DTA_DIFFUSE;
        states[0][D3DTSS_ALPHAOP] = D3DTOP_SELECTARG1;
        states[0][D3DTSS_ALPHAARG1] = D3DTA_DIFFUSE;
        setup.stages = BuildTextureStageSetup(states, 0xFFFFFFFFu, 0);
        setup.layout.activeVaryings = 1u << kVaryingDiffuse;
        setup.clip = {0, 0, int32_t(kSize), int32_t(kSize)};
        OutputMergerTargets targets;
        targets.color[0] = {reinterpret_cast<uint8_t*>(color.data()), kSize * 4, kSize, kSize, format};
        DepthStencilSurfaceView depthView{reinterpret_cast<uint8_t*>(depth.data()), kSize * 4, kSize, kSize,
                                          D3DFMT_D32F_LOCKABLE};
        if (depthTest) targets.depthStencil = &depthView;
        EXPECT_TRUE(BuildOutputMergerSetup(FillRenderStates(blend, depthTest).data(), targets, OutputMergerDrawInputs{},
                                           &setup.merger));
        setup.fill = ChooseFillPath(setup);
    }
};

float Saturate(float x) { return x > 0.0f ? (x < 1.0f ? x : 1.0f) : 0.0f; }

uint32_t Unorm8(float saturated) { return uint32_t(saturated * 255.0f + 0.5f); }

// The pixel D3D9 stores for diffuse color (r, g, b, a) over `destination`.
uint32_t Expected(float r, float g, float b, float a, uint32_t destination, bool blend, bool hasAlpha) {
    const float s[4] = {Saturate(r), Saturate(g), Saturate(b), Saturate(a)};
    const unsigned shifts[4] = {16, 8, 0, 24};
    uint32_t out = 0;
    for (unsigned c = 0; c < 4; ++c) {
        uint32_t byte;
        if (c == 3 && !hasAlpha) {
            byte = 0xFF;
        } else if (blend) {
            const float d = float((destination >> shifts[c]) & 0xFFu) * (1.0f / 255.0f);
            byte = Unorm8(Saturate(s[c] * s[3] + d * (1.0f - s[3])));
        } else {
            byte = Unorm8(s[c]);
        }
        out |= byte << shifts[c];
    }
    return out;
}

const float kAwkward[] = {kNaN, -0.0f, 1.5f, -0.25f, 0.5f, 1.0f, 0.0f, 0.75f, kInf, 0.125f, 2.0f, -1.0f,
                          0.999f, 0.3f, -kInf, 0.6f, 0.0039f, 0.998f, 0.502f, 0.25f};
constexpr unsigned kAwkwardCount = sizeof(kAwkward) / sizeof(kAwkward[0]);

struct Batch {
    std::vector<QuadInterpolants> quads;
    std::vector<int32_t> x, y;
    std::vector<uint32_t> coverage;
};

// Every quad of the target with awkward diffuse values and depth, coverage
// cycling through all 16 masks.
Batch AwkwardBatch() {
    Batch batch;
    unsigned n = 0;
    for (unsigned qy = 0; qy < kSize; qy += 2) {
        for (unsigned qx = 0; qx < kSize; qx += 2, ++n) {
            QuadInterpolants quad{};
            for (unsigned i = 0; i < 4; ++i) {
                for (unsigned c = 0; c < 4; ++c)
                    quad.varying[kVaryingDiffuse * 4 + c][i] = kAwkward[(n * 4 + i * 3 + c * 7) % kAwkwardCount];
                quad.z[i] = (n + i) % 2 ? 0.5f : 0.125f;
            }
            batch.quads.push_back(quad);
            batch.x.push_back(int32_t(qx));
            batch.y.push_back(int32_t(qy));
            batch.coverage.push_back(n % 16);
        }
    }
    return batch;
}

struct Variant {
    D3DFORMAT format;
    bool blend, depthTest;
    DiffuseFillPath path;
};

const Variant kVariants[] = {
    {D3DFMT_A8R8G8B8, true, false, DiffuseFillPath::BlendArgb},
    {D3DFMT_X8R8G8B8, true, false, DiffuseFillPath::BlendXrgb},
    {D3DFMT_A8R8G8B8, false, false, DiffuseFillPath::WriteArgb},
    {D3DFMT_X8R8G8B8, false, false, DiffuseFillPath::WriteXrgb},
    {D3DFMT_A8R8G8B8, true, true, DiffuseFillPath::BlendArgb},
    {D3DFMT_X8R8G8B8, false, true, DiffuseFillPath::WriteXrgb},
};

TEST(DiffuseFillPath, TakenForTheStatesItCovers) {
    for (const Variant& v : kVariants) {
        Scene scene(v.format, v.blend, v.depthTest);
        EXPECT_EQ(DiffuseFillPathOf(scene.setup), v.path);
        EXPECT_EQ(scene.setup.fill.stages, FillStages::Diffuse);
        EXPECT_EQ(scene.setup.fill.merge, v.path);
        EXPECT_EQ(scene.setup.fill.interpolatedDiffuse, v.path);
    }
}

TEST(DiffuseFillPath, NotTakenForOtherStates) {
    Scene alphaTest(D3DFMT_A8R8G8B8, true, false);
    alphaTest.setup.merger.alphaTest.enabled = true;
    EXPECT_EQ(DiffuseFillPathOf(alphaTest.setup), DiffuseFillPath::None);
    Scene partialMask(D3DFMT_A8R8G8B8, true, false);
    partialMask.setup.merger.targets[0].writeMask = 0x7;
    EXPECT_EQ(DiffuseFillPathOf(partialMask.setup), DiffuseFillPath::None);
    // The specular add and fog: the triangle form only (ShadeTriangleQuads),
    // not the interpolated-quad one.
    Scene specular(D3DFMT_A8R8G8B8, true, false);
    specular.setup.specularEnable = true;
    EXPECT_EQ(DiffuseFillPathOf(specular.setup), DiffuseFillPath::None);
    EXPECT_EQ(ChooseFillPath(specular.setup).stages, FillStages::Diffuse);
    EXPECT_EQ(ChooseFillPath(specular.setup).interpolatedDiffuse, DiffuseFillPath::None);
    Scene fog(D3DFMT_A8R8G8B8, true, false);
    fog.setup.merger.fog.kind = PixelFogKind::Vertex;
    EXPECT_EQ(DiffuseFillPathOf(fog.setup), DiffuseFillPath::None);
    EXPECT_EQ(ChooseFillPath(fog.setup).stages, FillStages::Diffuse);
    Scene shader(D3DFMT_A8R8G8B8, true, false);
    shader.setup.merger.compareW = true;  // the w-buffer
    EXPECT_EQ(ChooseFillPath(shader.setup).stages, FillStages::None);
    Scene factor(D3DFMT_A8R8G8B8, true, false);
    TextureStageState stageState;
    stageState.Reset();
    TextureStageStateValues states = stageState.stages;
    states[0][D3DTSS_COLOROP] = D3DTOP_SELECTARG1;
    states[0][D3DTSS_COLORARG1] = D3DTA_TFACTOR;
    states[0][D3DTSS_ALPHAOP] = D3DTOP_SELECTARG1;
    states[0][D3DTSS_ALPHAARG1] = D3DTA_DIFFUSE;
    factor.setup.stages = BuildTextureStageSetup(states, 0x80808080u, 0);
    EXPECT_EQ(DiffuseFillPathOf(factor.setup), DiffuseFillPath::None);
}

// Fused ShadeQuads against the general pipeline and the formula.
TEST(DiffuseFillPath, InterpolatedQuadsMatchGeneralPathAndFormula) {
    const Batch batch = AwkwardBatch();
    for (const Variant& v : kVariants) {
        Scene fused(v.format, v.blend, v.depthTest), general(v.format, v.blend, v.depthTest);
        const std::vector<uint32_t> before = fused.color;
        const std::vector<float> depthBefore = fused.depth;
        const unsigned count = unsigned(batch.quads.size());
        ShadeQuads(fused.setup, MergePrimitive{}, batch.quads.data(), batch.x.data(), batch.y.data(),
                   batch.coverage.data(), count);
        ShadeQuadsGeneral(general.setup, MergePrimitive{}, batch.quads.data(), batch.x.data(), batch.y.data(),
                          batch.coverage.data(), count);
        EXPECT_EQ(fused.color, general.color);
        EXPECT_EQ(0, std::memcmp(fused.depth.data(), general.depth.data(), fused.depth.size() * 4));
        for (unsigned q = 0; q < count; ++q) {
            for (unsigned i = 0; i < 4; ++i) {
                const unsigned px = unsigned(batch.x[q]) + (i & 1), py = unsigned(batch.y[q]) + (i >> 1);
                const unsigned index = py * kSize + px;
                const bool covered = (batch.coverage[q] >> i) & 1u;
                const bool passes = !v.depthTest || batch.quads[q].z[i] < depthBefore[index];
                const auto d = [&](unsigned c) { return batch.quads[q].varying[kVaryingDiffuse * 4 + c][i]; };
                const uint32_t expected = covered && passes
                                              ? Expected(d(0), d(1), d(2), d(3), before[index], v.blend,
                                                         v.format == D3DFMT_A8R8G8B8)
                                              : before[index];
                EXPECT_EQ(fused.color[index], expected) << "quad " << q << " pixel " << i;
            }
        }
    }
}

// The general path's result for a triangle's quads: InterpolateQuad per
// quad, then ShadeQuadsGeneral.
void DrawGeneral(Scene& scene, const TriangleInterpolants& planes, const std::vector<RasterQuad>& raster) {
    Batch batch;
    for (const RasterQuad& quad : raster) {
        QuadInterpolants interpolated{};
        InterpolateQuad(planes, quad.x, quad.y, &interpolated);
        batch.quads.push_back(interpolated);
        batch.x.push_back(quad.x);
        batch.y.push_back(quad.y);
        batch.coverage.push_back(quad.coverage);
    }
    ShadeQuadsGeneral(scene.setup, MergePrimitive{}, batch.quads.data(), batch.x.data(), batch.y.data(),
                      batch.coverage.data(), unsigned(raster.size()));
}

// A triangle's planes: ShadeTriangleQuads against InterpolateQuad + the
// general path, with q = 1 (pre-transformed 2D) and a perspective weight.
TEST(DiffuseFillPath, TriangleQuadsMatchInterpolatedGeneralPath) {
    for (bool unitWeight : {true, false}) {
        TriangleInterpolants planes{};
        planes.originX = 3;
        planes.originY = 5;
        planes.z = {0.3f, 0.011f, -0.007f};
        planes.rhw = {1.0f, 0.0f, 0.0f};
        planes.weight = unitWeight ? AttributePlane{1.0f, 0.0f, 0.0f} : AttributePlane{0.9f, -0.031f, 0.017f};
        planes.minimumWeight = unitWeight ? 0.5f : 0.2f;
        planes.unitWeight = unitWeight;
        planes.readsRhw = false;
        const AttributePlane diffuse[4] = {
            {0.2f, 0.07f, -0.01f}, {1.2f, -0.09f, 0.03f}, {-0.1f, 0.013f, 0.05f}, {0.6f, -0.02f, 0.041f}};
        planes.perspectiveCount = 4;
        for (unsigned c = 0; c < 4; ++c) {
            planes.perspective[c] = diffuse[3 - c];  // in any order
            planes.perspectiveComponent[c] = uint8_t(kVaryingDiffuse * 4 + 3 - c);
        }
        std::vector<RasterQuad> raster;
        for (int32_t qy = 0; qy < int32_t(kSize); qy += 2)
            for (int32_t qx = 0; qx < int32_t(kSize); qx += 2)
                raster.push_back({qx, qy, uint32_t(1 + (qx * 3 + qy * 5) % 15)});
        for (const Variant& v : kVariants) {
            Scene fused(v.format, v.blend, v.depthTest), general(v.format, v.blend, v.depthTest);
            ShadeTriangleQuads(fused.setup, planes, MergePrimitive{}, raster.data(), unsigned(raster.size()));
            DrawGeneral(general, planes, raster);
            EXPECT_EQ(fused.color, general.color) << "unitWeight " << unitWeight;
            EXPECT_EQ(0, std::memcmp(fused.depth.data(), general.depth.data(), fused.depth.size() * 4));
        }
    }
}

// The AVX2 form (fill_quad_pairs.h, pixel_pipeline_diffuse_fill_pairs.h:
// two adjacent full quads of a row per register, for batches without the
// specular add and fog) against the SSE2 form and the general path, bit
// for bit, with the pixels an occlusion query counts: rows of full quads
// with partial quads, gaps and row changes between them, colors far
// outside 0..1, infinite slopes (inf and NaN values), q = 1 and a
// perspective weight, a depth buffer whose top half passes everywhere
// (whole pairs pass) and whose bottom half fails in a third of its pixels.
TEST(DiffuseFillPath, QuadPairsMatchSingleQuadsAndGeneralPath) {
    const bool pairsAvailable = UseFillQuadPairs(true);
    for (bool unitWeight : {true, false}) {
        TriangleInterpolants planes{};
        planes.originX = 1;
        planes.originY = 2;
        planes.z = {0.3f, 0.0f, 0.0f};
        planes.rhw = {1.0f, 0.0f, 0.0f};
        planes.weight = unitWeight ? AttributePlane{1.0f, 0.0f, 0.0f} : AttributePlane{0.7f, 0.043f, -0.029f};
        planes.minimumWeight = unitWeight ? 0.5f : 0.25f;
        planes.unitWeight = unitWeight;
        planes.readsRhw = false;
        const AttributePlane diffuse[4] = {
            {-0.4f, 0.19f, 0.02f}, {1.7f, -0.23f, 0.05f}, {0.5f, kInf, 0.0f}, {0.3f, 0.04f, 0.061f}};
        planes.perspectiveCount = 4;
        for (unsigned c = 0; c < 4; ++c) {
            planes.perspective[c] = diffuse[c];
            planes.perspectiveComponent[c] = uint8_t(kVaryingDiffuse * 4 + c);
        }
        std::vector<RasterQuad> raster;
        for (int32_t qy = 0; qy < int32_t(kSize); qy += 2) {
            for (int32_t qx = 0; qx < int32_t(kSize); qx += 2) {
                const unsigned n = unsigned(qx + qy * 8);
                if (n % 11 == 5) continue;  // a gap: the next quad is not adjacent
                raster.push_back({qx, qy, n % 7 == 3 ? 0x6u : 0xFu});
            }
        }
        for (const Variant& v : kVariants) {
            Scene pairs(v.format, v.blend, v.depthTest), single(v.format, v.blend, v.depthTest),
                general(v.format, v.blend, v.depthTest);
            std::atomic<uint64_t> counts[3] = {{0}, {0}, {0}};
            Scene* const scenes[3] = {&pairs, &single, &general};
            for (unsigned k = 0; k < 3; ++k) {
                for (unsigned i = 0; i < kSize * kSize / 2; ++i) scenes[k]->depth[i] = 0.75f;
                scenes[k]->setup.occlusionSamples = &counts[k];
            }
            UseFillQuadPairs(true);
            ShadeTriangleQuads(pairs.setup, planes, MergePrimitive{}, raster.data(), unsigned(raster.size()));
            UseFillQuadPairs(false);
            ShadeTriangleQuads(single.setup, planes, MergePrimitive{}, raster.data(), unsigned(raster.size()));
            DrawGeneral(general, planes, raster);
            const std::string where = "unitWeight " + std::to_string(unitWeight) + ", depth " +
                                      std::to_string(v.depthTest) + ", AVX2 " + std::to_string(pairsAvailable);
            EXPECT_EQ(pairs.color, single.color) << where;
            EXPECT_EQ(single.color, general.color) << where;
            EXPECT_EQ(0, std::memcmp(pairs.depth.data(), general.depth.data(), pairs.depth.size() * 4)) << where;
            EXPECT_EQ(counts[0].load(), counts[2].load()) << where;
            EXPECT_EQ(counts[1].load(), counts[2].load()) << where;
            EXPECT_GT(counts[0].load(), 0u) << where;
        }
    }
    UseFillQuadPairs(true);
}

// Occlusion queries count the same pixels on both paths.
TEST(DiffuseFillPath, CountsPassedPixels) {
    const Batch batch = AwkwardBatch();
    for (const Variant& v : kVariants) {
        Scene fused(v.format, v.blend, v.depthTest), general(v.format, v.blend, v.depthTest);
        std::atomic<uint64_t> fusedCount{0}, generalCount{0};
        fused.setup.occlusionSamples = &fusedCount;
        general.setup.occlusionSamples = &generalCount;
        const unsigned count = unsigned(batch.quads.size());
        ShadeQuads(fused.setup, MergePrimitive{}, batch.quads.data(), batch.x.data(), batch.y.data(),
                   batch.coverage.data(), count);
        ShadeQuadsGeneral(general.setup, MergePrimitive{}, batch.quads.data(), batch.x.data(), batch.y.data(),
                          batch.coverage.data(), count);
        EXPECT_EQ(fusedCount.load(), generalCount.load());
        EXPECT_GT(fusedCount.load(), 0u);
    }
}

// D3DRS_SPECULARENABLE and the merger's fog on the triangle form of the
// path (geometry_lit's and scene's untextured states): table fog LINEAR,
// EXP and EXP2 from z or w, LINEAR with FOGSTART == FOGEND, vertex fog with
// and without an interpolated factor, each with the specular add on and
// off, against InterpolateQuad + the general path bit for bit.
std::vector<FogCase> FogCases() {
    const PixelFogState vertex = VertexFog();
    return {
        {"no fog", PixelFogState{}, false},
        {"linear z", TableFog(D3DFOG_LINEAR, false, 0.25f, 0.4f, 1.0f), false},
        {"linear w", TableFog(D3DFOG_LINEAR, true, 2.0f, 6.0f, 1.0f), false},
        {"linear z, start == end", TableFog(D3DFOG_LINEAR, false, 0.3f, 0.3f, 1.0f), false},
        {"exp z", TableFog(D3DFOG_EXP, false, 0.0f, 1.0f, 3.0f), false},
        {"exp2 w", TableFog(D3DFOG_EXP2, true, 0.0f, 1.0f, 0.3f), false},
        {"exp2 z", TableFog(D3DFOG_EXP2, false, 0.0f, 1.0f, 4.0f), false},
        {"vertex", vertex, true},
        {"vertex, no factor interpolated", vertex, false},
    };
}

// Diffuse, specular and fog planes; rhw is 0 everywhere in the
// rhwThroughZero form (w = 1 / rhw, 0 where rhw is 0). slotOrder: the
// planes in SetupTriangleInterpolants' order (diffuse x, y, z, w, then
// specular), else interleaved (the path's search for them).
TriangleInterpolants SpecularFogPlanes(bool unitWeight, bool factorVarying, bool rhwThroughZero,
                                       bool slotOrder = false) {
    TriangleInterpolants planes{};
    planes.originX = 3;
    planes.originY = 5;
    planes.z = {0.3f, 0.011f, -0.007f};
    planes.rhw = rhwThroughZero ? AttributePlane{0.0f, 0.0f, 0.0f} : AttributePlane{0.4f, -0.02f, 0.015f};
    planes.weight = unitWeight ? AttributePlane{1.0f, 0.0f, 0.0f} : AttributePlane{0.9f, -0.031f, 0.017f};
    planes.minimumWeight = unitWeight ? 0.5f : 0.2f;
    planes.unitWeight = unitWeight;
    planes.readsRhw = true;
    const AttributePlane diffuse[4] = {
        {0.2f, 0.07f, -0.01f}, {1.2f, -0.09f, 0.03f}, {-0.1f, 0.013f, 0.05f}, {0.6f, -0.02f, 0.041f}};
    const AttributePlane specular[4] = {
        {0.3f, 0.05f, -0.02f}, {0.8f, 0.04f, 0.01f}, {-0.2f, 0.06f, 0.03f}, {0.5f, 0.0f, 0.0f}};
    const AttributePlane fog[4] = {{0.9f, -0.08f, 0.03f}, {0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}};
    for (unsigned c = 0; c < 4; ++c) {
        const unsigned at = slotOrder ? c + 4 : 2 * c;
        planes.perspective[at] = specular[c];
        planes.perspectiveComponent[at] = uint8_t(kVaryingSpecular * 4 + c);
        planes.perspective[slotOrder ? c : at + 1] = diffuse[c];
        planes.perspectiveComponent[slotOrder ? c : at + 1] = uint8_t(kVaryingDiffuse * 4 + c);
    }
    planes.perspectiveCount = 8;
    if (factorVarying) {
        for (unsigned c = 0; c < 4; ++c) {
            planes.perspective[planes.perspectiveCount] = fog[c];
            planes.perspectiveComponent[planes.perspectiveCount++] = uint8_t(kVaryingFog * 4 + c);
        }
    }
    return planes;
}

void SetSpecularAndFog(Scene& scene, bool specular, const FogCase& fog) {
    PixelPipelineSetup& setup = scene.setup;
    setup.specularEnable = specular;
    if (specular) setup.layout.activeVaryings |= 1u << kVaryingSpecular;
    if (fog.factorVarying) setup.layout.activeVaryings |= 1u << kVaryingFog;
    setup.merger.fog = MakePixelFogSetup(fog.state);
    setup.fill = ChooseFillPath(setup);
}

std::vector<RasterQuad> AllQuads() {
    std::vector<RasterQuad> raster;
    for (int32_t qy = 0; qy < int32_t(kSize); qy += 2)
        for (int32_t qx = 0; qx < int32_t(kSize); qx += 2)
            raster.push_back({qx, qy, uint32_t(1 + (qx * 3 + qy * 5) % 15)});
    raster.push_back({2, 6, 15});  // a quad drawn twice (depth and blending see the first)
    return raster;
}

TEST(DiffuseFillPath, SpecularAndFogMatchInterpolatedGeneralPath) {
    const std::vector<RasterQuad> raster = AllQuads();
    for (const FogCase& fog : FogCases()) {
        for (unsigned form = 0; form < 16; ++form) {
            const bool unitWeight = form & 1, specular = (form >> 1) & 1, rhwThroughZero = (form >> 2) & 1;
            const bool slotOrder = (form >> 3) & 1;
            const TriangleInterpolants planes =
                SpecularFogPlanes(unitWeight, fog.factorVarying, rhwThroughZero, slotOrder);
            for (const Variant& v : kVariants) {
                Scene fused(v.format, v.blend, v.depthTest), general(v.format, v.blend, v.depthTest);
                SetSpecularAndFog(fused, specular, fog);
                SetSpecularAndFog(general, specular, fog);
                // Half the forms count for an occlusion query (the loop's
                // test branch without a depth test).
                const bool counting = (form & 4) == 0;
                std::atomic<uint64_t> fusedCount{0}, generalCount{0};
                if (counting) {
                    fused.setup.occlusionSamples = &fusedCount;
                    general.setup.occlusionSamples = &generalCount;
                }
                const std::string where = std::string(fog.name) + ", form " + std::to_string(form) + ", format " +
                                          std::to_string(v.format) + ", blend " + std::to_string(v.blend) +
                                          ", depth " + std::to_string(v.depthTest);
                ASSERT_EQ(fused.setup.fill.stages, FillStages::Diffuse) << where;
                uint64_t passed = 0;
                ASSERT_TRUE(ShadeDiffuseFillRasterQuads(fused.setup.fill.merge, fused.setup, planes, MergePrimitive{},
                                                        raster.data(), unsigned(raster.size()), &passed))
                    << where;
                DrawGeneral(general, planes, raster);
                EXPECT_EQ(fused.color, general.color) << where;
                EXPECT_EQ(0, std::memcmp(fused.depth.data(), general.depth.data(), fused.depth.size() * 4))
                    << where;
                if (counting) {
                    EXPECT_EQ(passed, generalCount.load()) << where;
                }
            }
        }
    }
}

// A batch of one quad (the pixel-sized triangles of a dense mesh) takes its
// own form, which evaluates the planes where it reads them: quad by quad,
// the same image and count as the general path's one batch.
TEST(DiffuseFillPath, OneQuadBatchesMatchInterpolatedGeneralPath) {
    const std::vector<RasterQuad> raster = AllQuads();
    for (const FogCase& fog : FogCases()) {
        for (unsigned form = 0; form < 16; ++form) {
            const bool unitWeight = form & 1, specular = (form >> 1) & 1, rhwThroughZero = (form >> 2) & 1;
            const bool slotOrder = (form >> 3) & 1;
            const TriangleInterpolants planes =
                SpecularFogPlanes(unitWeight, fog.factorVarying, rhwThroughZero, slotOrder);
            for (const Variant& v : kVariants) {
                Scene fused(v.format, v.blend, v.depthTest), general(v.format, v.blend, v.depthTest);
                SetSpecularAndFog(fused, specular, fog);
                SetSpecularAndFog(general, specular, fog);
                const bool counting = (form & 4) == 0;
                std::atomic<uint64_t> fusedCount{0}, generalCount{0};
                if (counting) {
                    fused.setup.occlusionSamples = &fusedCount;
                    general.setup.occlusionSamples = &generalCount;
                }
                const std::string where = std::string(fog.name) + ", form " + std::to_string(form) + ", format " +
                                          std::to_string(v.format) + ", blend " + std::to_string(v.blend) +
                                          ", depth " + std::to_string(v.depthTest);
                uint64_t passedSum = 0;
                for (const RasterQuad& quad : raster) {
                    uint64_t passed = 0;
                    ASSERT_TRUE(ShadeDiffuseFillRasterQuads(fused.setup.fill.merge, fused.setup, planes,
                                                            MergePrimitive{}, &quad, 1, &passed))
                        << where;
                    passedSum += passed;
                }
                DrawGeneral(general, planes, raster);
                EXPECT_EQ(fused.color, general.color) << where;
                EXPECT_EQ(0, std::memcmp(fused.depth.data(), general.depth.data(), fused.depth.size() * 4))
                    << where;
                if (counting) {
                    EXPECT_EQ(passedSum, generalCount.load()) << where;
                }
            }
        }
    }
}

// Flat specular (constants) is not this path's: it declines the triangle,
// drawing nothing, and ShadeTriangleQuads takes the general path.
TEST(DiffuseFillPath, DeclinesFlatSpecular) {
    TriangleInterpolants planes = SpecularFogPlanes(true, false, false);
    unsigned kept = 0;
    for (unsigned j = 0; j < planes.perspectiveCount; ++j) {
        if (planes.perspectiveComponent[j] / 4 == kVaryingSpecular) {
            planes.constant[planes.constantCount] = 0.5f;
            planes.constantComponent[planes.constantCount++] = planes.perspectiveComponent[j];
            continue;
        }
        planes.perspective[kept] = planes.perspective[j];
        planes.perspectiveComponent[kept++] = planes.perspectiveComponent[j];
    }
    planes.perspectiveCount = kept;
    Scene fused(D3DFMT_A8R8G8B8, false, false), general(D3DFMT_A8R8G8B8, false, false);
    SetSpecularAndFog(fused, true, FogCases()[0]);
    SetSpecularAndFog(general, true, FogCases()[0]);
    const std::vector<uint32_t> before = fused.color;
    const std::vector<RasterQuad> raster = AllQuads();
    uint64_t passed = 0;
    EXPECT_FALSE(ShadeDiffuseFillRasterQuads(fused.setup.fill.merge, fused.setup, planes, MergePrimitive{},
                                             raster.data(), unsigned(raster.size()), &passed));
    EXPECT_EQ(fused.color, before);
    ShadeTriangleQuads(fused.setup, planes, MergePrimitive{}, raster.data(), unsigned(raster.size()));
    DrawGeneral(general, planes, raster);
    EXPECT_EQ(fused.color, general.color);
}

// The D3D9 formulas, computed here, for SPECULARENABLE with LINEAR table
// fog from z written into A8R8G8B8: color = saturate(diffuse), rgb =
// min(1, rgb + saturate(specular)) (the specular add saturates), f =
// saturate((end - z) / (end - start)) (partA2 R-A2.15.9), rgb = f * rgb +
// (1 - f) * FOGCOLOR.rgb, alpha untouched (R-A2.15.4), stored as round(x *
// 255). The fog blend's rounding may differ by one step from this form
// (the pipeline evaluates fog + f * (c - fog)), so bytes may differ by 1.
TEST(DiffuseFillPath, SpecularAndLinearFogFollowTheFormulas) {
    const FogCase linear{"linear z", TableFog(D3DFOG_LINEAR, false, 0.25f, 0.4f, 1.0f), false};
    const TriangleInterpolants planes = SpecularFogPlanes(true, false, false);
    Scene scene(D3DFMT_A8R8G8B8, false, false);
    SetSpecularAndFog(scene, true, linear);
    const std::vector<RasterQuad> raster = AllQuads();
    ShadeTriangleQuads(scene.setup, planes, MergePrimitive{}, raster.data(), unsigned(raster.size()));
    const float fogColor[3] = {1.0f, float(0x80) / 255.0f, float(0x20) / 255.0f};
    const auto plane = [&](unsigned component, float x, float y) {
        for (unsigned j = 0; j < planes.perspectiveCount; ++j) {
            if (planes.perspectiveComponent[j] == component) {
                const AttributePlane& p = planes.perspective[j];
                return p.atOrigin + p.ddx * (x - float(planes.originX)) + p.ddy * (y - float(planes.originY));
            }
        }
        return 0.0f;
    };
    for (const RasterQuad& quad : raster) {
        for (unsigned i = 0; i < 4; ++i) {
            if (!((quad.coverage >> i) & 1u)) continue;
            const float x = float(quad.x) + float(i & 1), y = float(quad.y) + float(i >> 1);
            const float z = planes.z.atOrigin + planes.z.ddx * (x - 3.0f) + planes.z.ddy * (y - 5.0f);
            const float f = Saturate((0.4f - z) / (0.4f - 0.25f));
            const uint32_t pixel = scene.color[unsigned(y) * kSize + unsigned(x)];
            const unsigned shifts[3] = {16, 8, 0};
            for (unsigned c = 0; c < 3; ++c) {
                float value = Saturate(plane(kVaryingDiffuse * 4 + c, x, y));
                value = std::min(1.0f, value + Saturate(plane(kVaryingSpecular * 4 + c, x, y)));
                value = f * value + (1.0f - f) * fogColor[c];
                const int expected = int(Unorm8(Saturate(value)));
                const int actual = int((pixel >> shifts[c]) & 0xFFu);
                EXPECT_LE(std::abs(actual - expected), 1) << "pixel " << x << "," << y << " channel " << c;
            }
            EXPECT_EQ(pixel >> 24, Unorm8(Saturate(plane(kVaryingDiffuse * 4 + 3, x, y))));
        }
    }
}

}  // namespace
}  // namespace soft9
