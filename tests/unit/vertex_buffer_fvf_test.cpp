// FVF validity and vertex sizes (src/api/vertex_buffer_fvf.h), with the
// sizes computed here from the D3DFVF definitions.
#include "api/vertex_buffer_fvf.h"

#include <gtest/gtest.h>

namespace {

using soft9::FvfVertexSize;
using soft9::IsValidFvf;

constexpr UINT kFloat = 4;

// Seed L2086 stride table and its worked examples (T-B1.2.b).
TEST(VertexBufferFvfTest, SeedL2086StrideExamples) {
    EXPECT_EQ(FvfVertexSize(D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_TEX1), 3 * kFloat + 3 * kFloat + 2 * kFloat);
    EXPECT_EQ(FvfVertexSize(D3DFVF_XYZRHW | D3DFVF_DIFFUSE | D3DFVF_TEX1), 4 * kFloat + 4 + 2 * kFloat);
    EXPECT_EQ(FvfVertexSize(D3DFVF_XYZ | D3DFVF_DIFFUSE | D3DFVF_SPECULAR), 3 * kFloat + 4 + 4);
    EXPECT_EQ(FvfVertexSize(D3DFVF_XYZ | D3DFVF_TEX2 | D3DFVF_TEXCOORDSIZE3(0) | D3DFVF_TEXCOORDSIZE1(1)),
              3 * kFloat + 3 * kFloat + 1 * kFloat);
    EXPECT_EQ(FvfVertexSize(D3DFVF_XYZ | D3DFVF_TEX0), 3 * kFloat);
}

TEST(VertexBufferFvfTest, EveryComponentSize) {
    EXPECT_EQ(FvfVertexSize(D3DFVF_XYZW), 4 * kFloat);
    EXPECT_EQ(FvfVertexSize(D3DFVF_XYZB1), 3 * kFloat + 1 * kFloat);
    EXPECT_EQ(FvfVertexSize(D3DFVF_XYZB2), 3 * kFloat + 2 * kFloat);
    EXPECT_EQ(FvfVertexSize(D3DFVF_XYZB3), 3 * kFloat + 3 * kFloat);
    EXPECT_EQ(FvfVertexSize(D3DFVF_XYZB4), 3 * kFloat + 4 * kFloat);
    EXPECT_EQ(FvfVertexSize(D3DFVF_XYZB5 | D3DFVF_LASTBETA_UBYTE4), 3 * kFloat + 5 * kFloat);
    EXPECT_EQ(FvfVertexSize(D3DFVF_XYZ | D3DFVF_PSIZE), 3 * kFloat + kFloat);
    EXPECT_EQ(FvfVertexSize(D3DFVF_TEX1 | D3DFVF_TEXCOORDSIZE4(0)), 4 * kFloat);
    // Size bits of sets beyond the count do not count.
    EXPECT_EQ(FvfVertexSize(D3DFVF_XYZ | D3DFVF_TEX1 | D3DFVF_TEXCOORDSIZE4(1)), 3 * kFloat + 2 * kFloat);
    DWORD eight = D3DFVF_XYZ | D3DFVF_TEX8;
    UINT expected = 3 * kFloat;
    for (int set = 0; set < 8; ++set) {
        const int floats = set % 4 + 1;
        eight |= floats == 1   ? D3DFVF_TEXCOORDSIZE1(set)
                 : floats == 2 ? D3DFVF_TEXCOORDSIZE2(set)
                 : floats == 3 ? D3DFVF_TEXCOORDSIZE3(set)
                               : D3DFVF_TEXCOORDSIZE4(set);
        expected += floats * kFloat;
    }
    EXPECT_TRUE(IsValidFvf(eight));
    EXPECT_EQ(FvfVertexSize(eight), expected);
}

TEST(VertexBufferFvfTest, Validity) {
    EXPECT_FALSE(IsValidFvf(0));
    EXPECT_TRUE(IsValidFvf(D3DFVF_XYZ));
    EXPECT_TRUE(IsValidFvf(D3DFVF_XYZRHW | D3DFVF_DIFFUSE));
    EXPECT_TRUE(IsValidFvf(D3DFVF_XYZW | D3DFVF_NORMAL));
    EXPECT_TRUE(IsValidFvf(D3DFVF_XYZB3 | D3DFVF_LASTBETA_D3DCOLOR));
    EXPECT_TRUE(IsValidFvf(D3DFVF_DIFFUSE));
    EXPECT_FALSE(IsValidFvf(D3DFVF_XYZRHW | D3DFVF_NORMAL));
    EXPECT_FALSE(IsValidFvf(D3DFVF_XYZ | D3DFVF_RESERVED0));
    EXPECT_FALSE(IsValidFvf(D3DFVF_XYZ | 0x2000));
    EXPECT_FALSE(IsValidFvf(0x4000));
    EXPECT_FALSE(IsValidFvf(0x4004));
    EXPECT_FALSE(IsValidFvf(D3DFVF_XYZ | 0x900));
    EXPECT_FALSE(IsValidFvf(D3DFVF_XYZW | D3DFVF_LASTBETA_UBYTE4));
    EXPECT_FALSE(IsValidFvf(D3DFVF_XYZB1 | D3DFVF_LASTBETA_UBYTE4 | D3DFVF_LASTBETA_D3DCOLOR));
}

}  // namespace
