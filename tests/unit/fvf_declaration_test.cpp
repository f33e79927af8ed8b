// The FVF -> declaration table (src/api/fvf_declaration.h), with every
// expected element written out from the seed/SDK table (spec partA2 A2.29).
#include "api/fvf_declaration.h"

#include "api/vertex_buffer_fvf.h"
#include "api/vertex_declaration_rules.h"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

namespace {

using soft9::FvfToDeclaration;

using Decl = std::vector<D3DVERTEXELEMENT9>;

constexpr BYTE kDefault = D3DDECLMETHOD_DEFAULT;

D3DVERTEXELEMENT9 E(WORD offset, BYTE type, BYTE usage, BYTE index = 0) {
    return D3DVERTEXELEMENT9{0, offset, type, kDefault, usage, index};
}

// `expected` without the end marker; the result must end with D3DDECL_END().
void ExpectDecl(DWORD fvf, Decl expected) {
    const D3DVERTEXELEMENT9 end = D3DDECL_END();
    expected.push_back(end);
    const Decl actual = FvfToDeclaration(fvf);
    ASSERT_EQ(actual.size(), expected.size()) << std::hex << fvf;
    for (size_t i = 0; i < expected.size(); ++i) {
        const D3DVERTEXELEMENT9& a = actual[i];
        const D3DVERTEXELEMENT9& e = expected[i];
        EXPECT_EQ(a.Stream, e.Stream) << std::hex << fvf << " element " << i;
        EXPECT_EQ(a.Offset, e.Offset) << std::hex << fvf << " element " << i;
        EXPECT_EQ(a.Type, e.Type) << std::hex << fvf << " element " << i;
        EXPECT_EQ(a.Method, e.Method) << std::hex << fvf << " element " << i;
        EXPECT_EQ(a.Usage, e.Usage) << std::hex << fvf << " element " << i;
        EXPECT_EQ(a.UsageIndex, e.UsageIndex) << std::hex << fvf << " element " << i;
    }
}

TEST(FvfDeclarationTest, PositionsSeedL1606) {
    ExpectDecl(D3DFVF_XYZ, {E(0, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_POSITION)});
    ExpectDecl(D3DFVF_XYZW, {E(0, D3DDECLTYPE_FLOAT4, D3DDECLUSAGE_POSITION)});
    ExpectDecl(D3DFVF_XYZRHW, {E(0, D3DDECLTYPE_FLOAT4, D3DDECLUSAGE_POSITIONT)});
}

TEST(FvfDeclarationTest, XYZB5WithAndWithoutLastBeta) {
    const D3DVERTEXELEMENT9 pos = E(0, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_POSITION);
    const D3DVERTEXELEMENT9 weights = E(12, D3DDECLTYPE_FLOAT4, D3DDECLUSAGE_BLENDWEIGHT);
    ExpectDecl(D3DFVF_XYZB5 | D3DFVF_LASTBETA_UBYTE4,
               {pos, weights, E(28, D3DDECLTYPE_UBYTE4, D3DDECLUSAGE_BLENDINDICES)});
    ExpectDecl(D3DFVF_XYZB5 | D3DFVF_LASTBETA_D3DCOLOR,
               {pos, weights, E(28, D3DDECLTYPE_D3DCOLOR, D3DDECLUSAGE_BLENDINDICES)});
    ExpectDecl(D3DFVF_XYZB5, {pos, weights, E(28, D3DDECLTYPE_FLOAT1, D3DDECLUSAGE_BLENDINDICES)});
}

TEST(FvfDeclarationTest, XYZB1To4WithoutLastBetaHaveFloatNWeights) {
    const D3DVERTEXELEMENT9 pos = E(0, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_POSITION);
    ExpectDecl(D3DFVF_XYZB1, {pos, E(12, D3DDECLTYPE_FLOAT1, D3DDECLUSAGE_BLENDWEIGHT)});
    ExpectDecl(D3DFVF_XYZB2, {pos, E(12, D3DDECLTYPE_FLOAT2, D3DDECLUSAGE_BLENDWEIGHT)});
    ExpectDecl(D3DFVF_XYZB3, {pos, E(12, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_BLENDWEIGHT)});
    ExpectDecl(D3DFVF_XYZB4, {pos, E(12, D3DDECLTYPE_FLOAT4, D3DDECLUSAGE_BLENDWEIGHT)});
}

TEST(FvfDeclarationTest, XYZB1To4WithLastBetaHaveFloatNMinus1WeightsAndIndices) {
    const D3DVERTEXELEMENT9 pos = E(0, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_POSITION);
    // n = 1: FLOAT(0) weights means no BLENDWEIGHT element.
    ExpectDecl(D3DFVF_XYZB1 | D3DFVF_LASTBETA_UBYTE4, {pos, E(12, D3DDECLTYPE_UBYTE4, D3DDECLUSAGE_BLENDINDICES)});
    ExpectDecl(D3DFVF_XYZB1 | D3DFVF_LASTBETA_D3DCOLOR,
               {pos, E(12, D3DDECLTYPE_D3DCOLOR, D3DDECLUSAGE_BLENDINDICES)});
    ExpectDecl(D3DFVF_XYZB2 | D3DFVF_LASTBETA_UBYTE4,
               {pos, E(12, D3DDECLTYPE_FLOAT1, D3DDECLUSAGE_BLENDWEIGHT),
                E(16, D3DDECLTYPE_UBYTE4, D3DDECLUSAGE_BLENDINDICES)});
    // The seed's row (the Windows quirk differs; see fvf_declaration.h).
    ExpectDecl(D3DFVF_XYZB2 | D3DFVF_LASTBETA_D3DCOLOR,
               {pos, E(12, D3DDECLTYPE_FLOAT1, D3DDECLUSAGE_BLENDWEIGHT),
                E(16, D3DDECLTYPE_D3DCOLOR, D3DDECLUSAGE_BLENDINDICES)});
    ExpectDecl(D3DFVF_XYZB3 | D3DFVF_LASTBETA_UBYTE4,
               {pos, E(12, D3DDECLTYPE_FLOAT2, D3DDECLUSAGE_BLENDWEIGHT),
                E(20, D3DDECLTYPE_UBYTE4, D3DDECLUSAGE_BLENDINDICES)});
    ExpectDecl(D3DFVF_XYZB4 | D3DFVF_LASTBETA_D3DCOLOR,
               {pos, E(12, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_BLENDWEIGHT),
                E(24, D3DDECLTYPE_D3DCOLOR, D3DDECLUSAGE_BLENDINDICES)});
}

TEST(FvfDeclarationTest, SingleComponents) {
    ExpectDecl(D3DFVF_NORMAL, {E(0, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_NORMAL)});
    ExpectDecl(D3DFVF_PSIZE, {E(0, D3DDECLTYPE_FLOAT1, D3DDECLUSAGE_PSIZE)});
    ExpectDecl(D3DFVF_DIFFUSE, {E(0, D3DDECLTYPE_D3DCOLOR, D3DDECLUSAGE_COLOR, 0)});
    ExpectDecl(D3DFVF_SPECULAR, {E(0, D3DDECLTYPE_D3DCOLOR, D3DDECLUSAGE_COLOR, 1)});
}

TEST(FvfDeclarationTest, TexCoordSizes1To4) {
    ExpectDecl(D3DFVF_TEXCOORDSIZE1(0) | D3DFVF_TEXCOORDSIZE3(1) | D3DFVF_TEXCOORDSIZE2(2) | D3DFVF_TEXCOORDSIZE4(3) |
                   D3DFVF_TEX4,
               {E(0, D3DDECLTYPE_FLOAT1, D3DDECLUSAGE_TEXCOORD, 0), E(4, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_TEXCOORD, 1),
                E(16, D3DDECLTYPE_FLOAT2, D3DDECLUSAGE_TEXCOORD, 2),
                E(24, D3DDECLTYPE_FLOAT4, D3DDECLUSAGE_TEXCOORD, 3)});
}

TEST(FvfDeclarationTest, EightTexCoordSetsDefaultToFloat2) {
    Decl expected;
    for (BYTE set = 0; set < 8; ++set) expected.push_back(E(WORD(8 * set), D3DDECLTYPE_FLOAT2, D3DDECLUSAGE_TEXCOORD, set));
    ExpectDecl(D3DFVF_TEX8, expected);
}

TEST(FvfDeclarationTest, FullOrderPositionBlendNormalPsizeColorsTexcoords) {
    ExpectDecl(D3DFVF_XYZB4 | D3DFVF_DIFFUSE | D3DFVF_SPECULAR | D3DFVF_TEXCOORDSIZE2(0) | D3DFVF_TEXCOORDSIZE3(1) |
                   D3DFVF_TEX2,
               {E(0, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_POSITION), E(12, D3DDECLTYPE_FLOAT4, D3DDECLUSAGE_BLENDWEIGHT),
                E(28, D3DDECLTYPE_D3DCOLOR, D3DDECLUSAGE_COLOR, 0), E(32, D3DDECLTYPE_D3DCOLOR, D3DDECLUSAGE_COLOR, 1),
                E(36, D3DDECLTYPE_FLOAT2, D3DDECLUSAGE_TEXCOORD, 0),
                E(44, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_TEXCOORD, 1)});
    ExpectDecl(D3DFVF_XYZB2 | D3DFVF_LASTBETA_UBYTE4 | D3DFVF_NORMAL | D3DFVF_PSIZE | D3DFVF_DIFFUSE |
                   D3DFVF_SPECULAR | D3DFVF_TEX1 | D3DFVF_TEXCOORDSIZE1(0),
               {E(0, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_POSITION), E(12, D3DDECLTYPE_FLOAT1, D3DDECLUSAGE_BLENDWEIGHT),
                E(16, D3DDECLTYPE_UBYTE4, D3DDECLUSAGE_BLENDINDICES), E(20, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_NORMAL),
                E(32, D3DDECLTYPE_FLOAT1, D3DDECLUSAGE_PSIZE), E(36, D3DDECLTYPE_D3DCOLOR, D3DDECLUSAGE_COLOR, 0),
                E(40, D3DDECLTYPE_D3DCOLOR, D3DDECLUSAGE_COLOR, 1),
                E(44, D3DDECLTYPE_FLOAT1, D3DDECLUSAGE_TEXCOORD, 0)});
}

// Spec A2.29 worked example: stride 36 for XYZ|NORMAL|DIFFUSE|TEX1.
TEST(FvfDeclarationTest, XyzNormalDiffuseTex1AndItsStride) {
    const DWORD fvf = D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_DIFFUSE | D3DFVF_TEX1;
    ExpectDecl(fvf, {E(0, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_POSITION), E(12, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_NORMAL),
                     E(24, D3DDECLTYPE_D3DCOLOR, D3DDECLUSAGE_COLOR, 0),
                     E(28, D3DDECLTYPE_FLOAT2, D3DDECLUSAGE_TEXCOORD, 0)});
    EXPECT_EQ(soft9::FvfVertexSize(fvf), 36u);
}

// Over every valid combination of the position field, the LASTBETA flags,
// the component flags and 0..8 texture sets of mixed sizes: the elements are
// tightly packed, end where FvfVertexSize says, and form a declaration the
// creation rules accept.
TEST(FvfDeclarationTest, EveryValidFvfIsPackedAndValid) {
    const DWORD positions[] = {0, D3DFVF_XYZ, D3DFVF_XYZRHW, D3DFVF_XYZW, D3DFVF_XYZB1, D3DFVF_XYZB2,
                               D3DFVF_XYZB3, D3DFVF_XYZB4, D3DFVF_XYZB5};
    const DWORD lastBetas[] = {0, D3DFVF_LASTBETA_UBYTE4, D3DFVF_LASTBETA_D3DCOLOR};
    int checked = 0;
    for (DWORD position : positions) {
        for (DWORD lastBeta : lastBetas) {
            for (DWORD flags = 0; flags < 16; ++flags) {
                for (DWORD sets = 0; sets <= 8; ++sets) {
                    const DWORD components = (flags & 1 ? D3DFVF_NORMAL : 0) | (flags & 2 ? D3DFVF_PSIZE : 0) |
                                             (flags & 4 ? D3DFVF_DIFFUSE : 0) | (flags & 8 ? D3DFVF_SPECULAR : 0);
                    DWORD sizes = 0;
                    for (DWORD s = 0; s < sets; ++s) sizes |= ((s + flags) & 3) << (16 + 2 * s);
                    const DWORD fvf = position | lastBeta | components | (sets << D3DFVF_TEXCOUNT_SHIFT) | sizes;
                    if (!soft9::IsValidFvf(fvf)) continue;
                    ++checked;
                    const Decl decl = FvfToDeclaration(fvf);
                    ASSERT_FALSE(decl.empty());
                    UINT offset = 0;
                    for (size_t i = 0; i + 1 < decl.size(); ++i) {
                        EXPECT_EQ(decl[i].Stream, 0);
                        EXPECT_EQ(decl[i].Offset, offset) << std::hex << fvf;
                        EXPECT_EQ(decl[i].Method, kDefault);
                        offset += soft9::DeclTypeSize(decl[i].Type);
                    }
                    EXPECT_EQ(offset, soft9::FvfVertexSize(fvf)) << std::hex << fvf;
                    const D3DVERTEXELEMENT9 end = D3DDECL_END();
                    EXPECT_EQ(std::memcmp(&decl.back(), &end, sizeof end), 0);
                    UINT count = 0;
                    EXPECT_EQ(soft9::ValidateDeclaration(decl.data(), soft9::DeclarationCaps{}, &count), D3D_OK)
                        << std::hex << fvf;
                    EXPECT_EQ(count, decl.size() - 1);
                }
            }
        }
    }
    EXPECT_GT(checked, 500);
}

TEST(FvfDeclarationTest, OnlyLonePositionDeclarationsMapBackToAnFvf) {
    const D3DVERTEXELEMENT9 xyz = E(0, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_POSITION);
    const D3DVERTEXELEMENT9 rhw = E(0, D3DDECLTYPE_FLOAT4, D3DDECLUSAGE_POSITIONT);
    const D3DVERTEXELEMENT9 xyzw = E(0, D3DDECLTYPE_FLOAT4, D3DDECLUSAGE_POSITION);
    EXPECT_EQ(soft9::FvfForDeclaration(&xyz, 1), DWORD(D3DFVF_XYZ));
    EXPECT_EQ(soft9::FvfForDeclaration(&rhw, 1), DWORD(D3DFVF_XYZRHW));
    EXPECT_EQ(soft9::FvfForDeclaration(&xyzw, 1), 0u);
    const D3DVERTEXELEMENT9 two[] = {xyz, E(12, D3DDECLTYPE_D3DCOLOR, D3DDECLUSAGE_COLOR)};
    EXPECT_EQ(soft9::FvfForDeclaration(two, 2), 0u);
    EXPECT_EQ(soft9::FvfForDeclaration(two, 0), 0u);
}

}  // namespace
