// The pixel pipeline's fused pixel-shader path for triangles
// (core/render/pixel_pipeline_shader_fill): the shader's inputs evaluated
// from the triangle's planes straight into the shader batch, oC0 merged by
// the fused merge. Each case draws a triangle's raster quads with
// ShadeTriangleQuads (the fused path) and, on a second copy of the frame
// buffer, with InterpolateQuad per quad followed by ShadeQuadsGeneral (the
// general pipeline: RunPixelShaderQuads and MergeQuad); the frame buffers,
// depth buffers and occlusion counts must be equal bit for bit. Shaders:
// ps_2_0 per-pixel lighting with three texld (bench/shader_ps20's), one that
// makes NaN, infinities, -0 and values outside 0..1, ps_3_0 with vPos,
// vFace, texkill and an input with no varying (NORMAL), ps_1_1 (saturated
// r0), one that turns one-ulp input differences into color differences.
// Planes with and without a perspective weight, Gouraud and flat
// (constant) colors; targets A8R8G8B8 and X8R8G8B8, written or blended
// (SRCALPHA / INVSRCALPHA, and ONE / INVSRCALPHA for alpha), with and
// without a depth test and an occlusion count; the merger's fog (table fog
// LINEAR, EXP, EXP2 from z or w, vertex fog with and without an
// interpolated factor) on the shader's color; partial quads, an uncovered
// quad, a quad drawn twice and batches that are not a multiple of four
// quads. The default run uses the shader JIT where the build has it; the
// interpreter-only ctest run (SOFT9_SHADER_JIT=0) runs the same cases in
// the interpreter.
#include "core/render/pixel_pipeline.h"
#include "core/render/pixel_pipeline_fill_merge.h"
#include "core/render/pixel_pipeline_shader_fill.h"
#include "core/shader/shader_bytecode.h"
#include "core/shader/shader_program.h"

#include <d3dx9.h>

#include "fill_path_test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace soft9 {
namespace {

using namespace fill_path_test;

constexpr unsigned kSize = 16;  // the target is kSize x kSize pixels
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

std::shared_ptr<const ShaderProgram> AssembleProgramOnce(const char* source) {
    ID3DXBuffer* code = nullptr;
    ID3DXBuffer* errors = nullptr;
    const HRESULT hr = D3DXAssembleShader(source, UINT(std::strlen(source)), nullptr, nullptr, 0, &code, &errors);
    std::shared_ptr<const ShaderProgram> program;
    if (SUCCEEDED(hr) && code) {
        const DWORD* tokens = static_cast<const DWORD*>(code->GetBufferPointer());
        ParsedShader parsed;
        std::string error;
        if (ParseShaderBytecode(tokens, code->GetBufferSize() / sizeof(DWORD), &parsed, &error))
            program = BuildShaderProgram(parsed, &error);
        EXPECT_TRUE(program) << error << "\n" << source;
    } else {
        ADD_FAILURE() << "does not assemble: "
                      << (errors ? static_cast<const char*>(errors->GetBufferPointer()) : "(no message)") << "\n"
                      << source;
    }
    if (code) code->Release();
    if (errors) errors->Release();
    return program;
}

// One program per listing for the whole test: the JIT compiles a program
// once, on its first run.
std::shared_ptr<const ShaderProgram> AssembleProgram(const char* source) {
    static std::map<std::string, std::shared_ptr<const ShaderProgram>> programs;
    std::shared_ptr<const ShaderProgram>& program = programs[source];
    if (!program) program = AssembleProgramOnce(source);
    return program;
}

struct ShaderCase {
    const char* name;
    const char* source;
};

const ShaderCase kShaders[] = {
    // bench/shader_ps20's per-pixel lighting.
    {"lighting",
     "ps_2_0\n"
     "dcl t0.xy\n"
     "dcl t1.xyz\n"
     "dcl_2d s0\n"
     "dcl_2d s1\n"
     "dcl_2d s2\n"
     "def c3, 2, -1, 0, 1\n"
     "texld r0, t0, s0\n"
     "texld r1, t0, s1\n"
     "texld r2, t0, s2\n"
     "mad r0.xyz, r0, c3.x, c3.y\n"
     "nrm r3.xyz, r0\n"
     "add r4.xyz, c0, -t1\n"
     "nrm r5.xyz, r4\n"
     "add r6.xyz, c1, -t1\n"
     "nrm r7.xyz, r6\n"
     "add r8.xyz, r5, r7\n"
     "nrm r9.xyz, r8\n"
     "dp3_sat r10.x, r3, r5\n"
     "dp3_sat r10.y, r3, r9\n"
     "pow r10.z, r10.y, c4.x\n"
     "mul r1.xyz, r1, r2\n"
     "mul r1.xyz, r1, c2\n"
     "mul r1.xyz, r1, r10.x\n"
     "mad r1.xyz, c5, r10.z, r1\n"
     "mov r1.w, c3.w\n"
     "mov oC0, r1\n"},
    // Values outside 0..1: 1 / x of a coordinate through 0 (infinities),
    // 0 * infinity (NaN), negative colors (-0 among them) and the diffuse
    // color (flat: constants) scaled past 1.
    {"awkward values",
     "ps_2_0\n"
     "dcl v0\n"
     "dcl t0.xy\n"
     "dcl t2\n"
     "dcl_2d s0\n"
     "def c0, 3, -2, 0, 0.5\n"
     "texld r0, t0, s0\n"
     "rcp r1.x, t2.x\n"
     "mul r1.y, r1.x, c0.z\n"
     "mad r2, v0, c0.x, -t2\n"
     "mul r2.x, r2.x, r1.x\n"
     "add r2.y, r2.y, r1.y\n"
     "mul r2.z, r0.z, c0.y\n"
     "mul r2.w, r2.w, r0.w\n"
     "mov oC0, r2\n"},
    // Inputs amplified: the fraction of 65536 x and 4096 x the coordinates,
    // so that a difference of one ulp in an input changes the 8-bit color;
    // 1 / x of the diffuse color (flat: the constants, NaN among them).
    {"amplified inputs",
     "ps_2_0\n"
     "dcl v0\n"
     "dcl t0\n"
     "dcl t3.xy\n"
     "def c0, 65536, 4096, 0.5, 1\n"
     "mul r0, t0, c0.x\n"
     "frc r0, r0\n"
     "mul r1.xy, t3, c0.y\n"
     "frc r1.xy, r1\n"
     "rcp r2.x, v0.x\n"
     "mov r3.x, r0.x\n"
     "add r3.y, r0.y, r1.x\n"
     "mad r3.z, r0.z, c0.z, r1.y\n"
     "mad r3.w, r2.x, c0.z, r0.w\n"
     "mov oC0, r3\n"},
    // ps_3_0: vPos, vFace, texkill, an input no varying carries (reads 0).
    {"ps_3_0 position, face, texkill",
     "ps_3_0\n"
     "dcl_texcoord0 v0.xy\n"
     "dcl_color0 v1\n"
     "dcl_normal v2.xyz\n"
     "dcl vPos.xy\n"
     "dcl vFace\n"
     "dcl_2d s0\n"
     "def c0, 0.0625, 0.5, -0.3, 1\n"
     "def c1, 0.25, 0, 0, 0\n"
     "texld r0, v0, s0\n"
     "mul r1.xy, vPos, c0.x\n"
     "add r2, v0.xxxx, c0.z\n"
     "texkill r2\n"
     "cmp r1.z, vFace, c0.y, c0.w\n"
     "add r1.w, v1.w, v2.x\n"
     "mad r1.xyz, r0, c1.x, r1\n"
     "mul r1.xyz, r1, v1\n"
     "mov oC0, r1\n"},
    // ps_1_1: r0 saturated as it leaves the shader.
    {"ps_1_1",
     "ps_1_1\n"
     "tex t0\n"
     "mul r0, t0, v0\n"
     "add r0.rgb, r0, r0\n"},
};

// A mip-mapped A8R8G8B8 texture with varied texels.
struct Texture {
    std::vector<uint32_t> texels;  // 8x8, 4x4, 2x2, 1x1 levels, one after the other
    TextureView view;

    Texture() {
        uint32_t seed = 777;
        texels.resize(64 + 16 + 4 + 1);
        for (uint32_t& texel : texels) texel = seed = seed * 1664525u + 1013904223u;
        view.format = D3DFMT_A8R8G8B8;
        view.levelCount = 4;
        size_t offset = 0;
        for (unsigned level = 0, size = 8; level < 4; ++level, size /= 2) {
            view.levels[0][level] = {reinterpret_cast<const uint8_t*>(texels.data() + offset), size * 4, 0, size,
                                     size, 1};
            offset += size * size;
        }
    }
};

// A frame buffer, its depth buffer and the pipeline setup that draws into
// it with the shader.
struct Scene {
    Texture texture;
    std::shared_ptr<const ShaderProgram> program;
    float constants[8][4] = {{0.5f, 0.3f, 1.0f, 0}, {0, 0, 2.0f, 0},  {1.0f, 0.9f, 0.8f, 1}, {0, 0, 0, 0},
                             {16.0f, 0, 0, 0},      {0.6f, 0.6f, 0.6f, 1}, {0, 0, 0, 0},     {0, 0, 0, 0}};
    int integers[16][4] = {};
    BOOL booleans[16] = {};
    std::vector<uint32_t> color = std::vector<uint32_t>(kSize * kSize);
    std::vector<float> depth = std::vector<float>(kSize * kSize);
    PixelPipelineSetup setup;

    Scene(const ShaderCase& shader, D3DFORMAT format, bool blend, bool depthTest, bool alphaOne = false,
          DWORD cullMode = D3DCULL_CCW) {
        for (unsigned i = 0; i < color.size(); ++i) color[i] = 0x01000000u * (i * 37u % 256u) + i * 0x00010203u * 7u;
        for (unsigned i = 0; i < depth.size(); ++i) depth[i] = (i % 3 == 0) ? 0.25f : 0.75f;
        program = AssembleProgram(shader.source);
        if (!program) return;
        LinkPixelShaderInputs(*program, &setup.shader);
        setup.shader.constants.f = constants;
        setup.shader.constants.fCount = 8;
        setup.shader.constants.i = integers;
        setup.shader.constants.b = booleans;
        setup.shader.cullMode = cullMode;
        const ShaderInterface& io = InterfaceOf(*program);
        for (unsigned s = 0; s < 16; ++s) {
            if (!((io.samplerMask >> s) & 1u)) continue;
            setup.shaderSampling[s].texture = texture.view;
            SamplerStates sampler;
            sampler.magFilter = sampler.minFilter = sampler.mipFilter = D3DTEXF_LINEAR;
            sampler.maxMipLevel = 0;
            EXPECT_TRUE(BuildSamplerSetup(setup.shaderSampling[s].texture, sampler, &setup.shaderSampling[s].sampler));
            setup.shader.samplers[s] = &setup.shaderSampling[s].sampler;
        }
        setup.layout.activeVaryings = setup.shader.readVaryings;
        setup.clip = {0, 0, int32_t(kSize), int32_t(kSize)};
        OutputMergerTargets targets;
        targets.color[0] = {reinterpret_cast<uint8_t*>(color.data()), kSize * 4, kSize, kSize, format};
        DepthStencilSurfaceView depthView{reinterpret_cast<uint8_t*>(depth.data()), kSize * 4, kSize, kSize,
                                          D3DFMT_D32F_LOCKABLE};
        if (depthTest) targets.depthStencil = &depthView;
        EXPECT_TRUE(BuildOutputMergerSetup(FillRenderStates(blend, depthTest, alphaOne).data(), targets,
                                           OutputMergerDrawInputs{}, &setup.merger));
        setup.fill = ChooseFillPath(setup);
    }
};

// A triangle's planes for every component of the slots the shader reads:
// the diffuse color as planes (Gouraud) or constants (flat, as
// D3DSHADE_FLAT gives), the other slots as planes; q = 1 or a perspective
// weight.
TriangleInterpolants Planes(uint32_t slots, bool unitWeight, bool flat, unsigned variant) {
    TriangleInterpolants planes{};
    planes.originX = 3;
    planes.originY = 5;
    planes.z = {0.3f, 0.011f, -0.007f};
    planes.rhw = {1.0f, 0.0f, 0.0f};
    planes.weight = unitWeight ? AttributePlane{1.0f, 0.0f, 0.0f} : AttributePlane{0.9f, -0.031f, 0.017f};
    planes.minimumWeight = unitWeight ? 0.5f : 0.2f;
    planes.unitWeight = unitWeight;
    planes.readsRhw = false;
    const float flatDiffuse[2][4] = {{-0.0f, kNaN, 1.5f, 0.8f}, {0.75f, 0.5f, -0.25f, 2.0f}};
    for (unsigned slot = 0; slot < kVaryingCount; ++slot) {
        if (!((slots >> slot) & 1u)) continue;
        for (unsigned c = 0; c < 4; ++c) {
            const uint8_t component = uint8_t(slot * 4 + c);
            if (flat && slot == kVaryingDiffuse) {
                planes.constant[planes.constantCount] = flatDiffuse[variant % 2][c];
                planes.constantComponent[planes.constantCount++] = component;
                continue;
            }
            // Gradients from magnification to a few texels per pixel, so
            // the LOD varies; one coordinate crosses 0 over the target.
            const float scale = variant % 2 ? 0.7f : 0.09f;
            const float s = float(slot * 4 + c);
            const AttributePlane plane = c == 0   ? AttributePlane{-0.3f + 0.1f * s, scale, 0.011f * s}
                                         : c == 1 ? AttributePlane{5.1f - s, -0.013f, scale * 0.8f}
                                         : c == 2 ? AttributePlane{-0.2f, 0.037f, 0.021f}
                                                  : AttributePlane{1.0f + 0.05f * s, -0.02f, 0.03f};
            planes.perspective[planes.perspectiveCount] = plane;
            planes.perspectiveComponent[planes.perspectiveCount++] = component;
        }
    }
    return planes;
}

std::vector<RasterQuad> RasterQuads() {
    std::vector<RasterQuad> raster;
    for (int32_t qy = 0; qy < int32_t(kSize); qy += 2)
        for (int32_t qx = 0; qx < int32_t(kSize); qx += 2)
            raster.push_back({qx, qy, uint32_t(1 + (qx * 3 + qy * 5) % 15)});
    raster.push_back({4, 4, 0});   // an uncovered quad draws nothing
    raster.push_back({2, 6, 15});  // a quad drawn twice (depth and blending see the first)
    return raster;                 // 66 quads: the last batch of four has two
}

// The general pipeline's result for the same quads.
void DrawGeneral(Scene& scene, const TriangleInterpolants& planes, const RasterQuad* raster, unsigned count,
                 const MergePrimitive& primitive) {
    std::vector<QuadInterpolants> quads;
    std::vector<int32_t> x, y;
    std::vector<uint32_t> coverage;
    for (unsigned i = 0; i < count; ++i) {
        QuadInterpolants interpolated{};
        InterpolateQuad(planes, raster[i].x, raster[i].y, &interpolated);
        quads.push_back(interpolated);
        x.push_back(raster[i].x);
        y.push_back(raster[i].y);
        coverage.push_back(raster[i].coverage);
    }
    // ShadeTriangleQuads' general form hands over at most kRasterQuadBatch.
    for (unsigned first = 0; first < count; first += kRasterQuadBatch) {
        const unsigned n = std::min(kRasterQuadBatch, count - first);
        ShadeQuadsGeneral(scene.setup, primitive, quads.data() + first, x.data() + first, y.data() + first,
                          coverage.data() + first, n);
    }
}

// The fused path itself (ShadeTriangleQuads would fall back to the general
// one where it declines), with ShadeTriangleQuads' occlusion count.
void DrawFused(Scene& scene, const TriangleInterpolants& planes, const RasterQuad* raster, unsigned count,
               const MergePrimitive& primitive) {
    for (unsigned first = 0; first < count; first += kRasterQuadBatch) {
        uint64_t passed = 0;
        EXPECT_TRUE(ShadeShaderFillRasterQuads(scene.setup.fill.merge, scene.setup, planes, primitive, raster + first,
                                               std::min(kRasterQuadBatch, count - first), &passed));
        if (scene.setup.occlusionSamples) scene.setup.occlusionSamples->fetch_add(passed);
    }
}

struct Target {
    D3DFORMAT format;
    bool blend, depthTest, count;
    bool alphaOne = false;
};

const Target kTargets[] = {
    {D3DFMT_A8R8G8B8, false, false, false},      {D3DFMT_X8R8G8B8, false, false, false},
    {D3DFMT_A8R8G8B8, true, false, false},       {D3DFMT_X8R8G8B8, true, false, true},
    {D3DFMT_A8R8G8B8, true, true, true},         {D3DFMT_X8R8G8B8, false, true, false},
    {D3DFMT_A8R8G8B8, false, true, true},        {D3DFMT_A8R8G8B8, true, false, false, true},
    {D3DFMT_A8R8G8B8, true, true, true, true},
};

TEST(PixelShaderFillPath, TakenForTheStatesItCovers) {
    for (const ShaderCase& shader : kShaders) {
        for (const Target& target : kTargets) {
            auto scene = std::make_unique<Scene>(shader, target.format, target.blend, target.depthTest,
                                                 target.alphaOne);
            ASSERT_TRUE(scene->program) << shader.name;
            EXPECT_TRUE(ShaderFillApplies(scene->setup)) << shader.name;
            EXPECT_EQ(scene->setup.fill.stages, FillStages::Shader) << shader.name;
            EXPECT_EQ(scene->setup.fill.merge, FillMergePathOf(scene->setup.merger)) << shader.name;
            EXPECT_EQ(scene->setup.fill.interpolatedDiffuse, FillMergePath::None) << shader.name;
        }
    }
}

TEST(PixelShaderFillPath, NotTakenForOtherStates) {
    const auto fresh = [] { return std::make_unique<Scene>(kShaders[0], D3DFMT_A8R8G8B8, true, false); };
    const auto chosen = [](Scene& scene) { return ChooseFillPath(scene.setup).stages; };
    auto alphaTest = fresh();
    alphaTest->setup.merger.alphaTest.enabled = true;
    EXPECT_EQ(chosen(*alphaTest), FillStages::None);
    auto partialMask = fresh();
    partialMask->setup.merger.targets[0].writeMask = 0x7;
    EXPECT_EQ(chosen(*partialMask), FillStages::None);
    auto wBuffer = fresh();
    wBuffer->setup.merger.compareW = true;
    EXPECT_EQ(chosen(*wBuffer), FillStages::None);
    auto twoTargets = fresh();
    twoTargets->setup.merger.targetCount = 2;
    twoTargets->setup.merger.targets[1] = twoTargets->setup.merger.targets[0];
    twoTargets->setup.merger.blend[1] = twoTargets->setup.merger.blend[0];
    EXPECT_EQ(chosen(*twoTargets), FillStages::None);
    // The merger's fog is the path's (TriangleQuadsWithFogMatchGeneralPath).
    auto fog = fresh();
    PixelFogState fogState;
    fogState.fogEnable = true;
    fogState.tableMode = D3DFOG_LINEAR;
    fogState.start = 0.0f;
    fogState.end = 1.0f;
    fog->setup.merger.fog = MakePixelFogSetup(fogState);
    ASSERT_NE(fog->setup.merger.fog.kind, PixelFogKind::None);
    EXPECT_EQ(chosen(*fog), FillStages::Shader);
    // oDepth: the general path's.
    const ShaderCase depthShader{"oDepth",
                                 "ps_2_0\n"
                                 "dcl t0\n"
                                 "mov oC0, t0\n"
                                 "mov oDepth, t0.x\n"};
    auto writesDepth = std::make_unique<Scene>(depthShader, D3DFMT_A8R8G8B8, false, true);
    ASSERT_TRUE(writesDepth->program);
    EXPECT_FALSE(ShaderFillApplies(writesDepth->setup));
    EXPECT_EQ(chosen(*writesDepth), FillStages::None);
    // A planes set without a component the shader declares: declined per
    // triangle, nothing drawn.
    auto missing = fresh();
    const TriangleInterpolants planes = Planes(1u << kVaryingTexCoord0, true, false, 0);  // no t1
    const std::vector<RasterQuad> raster = RasterQuads();
    const std::vector<uint32_t> before = missing->color;
    uint64_t passed = 0;
    EXPECT_FALSE(ShadeShaderFillRasterQuads(missing->setup.fill.merge, missing->setup, planes, MergePrimitive{},
                                            raster.data(), unsigned(raster.size()), &passed));
    EXPECT_EQ(missing->color, before);
}

// The fused path against InterpolateQuad + the general path, every shader,
// target, weight and diffuse form, both windings.
TEST(PixelShaderFillPath, TriangleQuadsMatchInterpolatedGeneralPath) {
    const std::vector<RasterQuad> raster = RasterQuads();
    for (const ShaderCase& shader : kShaders) {
        for (const Target& target : kTargets) {
            for (unsigned variant = 0; variant < 16; ++variant) {
                const bool unitWeight = variant & 1, flat = (variant >> 1) & 1;
                MergePrimitive primitive;
                primitive.counterClockwise = (variant >> 3) & 1;
                const DWORD cull = (variant >> 2) & 1 ? D3DCULL_CW : D3DCULL_CCW;
                auto fused = std::make_unique<Scene>(shader, target.format, target.blend, target.depthTest,
                                                     target.alphaOne, cull);
                auto general = std::make_unique<Scene>(shader, target.format, target.blend, target.depthTest,
                                                       target.alphaOne, cull);
                ASSERT_TRUE(fused->program) << shader.name;
                ASSERT_EQ(fused->setup.fill.stages, FillStages::Shader) << shader.name;
                const TriangleInterpolants planes =
                    Planes(fused->setup.layout.activeVaryings, unitWeight, flat, variant >> 2);
                std::atomic<uint64_t> fusedCount{0}, generalCount{0};
                if (target.count) {
                    fused->setup.occlusionSamples = &fusedCount;
                    general->setup.occlusionSamples = &generalCount;
                }
                const std::vector<uint32_t> before = fused->color;
                // The whole list (a last batch of two quads), then batches of
                // one to three quads.
                const unsigned counts[] = {unsigned(raster.size()), 1, 2, 3};
                const RasterQuad* from = raster.data();
                for (unsigned count : counts) {
                    DrawFused(*fused, planes, from, count, primitive);
                    DrawGeneral(*general, planes, from, count, primitive);
                    from += 5;
                }
                const std::string where = std::string(shader.name) + ", variant " + std::to_string(variant) +
                                          ", format " + std::to_string(target.format) + ", blend " +
                                          std::to_string(target.blend) + ", depth " +
                                          std::to_string(target.depthTest) + ", alpha one " +
                                          std::to_string(target.alphaOne);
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
}

// The merger's fog on the shader's color (not saturated for ps_2_0 and
// ps_3_0, saturated as it leaves a ps_1_1 shader), against InterpolateQuad
// + the general path, bit for bit.
std::vector<FogCase> FogCases() {
    const PixelFogState vertex = VertexFog();
    return {
        {"linear from z", TableFog(D3DFOG_LINEAR, false, 0.1f, 0.6f, 1.0f), false},
        {"exp from z", TableFog(D3DFOG_EXP, false, 0.0f, 1.0f, 2.5f), false},
        {"exp2 from w", TableFog(D3DFOG_EXP2, true, 0.0f, 1.0f, 0.7f), false},
        {"linear from w", TableFog(D3DFOG_LINEAR, true, 0.5f, 2.0f, 1.0f), false},
        {"linear, start = end", TableFog(D3DFOG_LINEAR, false, 0.35f, 0.35f, 1.0f), false},
        {"vertex fog, factor interpolated", vertex, true},
        {"vertex fog, no factor", vertex, false},
    };
}

TEST(PixelShaderFillPath, TriangleQuadsWithFogMatchGeneralPath) {
    const std::vector<RasterQuad> raster = RasterQuads();
    const Target targets[] = {{D3DFMT_A8R8G8B8, false, false, false}, {D3DFMT_X8R8G8B8, true, true, true},
                              {D3DFMT_A8R8G8B8, true, false, false, true}};
    for (const ShaderCase& shader : kShaders) {
        for (const FogCase& fog : FogCases()) {
            for (const Target& target : targets) {
                for (unsigned variant = 0; variant < 8; ++variant) {
                    const bool unitWeight = variant & 1, flat = (variant >> 1) & 1;
                    std::unique_ptr<Scene> scenes[2];
                    for (auto& scene : scenes) {
                        scene = std::make_unique<Scene>(shader, target.format, target.blend, target.depthTest,
                                                        target.alphaOne);
                        ASSERT_TRUE(scene->program) << shader.name;
                        scene->setup.merger.fog = MakePixelFogSetup(fog.state);
                        if (fog.factorVarying) scene->setup.layout.activeVaryings |= 1u << kVaryingFog;
                        scene->setup.fill = ChooseFillPath(scene->setup);
                    }
                    Scene& fused = *scenes[0];
                    Scene& general = *scenes[1];
                    ASSERT_NE(fused.setup.merger.fog.kind, PixelFogKind::None) << fog.name;
                    ASSERT_EQ(fused.setup.fill.stages, FillStages::Shader) << shader.name << ", " << fog.name;
                    TriangleInterpolants planes =
                        Planes(fused.setup.layout.activeVaryings, unitWeight, flat, variant >> 2);
                    // Eye w for table fog from w (MergerReadsEyeW): 1 / rhw.
                    planes.rhw = {0.8f, 0.013f, -0.009f};
                    planes.readsRhw = MergerReadsEyeW(fused.setup);
                    if (fog.factorVarying) {
                        // The factor runs outside 0..1 at some pixels (saturated).
                        for (unsigned j = 0; j < planes.perspectiveCount; ++j) {
                            if (planes.perspectiveComponent[j] == kVaryingFog * 4)
                                planes.perspective[j] = {0.7f, -0.06f, 0.045f};
                        }
                    }
                    std::atomic<uint64_t> fusedCount{0}, generalCount{0};
                    if (target.count) {
                        fused.setup.occlusionSamples = &fusedCount;
                        general.setup.occlusionSamples = &generalCount;
                    }
                    const std::vector<uint32_t> before = fused.color;
                    DrawFused(fused, planes, raster.data(), unsigned(raster.size()), MergePrimitive{});
                    DrawGeneral(general, planes, raster.data(), unsigned(raster.size()), MergePrimitive{});
                    const std::string where = std::string(shader.name) + ", " + fog.name + ", variant " +
                                              std::to_string(variant) + ", format " + std::to_string(target.format) +
                                              ", blend " + std::to_string(target.blend) + ", depth " +
                                              std::to_string(target.depthTest);
                    EXPECT_EQ(fused.color, general.color) << where;
                    EXPECT_NE(fused.color, before) << where;
                    EXPECT_EQ(0, std::memcmp(fused.depth.data(), general.depth.data(), fused.depth.size() * 4))
                        << where;
                    EXPECT_EQ(fusedCount.load(), generalCount.load()) << where;
                }
            }
        }
    }
}

}  // namespace
}  // namespace soft9
