// The shader JIT (core/shader/shader_jit.h) against the interpreter, its
// reference: pixel and vertex programs that cover every instruction the JIT
// compiles, source
// swizzles and modifiers, write masks, _sat, def'd and device constants,
// texld / texldp / texldb / texldl with real textures, texkill, oC0-oC3
// and oDepth, run over batches of random inputs (NaN, infinities, -0 and
// denormals among them) through both paths; the outputs must be the same
// bytes (NaNs made from two NaN operands aside: SameLanes). ps_2_0+ has no co-issue (the IR sets it for ps_1_x only), so there
// is none to cover. The expected values are the interpreter's: what this
// checks is that the two paths agree, the interpreter's own tests check
// the formulas against the reference pages.
#include "core/shader/shader_jit.h"

#include "shader_asm_test_support.h"
#include "shader_pixel_test_support.h"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace soft9 {
namespace {

using shader_test::Build;

std::shared_ptr<const ShaderProgram> Assemble(const std::string& text) {
    const soft9_test::Assembled a = soft9_test::Assemble(text);
    EXPECT_EQ(a.hr, S_OK) << a.errors << "\n" << text;
    if (a.hr != S_OK) return nullptr;
    return Build(a.tokens);
}

// A float drawn from a pool that favours the values where paths part: NaN,
// infinities, signed zeros, denormals, FLT_MAX, 0.5 and 1 (the thresholds of
// cnd / _sat / rcp), or a plain value in [-4, 4].
float RandomFloat(std::mt19937& rng) {
    const float special[] = {std::numeric_limits<float>::quiet_NaN(),
                             std::numeric_limits<float>::infinity(),
                             -std::numeric_limits<float>::infinity(),
                             0.0f,
                             -0.0f,
                             1e-40f,
                             -3e-39f,
                             FLT_MAX,
                             -FLT_MAX,
                             1.0f,
                             -1.0f,
                             0.5f};
    std::uniform_int_distribution<int> pick(0, 99);
    const int k = pick(rng);
    if (k < 12) return special[k];
    return std::uniform_real_distribution<float>(-4.0f, 4.0f)(rng);
}

// Texture coordinates: mostly in [-0.5, 1.5] (every texel, clamp / wrap),
// sometimes a special value.
float RandomCoordinate(std::mt19937& rng) {
    std::uniform_int_distribution<int> pick(0, 99);
    if (pick(rng) < 5) return RandomFloat(rng);
    return std::uniform_real_distribution<float>(-0.5f, 1.5f)(rng);
}

struct Inputs {
    std::vector<LaneVec4> registers;
    float constants[32][4];
    int integers[16][4];
    BOOL booleans[16];
    ShaderBatch batch{};
};

Inputs RandomInputs(const ShaderProgram& program, std::mt19937& rng, bool coordinates, uint32_t laneMask) {
    Inputs in;
    in.registers.resize(std::max<size_t>(InterfaceOf(program).inputs.size(), 1));
    for (LaneVec4& r : in.registers)
        for (auto& component : r.c)
            for (float& v : component) v = coordinates ? RandomCoordinate(rng) : RandomFloat(rng);
    for (auto& c : in.constants)
        for (float& v : c) v = RandomFloat(rng);
    for (auto& i : in.integers)
        for (int& v : i) v = int(rng() % 41) - 20;
    for (BOOL& b : in.booleans) b = rng() & 1;
    in.batch = ShaderBatch{};
    for (unsigned l = 0; l < kShaderLanes; ++l) {
        in.batch.position[0][l] = float(shader_test::PixelX(l));
        in.batch.position[1][l] = float(shader_test::PixelY(l));
        in.batch.face[l] = (rng() & 1) ? 1.0f : -1.0f;
        in.batch.depth[l] = std::uniform_real_distribution<float>(0.0f, 1.0f)(rng);
    }
    in.batch.laneMask = laneMask;
    return in;
}

ShaderConstants ConstantsOf(const Inputs& in) {
    ShaderConstants k;
    k.f = in.constants;
    k.fCount = 32;
    k.i = in.integers;
    k.b = in.booleans;
    return k;
}

// The lanes as bits (and values), for messages.
std::string Bits(const float* f, size_t n) {
    std::string out;
    char text[64];
    for (size_t i = 0; i < n; ++i) {
        uint32_t bits;
        std::memcpy(&bits, &f[i], 4);
        std::snprintf(text, sizeof text, "%s%08x(%g)", i ? " " : "", bits, double(f[i]));
        out += text;
    }
    return out;
}

// The same bytes, but for one thing: where both are NaN they are the same.
// When both operands of an add or a multiply are NaN, x86 returns the one
// in the first operand, and either compiler may swap the operands of a
// commutative operation, so the sign and payload of such a NaN are not
// the program's (D3D9 defines no NaN bits); every other value, NaNs from
// one NaN operand included, must match bit for bit.
::testing::AssertionResult SameLanes(const float* interpreted, const float* jitted, size_t n) {
    for (size_t i = 0; i < n; ++i) {
        if (std::isnan(interpreted[i]) && std::isnan(jitted[i])) continue;
        if (std::memcmp(&interpreted[i], &jitted[i], 4) != 0)
            return ::testing::AssertionFailure() << "lane " << i << "\n  interpreter " << Bits(interpreted, n)
                                                 << "\n  JIT         " << Bits(jitted, n);
    }
    return ::testing::AssertionSuccess();
}

// Runs `program` over `batches` random batches through both paths and
// compares their outputs byte for byte.
// `fileRows`: how many c# the device's file holds (its default, 32, holds
// every one the programs read); 0: no file at all.
void ExpectSamePaths(const std::shared_ptr<const ShaderProgram>& program, const SamplerSetup* const* samplers,
                     bool coordinates = false, unsigned batches = 24, unsigned fileRows = 32) {
    ASSERT_TRUE(program);
    if (!ShaderJitBuiltIn()) GTEST_SKIP() << "built without the shader JIT";
    std::mt19937 rng(1234);
    const uint32_t masks[] = {0xFFFFu, 0x0FFFu, 0x00FFu, 0x000Fu};
    for (unsigned n = 0; n < batches; ++n) {
        const uint32_t mask = masks[n % 4 == 3 ? 1 + (n / 4) % 3 : 0];
        Inputs in = RandomInputs(*program, rng, coordinates, mask);
        ShaderConstants k = ConstantsOf(in);
        k.fCount = fileRows;
        if (!fileRows) k.f = nullptr;
        ShaderBatch interpreted = in.batch, jitted = in.batch;
        interpreted.inputs = jitted.inputs = in.registers.data();
        RunShaderInterpreted(*program, k, samplers, &interpreted);
        ASSERT_TRUE(RunShaderJitted(*program, k, samplers, &jitted)) << "the JIT did not take the program";
        for (unsigned t = 0; t < 4; ++t) {
            for (unsigned c = 0; c < 4; ++c) {
                ASSERT_TRUE(SameLanes(interpreted.color[t].c[c], jitted.color[t].c[c], kShaderLanes))
                    << "batch " << n << " oC" << t << " component " << c;
            }
        }
        ASSERT_TRUE(SameLanes(interpreted.depth, jitted.depth, kShaderLanes)) << "batch " << n << " oDepth";
        ASSERT_EQ(interpreted.killed, jitted.killed) << "batch " << n << " texkill";
    }
}

// The same for a vertex program: 16 vertices (or fewer) through both paths,
// every output compared.
void ExpectSameVertexPaths(const std::shared_ptr<const ShaderProgram>& program, const SamplerSetup* const* samplers,
                           bool coordinates = false, unsigned batches = 24) {
    ASSERT_TRUE(program);
    if (!ShaderJitBuiltIn()) GTEST_SKIP() << "built without the shader JIT";
    std::mt19937 rng(4321);
    const uint32_t masks[] = {0xFFFFu, 0x7FFFu, 0x0007u, 0x0001u};
    const size_t outputs = InterfaceOf(*program).outputs.size();
    for (unsigned n = 0; n < batches; ++n) {
        Inputs in = RandomInputs(*program, rng, coordinates, masks[n % 4 == 3 ? 1 + (n / 4) % 3 : 0]);
        const ShaderConstants k = ConstantsOf(in);
        std::vector<LaneVec4> interpretedOut(std::max<size_t>(outputs, 1)), jittedOut(interpretedOut.size());
        ShaderBatch interpreted = in.batch, jitted = in.batch;
        interpreted.inputs = jitted.inputs = in.registers.data();
        interpreted.outputs = interpretedOut.data();
        jitted.outputs = jittedOut.data();
        RunShaderInterpreted(*program, k, samplers, &interpreted);
        ASSERT_TRUE(RunShaderJitted(*program, k, samplers, &jitted)) << "the JIT did not take the program";
        for (size_t o = 0; o < outputs; ++o) {
            for (unsigned c = 0; c < 4; ++c) {
                ASSERT_TRUE(SameLanes(interpretedOut[o].c[c], jittedOut[o].c[c], kShaderLanes))
                    << "batch " << n << " output " << o << " component " << c;
            }
        }
    }
}

// A ps_2_0 program: inputs t0, t1, v0 (every component), c0-c7 from the
// device, c20-c23 def'd; `body` computes r0-r3, which go to oC0-oC3.
std::string Ps20(const std::string& body) {
    return "ps_2_0\n"
           "dcl t0\ndcl t1\ndcl v0\n"
           "def c20, 0.5, -1.5, 2, 0\n"
           "def c21, -0.0, 1e-40, 3.402823466e+38, -7\n"
           "def c22, 0.25, 0.75, 1, 4\n"
           "def c23, 1, 0, -1, 0.5\n" +
           body + "mov oC0, r0\nmov oC1, r1\nmov oC2, r2\nmov oC3, r3\n";
}

// The same for ps_3_0: inputs v0, v1 (texcoord0, 1), v2 (color0).
std::string Ps30(const std::string& body) {
    return "ps_3_0\n"
           "dcl_texcoord0 v0\ndcl_texcoord1 v1\ndcl_color0 v2\n"
           "def c20, 0.5, -1.5, 2, 0\n"
           "def c21, -0.0, 1e-40, 3.402823466e+38, -7\n" +
           body + "mov oC0, r0\nmov oC1, r1\nmov oC2, r2\nmov oC3, r3\n";
}

TEST(ShaderJitTest, ComponentwiseArithmetic) {
    ExpectSamePaths(Assemble(Ps20("add r0, t0, c0\n"
                                  "sub r1, t0.yzxw, -c1\n"
                                  "mul r2, t1, v0.wzyx\n"
                                  "mad r3, t0, c2, -t1\n")), nullptr);
    ExpectSamePaths(Assemble(Ps20("lrp r0, t0, t1, c3\n"
                                  "min r1, t0, t1.wzyx\n"
                                  "max r2, -t0, c20\n"
                                  "cmp r3, t0, t1, c4\n")), nullptr);
    ExpectSamePaths(Assemble(Ps20("abs r0, t0\n"
                                  "frc r1, t1\n"
                                  "mov r2, c21\n"
                                  "mov r3, -c20.yxwz\n")), nullptr);
}

TEST(ShaderJitTest, DotProductsAndMatrices) {
    ExpectSamePaths(Assemble(Ps20("dp3 r0, t0, t1\n"
                                  "dp4 r1.x, t0, c5\n"
                                  "dp2add r1.y, t0, t1, c6.z\n"
                                  "dp4 r1.zw, -t1, v0\n"
                                  "m4x4 r2, t0, c0\n"
                                  "m3x3 r3.xyz, t1, c4\n")), nullptr);
    ExpectSamePaths(Assemble(Ps20("m3x2 r0.xy, t0, c0\n"
                                  "m4x3 r1.xyz, t1, c2\n"
                                  "m3x4 r2, t0, c3\n"
                                  "mov r3, c22\n")), nullptr);
}

TEST(ShaderJitTest, ScalarAndLibraryFunctions) {
    ExpectSamePaths(Assemble(Ps20("rcp r0.x, t0.x\n"
                                  "rsq r0.y, t0.y\n"
                                  "rcp r0.zw, -t1.w\n"
                                  "exp r1.x, t0.z\n"
                                  "log r1.yz, t1.w\n"
                                  "pow r1.w, t0.x, t1.y\n"
                                  "nrm r2.xyz, t0\n"
                                  "crs r3.xyz, t0, t1\n")), nullptr);
    ExpectSamePaths(Assemble(Ps20("def c30, -1.5500992e-006, -2.1701389e-005, 0.0026041667, 0.00026041668\n"
                                  "def c31, -0.020833334, -0.125, 1, 0.5\n"
                                  "sincos r0.xy, t0.x, c30, c31\n"
                                  "nrm r1, t1\n"
                                  "rsq r2, c0.x\n"
                                  "pow r3, c1.y, t0.z\n")), nullptr);
}

TEST(ShaderJitTest, SaturateAndWriteMasks) {
    ExpectSamePaths(Assemble(Ps20("add_sat r0, t0, t1\n"
                                  "mul_sat r1.xz, t0, c0\n"
                                  "mov r1.y, t1.x\n"
                                  "mad_sat r2.w, t0, t1, c20\n"
                                  "dp3_sat r3.xy, t0, t1\n"
                                  "nrm_sat r3.zw, t1\n")), nullptr);
}

TEST(ShaderJitTest, Ps30ModifiersDerivativesAndSystemValues) {
    ExpectSamePaths(Assemble("ps_3_0\n"
                             "dcl_texcoord0 v0\ndcl_texcoord1 v1.xy\ndcl_texcoord2 v1.zw\n"
                             "dcl vPos.xy\ndcl vFace\n"
                             "add r0, v0_abs, -v1_abs\n"
                             "dsx r1, v0\n"
                             "dsy r2, v1.yxwz\n"
                             "sincos r3.xy, v0.w\n"
                             "mul r3.zw, vPos.xyxy, vFace\n"
                             "mov oC0, r0\nmov oC1, r1\nmov oC2, r2\nmov oC3, r3\n"),
                    nullptr);
    ExpectSamePaths(Assemble(Ps30("mov r0, v0\n"
                                  "mad_sat r1, v1, c0, -v2_abs\n"
                                  "min r2, v0.x, c21\n"
                                  "max r3, v2, c21.w\n")), nullptr);
}

// c# past the end of the device's file (or with no file) read 0 in both
// paths: the JIT's table of float constants, indexed by c#, is then built
// per batch instead of being the file itself.
TEST(ShaderJitTest, FloatConstantsPastTheFileReadZero) {
    const auto program = Assemble(Ps20("add r0, t0, c5\n"
                                       "mul r1, t1, c31\n"
                                       "mad r2, t0, c0, c20\n"
                                       "mov r3, c3\n"));
    ExpectSamePaths(program, nullptr, false, 8, 32);
    ExpectSamePaths(program, nullptr, false, 8, 4);
    ExpectSamePaths(program, nullptr, false, 8, 0);
    // r3 = c3 lies inside a 4-row file, r1 = t1 * c31 = t1 * 0 outside it.
    if (!ShaderJitBuiltIn()) return;
    std::mt19937 rng(99);
    Inputs in = RandomInputs(*program, rng, false, 0xFFFFu);
    ShaderConstants k = ConstantsOf(in);
    k.fCount = 4;
    ShaderBatch b = in.batch;
    b.inputs = in.registers.data();
    ASSERT_TRUE(RunShaderJitted(*program, k, nullptr, &b));
    for (unsigned l = 0; l < kShaderLanes; ++l) {
        EXPECT_EQ(b.color[3].c[1][l], in.constants[3][1]) << l;
        if (std::isfinite(in.registers[1].c[2][l])) {
            EXPECT_EQ(b.color[1].c[2][l], 0.0f) << l;
        }
    }
}

TEST(ShaderJitTest, IntegerAndBooleanConstantsAsSources) {
    // i# and b# are not arithmetic sources in valid D3D9 shaders, but the
    // engine reads them as floats (the interpreter's LoadInto); the token
    // builder makes such a program.
    using namespace shader_test;
    ShaderTokens t(PsVersion(3, 0));
    t.Dcl(D3DDECLUSAGE_TEXCOORD, 0, Dst(D3DSPR_INPUT, 0));
    t.Op(D3DSIO_ADD, {Dst(D3DSPR_TEMP, 0), Src(D3DSPR_INPUT, 0), Src(D3DSPR_CONSTINT, 3)});
    t.Op(D3DSIO_MUL, {Dst(D3DSPR_TEMP, 1), Src(D3DSPR_INPUT, 0, kWWWW), Src(D3DSPR_CONSTBOOL, 2)});
    t.Op(D3DSIO_MOV, {Dst(D3DSPR_COLOROUT, 0), Src(D3DSPR_TEMP, 0)});
    t.Op(D3DSIO_MOV, {Dst(D3DSPR_COLOROUT, 1), Src(D3DSPR_TEMP, 1)});
    ExpectSamePaths(Build(t.End()), nullptr);
}

TEST(ShaderJitTest, MultipleRenderTargetsAndDepth) {
    ExpectSamePaths(Assemble("ps_2_0\ndcl t0\ndcl t1\n"
                             "mov oC0, t0\n"
                             "mul oC2, t0, t1\n"
                             "add r0, t0, c0\n"
                             "mov oDepth, r0.z\n"),
                    nullptr);
    ExpectSamePaths(Assemble("ps_3_0\ndcl_texcoord0 v0\n"
                             "mov_sat oDepth, v0.y\n"
                             "mov oC1, v0.wzyx\n"),
                    nullptr);
}

class JitTextures {
public:
    JitTextures()
        : grid_(D3DFMT_A8R8G8B8, TextureType::Texture2D, 8, 8, 1, 4, 4),
          small_(D3DFMT_A8R8G8B8, TextureType::Texture2D, 4, 4, 1, 3, 4) {
        for (unsigned level = 0; level < 4; ++level) {
            const unsigned size = 8 >> level;
            for (unsigned y = 0; y < size; ++y)
                for (unsigned x = 0; x < size; ++x)
                    grid_.SetArgb(0, level, x, y, 0, 0xFF000000u | (x * 31 + level * 50) << 16 | (y * 29) << 8 | level * 60);
        }
        for (unsigned level = 0; level < 3; ++level) small_.FillLevel(0, level, 0x80402010u * (level + 1));
        SamplerStates linear;
        linear.magFilter = linear.minFilter = D3DTEXF_LINEAR;
        linear.mipFilter = D3DTEXF_LINEAR;
        EXPECT_TRUE(BuildSamplerSetup(grid_.view(), linear, &setups_[0]));
        SamplerStates point;
        point.addressU = point.addressV = D3DTADDRESS_CLAMP;
        point.mipFilter = D3DTEXF_POINT;
        EXPECT_TRUE(BuildSamplerSetup(small_.view(), point, &setups_[1]));
        pointers_[0] = &setups_[0];
        pointers_[1] = &setups_[1];
    }
    const SamplerSetup* const* samplers() const { return pointers_; }

private:
    sampling_test::TestTexture grid_, small_;
    SamplerSetup setups_[2];
    const SamplerSetup* pointers_[16] = {};
};

TEST(ShaderJitTest, TextureReads) {
    JitTextures textures;
    ExpectSamePaths(Assemble("ps_2_0\ndcl t0\ndcl t1\ndcl_2d s0\ndcl_2d s1\n"
                             "texld r0, t0, s0\n"
                             "texldp r1, t1, s1\n"
                             "texldb r2, t0, s1\n"
                             "mul r3, r0, r1\n"
                             "texld r3, r3, s0\n"
                             "texld r4, t1, s5\n"  // nothing bound: (0, 0, 0, 1)
                             "mov oC0, r0\nmov oC1, r1\nmov oC2, r2\nadd oC3, r3, r4\n"),
                    textures.samplers(), true);
    ExpectSamePaths(Assemble("ps_3_0\ndcl_texcoord0 v0\ndcl_2d s0\ndcl_2d s1\n"
                             "texldl r0, v0, s0\n"
                             "mul r1, v0, c20.z\n"
                             "texldl r1, r1, s1\n"
                             "mov oC0, r0\nmov oC1, r1\n"),
                    textures.samplers(), true);
}

TEST(ShaderJitTest, Texkill) {
    JitTextures textures;
    ExpectSamePaths(Assemble("ps_2_0\ndcl t0\ndcl t1\ndcl_2d s0\n"
                             "texkill t0\n"
                             "add r0, t1, -c20.x\n"
                             "texkill r0\n"
                             "texld r1, t1, s0\n"
                             "mov oC0, r1\n"),
                    textures.samplers(), true);
    ExpectSamePaths(Assemble("ps_3_0\ndcl_texcoord0 v0\n"
                             "texkill v0.xy\n"
                             "mov oC0, v0\n"),
                    nullptr);
}

TEST(ShaderJitTest, VertexShaderArithmetic) {
    ExpectSameVertexPaths(Assemble("vs_2_0\ndcl_position v0\ndcl_normal v1\ndcl_texcoord0 v2\n"
                                   "def c20, 0.5, -1.5, 2, 0\n"
                                   "m4x4 oPos, v0, c0\n"
                                   "slt r0, v1, v2.yzwx\n"
                                   "sge r1, -v1, c4\n"
                                   "sgn r2, v2, r0, r1\n"
                                   "mad oT0, r0, r1, r2\n"
                                   "lit oT1, v1\n"
                                   "dst oT2, v1, v2\n"
                                   "expp r3, v2.x\n"
                                   "logp r3.y, v2.y\n"
                                   "exp r3.z, v1.w\n"
                                   "log r3.w, v0.z\n"
                                   "mov oT3, r3\n"
                                   "nrm r4.xyz, v1\n"
                                   "dp3 oD0, r4, c5\n"
                                   "frc oD1, v2\n"
                                   "mul oFog, v0.w, c20.x\n"
                                   "max oPts, v1.x, c20.w\n"),
                          nullptr);
    // vs_1_1: expp's four components and lit's clamped power.
    ExpectSameVertexPaths(Assemble("vs_1_1\ndcl_position v0\ndcl_normal v1\n"
                                   "def c20, 0.5, 200, -200, 1\n"
                                   "m4x4 oPos, v0, c0\n"
                                   "expp oT0, v1.x\n"
                                   "mul r0, v1, c20.yyzz\n"
                                   "lit oT1, r0\n"
                                   "lit oT2, v0\n"
                                   "rcp oT3, v1.y\n"
                                   "rsq oT4, v1.z\n"),
                          nullptr);
}

TEST(ShaderJitTest, VertexAddressRegisterAndRelativeConstants) {
    // mova rounds to the nearest (halves up) and clamps; c[a0.x + n] reads
    // def'd constants, the device's (32 here), and 0 outside the file.
    ExpectSameVertexPaths(Assemble("vs_2_0\ndcl_position v0\ndcl_normal v1\n"
                                   "def c40, 10, -3.5, 0.5, 1e9\n"
                                   "def c3, 7, 8, 9, 10\n"
                                   "mov oPos, v0\n"
                                   "mul r0, v1, c40.x\n"
                                   "mova a0, r0\n"
                                   "mov oT0, c[a0.x + 3]\n"
                                   "add oT1, -c[a0.y + 30].yzwx, v0\n"
                                   "mova a0.xz, v0.wwzz\n"
                                   "mul oT2, c[a0.x + 2], c[a0.w + 1]\n"
                                   "mad r1, v1, c40.w, c40.z\n"
                                   "mova a0.y, r1.x\n"
                                   "mov oT3, c[a0.y + 0]\n"
                                   "mov oT4, c[a0.z + 2]_abs\n"),
                          nullptr);
    // vs_1_1: mov a0.x.
    ExpectSameVertexPaths(Assemble("vs_1_1\ndcl_position v0\ndcl_normal v1\n"
                                   "def c40, 4, 0, 0, 0\n"
                                   "m4x4 oPos, v0, c0\n"
                                   "mul r0, v1, c40.x\n"
                                   "mov a0.x, r0.y\n"
                                   "mov oT0, c[a0.x + 8]\n"
                                   "dp4 oT1, v1, c[a0.x + 20]\n"),
                          nullptr);
}

TEST(ShaderJitTest, VertexTextureReads) {
    JitTextures textures;
    ExpectSameVertexPaths(Assemble("vs_3_0\ndcl_position v0\ndcl_texcoord0 v1\ndcl_2d s0\ndcl_2d s1\n"
                                   "dcl_position o0\ndcl_texcoord0 o1\ndcl_texcoord1 o2.xy\ndcl_texcoord2 o2.zw\n"
                                   "mov o0, v0\n"
                                   "texldl o1, v1, s0\n"
                                   "texldl r0, v1.yxzw, s1\n"
                                   "mov o2.xy, r0.zw\n"
                                   "mov o2.zw, r0.xy\n"),
                          textures.samplers(), true);
}

TEST(ShaderJitTest, ProgramsWithFlowControlRunInTheInterpreter) {
    auto program = Assemble("ps_3_0\ndcl_texcoord0 v0\ndefi i0, 3, 0, 0, 0\n"
                            "mov r0, c20\n"
                            "rep i0\nadd r0, r0, v0\nendrep\n"
                            "mov oC0, r0\n");
    ASSERT_TRUE(program);
    std::mt19937 rng(7);
    Inputs in = RandomInputs(*program, rng, false, 0xFFFF);
    in.batch.inputs = in.registers.data();
    ShaderBatch jitted = in.batch;
    EXPECT_FALSE(RunShaderJitted(*program, ConstantsOf(in), nullptr, &jitted));
    // RunShader gives the interpreter's result.
    ShaderBatch interpreted = in.batch, chosen = in.batch;
    RunShaderInterpreted(*program, ConstantsOf(in), nullptr, &interpreted);
    RunShader(*program, ConstantsOf(in), nullptr, &chosen);
    EXPECT_EQ(0, std::memcmp(&interpreted.color[0], &chosen.color[0], sizeof chosen.color[0]));
    // ps_1_x too.
    auto ps11 = Assemble("ps_1_1\ntex t0\nmov r0, t0\n");
    ASSERT_TRUE(ps11);
    ShaderBatch batch = in.batch;
    EXPECT_FALSE(RunShaderJitted(*ps11, ConstantsOf(in), nullptr, &batch));
}

TEST(ShaderJitTest, WorkersCompileOnceAndAgree) {
    auto program = Assemble(Ps20("mad r0, t0, c0, t1\nnrm r1.xyz, t1\ndp3 r2, r0, r1\nrcp r3, r2.x\n"));
    ASSERT_TRUE(program);
    std::mt19937 rng(99);
    Inputs in = RandomInputs(*program, rng, false, 0xFFFF);
    in.batch.inputs = in.registers.data();
    ShaderBatch want = in.batch;
    RunShaderInterpreted(*program, ConstantsOf(in), nullptr, &want);
    std::vector<ShaderBatch> got(4, in.batch);
    std::vector<std::thread> workers;
    for (unsigned w = 0; w < 4; ++w) {
        workers.emplace_back([&, w] {
            for (unsigned n = 0; n < 50; ++n) RunShader(*program, ConstantsOf(in), nullptr, &got[w]);
        });
    }
    for (std::thread& t : workers) t.join();
    for (const ShaderBatch& b : got) EXPECT_EQ(0, std::memcmp(b.color, want.color, sizeof want.color));
}

}  // namespace
}  // namespace soft9
