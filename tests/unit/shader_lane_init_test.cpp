// Registers a program reads before writing them read 0 (the interpreter's
// documented choice, shader_interpreter.cpp) in every batch, although a
// batch now clears only the registers its program may read before writing
// (shader_lane_init.cpp) and the lane file is kept between batches and
// programs on a thread.
#include "shader_test_tokens.h"

namespace soft9 {
namespace {

using namespace shader_test;

// vs_2_0: dcl_texcoord0 v0; mov r0-r3, v0; mov oT0-oT3, r0-r3 (leaves v0's
// values in r0-r3 of the thread's lane file).
std::vector<DWORD> FillTemporaries() {
    ShaderTokens t(VsVersion(2, 0));
    t.Dcl(D3DDECLUSAGE_TEXCOORD, 0, Dst(D3DSPR_INPUT, 0));
    for (unsigned r = 0; r < 4; ++r) t.Op(D3DSIO_MOV, {Dst(D3DSPR_TEMP, r), Src(D3DSPR_INPUT, 0)});
    for (unsigned r = 0; r < 4; ++r) t.Op(D3DSIO_MOV, {Dst(D3DSPR_TEXCRDOUT, r), Src(D3DSPR_TEMP, r)});
    return t.End();
}

// vs_2_0: add r0.xy, v0, r1 (r1 never written); mul r2.x, v0, v0;
// mov oT0, r0 (r0.zw never written); mov oT1, r2 (r2.yzw never written);
// dp3 r3.x, r2, r2 (reads r2.yz) ; mov oT2, r3.
std::vector<DWORD> ReadUnwritten() {
    ShaderTokens t(VsVersion(2, 0));
    t.Dcl(D3DDECLUSAGE_TEXCOORD, 0, Dst(D3DSPR_INPUT, 0));
    t.Op(D3DSIO_ADD, {Dst(D3DSPR_TEMP, 0, 0x3), Src(D3DSPR_INPUT, 0), Src(D3DSPR_TEMP, 1)});
    t.Op(D3DSIO_MUL, {Dst(D3DSPR_TEMP, 2, 0x1), Src(D3DSPR_INPUT, 0), Src(D3DSPR_INPUT, 0)});
    t.Op(D3DSIO_MOV, {Dst(D3DSPR_TEXCRDOUT, 0), Src(D3DSPR_TEMP, 0)});
    t.Op(D3DSIO_MOV, {Dst(D3DSPR_TEXCRDOUT, 1), Src(D3DSPR_TEMP, 2)});
    t.Op(D3DSIO_DP3, {Dst(D3DSPR_TEMP, 3, 0x1), Src(D3DSPR_TEMP, 2), Src(D3DSPR_TEMP, 2)});
    t.Op(D3DSIO_MOV, {Dst(D3DSPR_TEXCRDOUT, 2), Src(D3DSPR_TEMP, 3)});
    return t.End();
}

float Value(unsigned lane, unsigned c) { return float(lane + 1) * 0.5f + float(c) + 3.0f; }

TEST(ShaderLaneInit, RegistersReadBeforeWrittenReadZeroAfterAnotherProgram) {
    auto fill = Build(FillTemporaries());
    auto read = Build(ReadUnwritten());
    ASSERT_TRUE(fill && read);
    Constants k;
    const LaneVec4 v0 = Lanes([](unsigned l, unsigned c) { return Value(l, c); });
    for (int round = 0; round < 2; ++round) {
        const auto filled = RunVertex(*fill, k.View(), {v0});
        ASSERT_EQ(filled.size(), 4u);
        EXPECT_EQ(filled[3].c[2][5], Value(5, 2));  // the lane file now holds v0 in r0-r3
        const auto out = RunVertex(*read, k.View(), {v0});
        ASSERT_EQ(out.size(), 3u);
        for (unsigned l = 0; l < kShaderLanes; ++l) {
            const float x = Value(l, 0);
            // oT0 = (v0.x + 0, v0.y + 0, 0, 0)
            EXPECT_EQ(out[0].c[0][l], x + 0.0f) << l;
            EXPECT_EQ(out[0].c[1][l], Value(l, 1) + 0.0f) << l;
            EXPECT_EQ(out[0].c[2][l], 0.0f) << l;
            EXPECT_EQ(out[0].c[3][l], 0.0f) << l;
            // oT1 = (x * x, 0, 0, 0)
            EXPECT_EQ(out[1].c[0][l], x * x) << l;
            for (unsigned c = 1; c < 4; ++c) EXPECT_EQ(out[1].c[c][l], 0.0f) << l << " " << c;
            // oT2.x = (x * x)^2 + 0 + 0
            EXPECT_EQ(out[2].c[0][l], (x * x) * (x * x)) << l;
        }
    }
}

// A batch with fewer lanes than 16 (the last vertices of a draw) after a
// full one: the lanes it runs still read 0 for unwritten registers.
TEST(ShaderLaneInit, PartialBatchReadsZeroForUnwrittenRegisters) {
    auto fill = Build(FillTemporaries());
    auto read = Build(ReadUnwritten());
    ASSERT_TRUE(fill && read);
    Constants k;
    const LaneVec4 v0 = Lanes([](unsigned l, unsigned c) { return Value(l, c); });
    RunVertex(*fill, k.View(), {v0});
    const auto out = RunVertex(*read, k.View(), {v0}, nullptr, 0x00FF);
    ASSERT_EQ(out.size(), 3u);
    for (unsigned l = 0; l < 8; ++l) {
        EXPECT_EQ(out[0].c[2][l], 0.0f) << l;
        EXPECT_EQ(out[1].c[1][l], 0.0f) << l;
        EXPECT_EQ(out[2].c[0][l], (Value(l, 0) * Value(l, 0)) * (Value(l, 0) * Value(l, 0))) << l;
    }
}

}  // namespace
}  // namespace soft9
