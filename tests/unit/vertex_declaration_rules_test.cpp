// CreateVertexDeclaration's rules (src/api/vertex_declaration_rules.h, spec
// partA2 A2.27-A2.31), checked on the rule function with and without the
// caps that widen them. Declarations are written out element by element.
#include "api/vertex_declaration_rules.h"

#include <gtest/gtest.h>

#include <vector>

namespace {

using soft9::DeclarationCaps;
using soft9::ValidateDeclaration;

using Decl = std::vector<D3DVERTEXELEMENT9>;

D3DVERTEXELEMENT9 E(WORD stream, WORD offset, BYTE type, BYTE method, BYTE usage, BYTE index = 0) {
    return D3DVERTEXELEMENT9{stream, offset, type, method, usage, index};
}
constexpr BYTE kDef = D3DDECLMETHOD_DEFAULT;

HRESULT Check(Decl decl, const DeclarationCaps& caps = DeclarationCaps{}, UINT* countOut = nullptr) {
    const D3DVERTEXELEMENT9 end = D3DDECL_END();
    decl.push_back(end);
    UINT count = 12345;
    const HRESULT hr = ValidateDeclaration(decl.data(), caps, &count);
    if (countOut) *countOut = count;
    return hr;
}

DeclarationCaps AllCaps() {
    DeclarationCaps caps;
    caps.sharedStreamOffsets = true;
    caps.rtPatches = true;
    caps.displacementMaps = true;
    caps.presampledDisplacement = true;
    return caps;
}

const D3DVERTEXELEMENT9 kPos = E(0, 0, D3DDECLTYPE_FLOAT3, kDef, D3DDECLUSAGE_POSITION);

TEST(VertexDeclarationRulesTest, NullArgumentsAreInvalid) {
    UINT count = 0;
    EXPECT_EQ(ValidateDeclaration(nullptr, DeclarationCaps{}, &count), D3DERR_INVALIDCALL);
    const D3DVERTEXELEMENT9 decl[] = {kPos, D3DDECL_END()};
    EXPECT_EQ(ValidateDeclaration(decl, DeclarationCaps{}, nullptr), D3DERR_INVALIDCALL);
}

// Seed L1594: the seed's end marker {0xFF,0,0,0,0,0} (Type 0) ends a
// declaration as well as the real D3DDECL_END() (Type UNUSED).
TEST(VertexDeclarationRulesTest, SeedL1594EndMarkerIsRecognisedByStream) {
    const D3DVERTEXELEMENT9 seedEnd[] = {kPos, {0xFF, 0, 0, 0, 0, 0}};
    UINT count = 0;
    EXPECT_EQ(ValidateDeclaration(seedEnd, DeclarationCaps{}, &count), D3D_OK);
    EXPECT_EQ(count, 1u);
    const D3DVERTEXELEMENT9 realEnd = D3DDECL_END();
    EXPECT_EQ(realEnd.Stream, 0xFF);
    EXPECT_EQ(realEnd.Offset, 0);
    EXPECT_EQ(realEnd.Type, D3DDECLTYPE_UNUSED);
    EXPECT_EQ(realEnd.Method, 0);
    EXPECT_EQ(realEnd.Usage, 0);
    EXPECT_EQ(realEnd.UsageIndex, 0);
}

TEST(VertexDeclarationRulesTest, EmptyDeclarationIsAccepted) {
    UINT count = 7;
    EXPECT_EQ(Check({}, DeclarationCaps{}, &count), D3D_OK);
    EXPECT_EQ(count, 0u);
}

// Seed L1681: offsets are DWORD-aligned.
TEST(VertexDeclarationRulesTest, SeedL1681OffsetsAreDwordAligned) {
    EXPECT_EQ(Check({E(0, 2, D3DDECLTYPE_FLOAT2, kDef, D3DDECLUSAGE_TEXCOORD)}), D3DERR_INVALIDCALL);
    EXPECT_EQ(Check({E(0, 2, D3DDECLTYPE_FLOAT2, kDef, D3DDECLUSAGE_TEXCOORD)}, AllCaps()), D3DERR_INVALIDCALL);
    EXPECT_EQ(Check({E(0, 4, D3DDECLTYPE_FLOAT2, kDef, D3DDECLUSAGE_TEXCOORD)}), D3D_OK);
    EXPECT_EQ(Check({kPos, E(0, 13, D3DDECLTYPE_D3DCOLOR, kDef, D3DDECLUSAGE_COLOR)}), D3DERR_INVALIDCALL);
}

// Seed L1683: each (Usage, UsageIndex) once.
TEST(VertexDeclarationRulesTest, SeedL1683UsagePairsAreUnique) {
    EXPECT_EQ(Check({kPos, E(0, 12, D3DDECLTYPE_FLOAT3, kDef, D3DDECLUSAGE_POSITION, 0)}), D3DERR_INVALIDCALL);
    EXPECT_EQ(Check({kPos, E(0, 12, D3DDECLTYPE_FLOAT3, kDef, D3DDECLUSAGE_POSITION, 1)}), D3D_OK);
    // Same usage and index in another stream is still a duplicate.
    EXPECT_EQ(Check({kPos, E(1, 0, D3DDECLTYPE_FLOAT3, kDef, D3DDECLUSAGE_POSITION, 0)}), D3DERR_INVALIDCALL);
    EXPECT_EQ(Check({E(0, 0, D3DDECLTYPE_FLOAT2, kDef, D3DDECLUSAGE_TEXCOORD, 3),
                     E(0, 8, D3DDECLTYPE_FLOAT2, kDef, D3DDECLUSAGE_TEXCOORD, 3)}),
              D3DERR_INVALIDCALL);
}

// Seed L1679/L1685: sorted by offset per stream unless the shared-offset cap.
TEST(VertexDeclarationRulesTest, SeedL1685SharedAndUnsortedOffsetsNeedTheCap) {
    const Decl shared = {E(0, 0, D3DDECLTYPE_FLOAT4, kDef, D3DDECLUSAGE_POSITION),
                         E(0, 0, D3DDECLTYPE_D3DCOLOR, kDef, D3DDECLUSAGE_COLOR)};
    const Decl unsorted = {E(0, 4, D3DDECLTYPE_FLOAT2, kDef, D3DDECLUSAGE_TEXCOORD),
                           E(0, 0, D3DDECLTYPE_FLOAT4, kDef, D3DDECLUSAGE_POSITION)};
    const Decl overlap = {E(0, 0, D3DDECLTYPE_FLOAT4, kDef, D3DDECLUSAGE_POSITION),
                          E(0, 8, D3DDECLTYPE_FLOAT2, kDef, D3DDECLUSAGE_TEXCOORD)};
    EXPECT_EQ(Check(shared), D3DERR_INVALIDCALL);
    EXPECT_EQ(Check(unsorted), D3DERR_INVALIDCALL);
    EXPECT_EQ(Check(overlap), D3DERR_INVALIDCALL);
    DeclarationCaps caps;
    caps.sharedStreamOffsets = true;
    EXPECT_EQ(Check(shared, caps), D3D_OK);
    EXPECT_EQ(Check(unsorted, caps), D3D_OK);
    EXPECT_EQ(Check(overlap, caps), D3D_OK);
}

TEST(VertexDeclarationRulesTest, OrderIsPerStreamAndGapsAreAllowed) {
    // Stream 1 starting at 0 after stream 0's element at 12 is in order.
    EXPECT_EQ(Check({kPos, E(1, 0, D3DDECLTYPE_D3DCOLOR, kDef, D3DDECLUSAGE_COLOR),
                     E(0, 12, D3DDECLTYPE_FLOAT3, kDef, D3DDECLUSAGE_NORMAL)}),
              D3D_OK);
    // A gap (spec A2.31.1: Windows accepts it; only fixed function needs none).
    EXPECT_EQ(Check({kPos, E(0, 16, D3DDECLTYPE_FLOAT2, kDef, D3DDECLUSAGE_TEXCOORD)}), D3D_OK);
    // Exactly adjacent elements.
    EXPECT_EQ(Check({kPos, E(0, 12, D3DDECLTYPE_FLOAT2, kDef, D3DDECLUSAGE_TEXCOORD)}), D3D_OK);
}

TEST(VertexDeclarationRulesTest, StreamMustBeBelow16) {
    EXPECT_EQ(Check({E(15, 0, D3DDECLTYPE_FLOAT3, kDef, D3DDECLUSAGE_POSITION)}), D3D_OK);
    EXPECT_EQ(Check({E(16, 0, D3DDECLTYPE_FLOAT3, kDef, D3DDECLUSAGE_POSITION)}), D3DERR_INVALIDCALL);
    EXPECT_EQ(Check({E(0xFE, 0, D3DDECLTYPE_FLOAT3, kDef, D3DDECLUSAGE_POSITION)}), D3DERR_INVALIDCALL);
}

// Seed L1695: at most 64 elements (MAXD3DDECLLENGTH, end marker excluded).
TEST(VertexDeclarationRulesTest, SeedL1695AtMost64Elements) {
    Decl decl;
    // Usages 0..13 less POSITIONT (A2.30 rules), SAMPLE and TESSFACTOR
    // (method/type rules): 11 usages x 16 indices, FLOAT1 each, packed.
    const BYTE usages[] = {D3DDECLUSAGE_POSITION, D3DDECLUSAGE_BLENDWEIGHT, D3DDECLUSAGE_BLENDINDICES,
                           D3DDECLUSAGE_NORMAL,   D3DDECLUSAGE_PSIZE,       D3DDECLUSAGE_TEXCOORD,
                           D3DDECLUSAGE_TANGENT,  D3DDECLUSAGE_BINORMAL,    D3DDECLUSAGE_COLOR,
                           D3DDECLUSAGE_FOG,      D3DDECLUSAGE_DEPTH};
    for (BYTE usage : usages) {
        for (BYTE index = 0; index < 16; ++index) {
            decl.push_back(E(0, WORD(4 * decl.size()), D3DDECLTYPE_FLOAT1, kDef, usage, index));
        }
    }
    const Decl first64(decl.begin(), decl.begin() + 64);
    const Decl first65(decl.begin(), decl.begin() + 65);
    UINT count = 0;
    EXPECT_EQ(Check(first64, DeclarationCaps{}, &count), D3D_OK);
    EXPECT_EQ(count, 64u);
    EXPECT_EQ(Check(first65), D3DERR_INVALIDCALL);
    // No end marker at all within the 65 elements read: invalid, and nothing
    // past them is read.
    Decl noEnd(first65);
    EXPECT_EQ(ValidateDeclaration(noEnd.data(), DeclarationCaps{}, &count), D3DERR_INVALIDCALL);
}

// Seed L1697: usage index 0..15.
TEST(VertexDeclarationRulesTest, SeedL1697UsageIndexIsAtMost15) {
    EXPECT_EQ(Check({E(0, 0, D3DDECLTYPE_FLOAT2, kDef, D3DDECLUSAGE_TEXCOORD, 16)}), D3DERR_INVALIDCALL);
    EXPECT_EQ(Check({E(0, 0, D3DDECLTYPE_FLOAT2, kDef, D3DDECLUSAGE_TEXCOORD, 15)}), D3D_OK);
    EXPECT_EQ(Check({E(0, 0, D3DDECLTYPE_FLOAT2, kDef, D3DDECLUSAGE_TEXCOORD, 255)}), D3DERR_INVALIDCALL);
}

TEST(VertexDeclarationRulesTest, EnumValuesMustBeKnown) {
    // Types FLOAT1 (0) .. FLOAT16_4 (16) with DEFAULT are accepted.
    for (BYTE type = D3DDECLTYPE_FLOAT1; type <= D3DDECLTYPE_FLOAT16_4; ++type) {
        EXPECT_EQ(Check({E(0, 0, type, kDef, D3DDECLUSAGE_TEXCOORD)}), D3D_OK) << int(type);
    }
    EXPECT_EQ(Check({E(0, 0, 18, kDef, D3DDECLUSAGE_TEXCOORD)}), D3DERR_INVALIDCALL);
    // UNUSED only with UV / LOOKUPPRESAMPLED.
    EXPECT_EQ(Check({E(0, 0, D3DDECLTYPE_UNUSED, kDef, D3DDECLUSAGE_TEXCOORD)}), D3DERR_INVALIDCALL);
    EXPECT_EQ(Check({E(0, 0, D3DDECLTYPE_FLOAT2, 7, D3DDECLUSAGE_TEXCOORD)}, AllCaps()), D3DERR_INVALIDCALL);
    EXPECT_EQ(Check({E(0, 0, D3DDECLTYPE_FLOAT2, kDef, 14)}), D3DERR_INVALIDCALL);
    for (BYTE usage = D3DDECLUSAGE_POSITION; usage <= D3DDECLUSAGE_DEPTH; ++usage) {
        const BYTE type = usage == D3DDECLUSAGE_TESSFACTOR ? BYTE(D3DDECLTYPE_FLOAT1) : BYTE(D3DDECLTYPE_FLOAT4);
        EXPECT_EQ(Check({E(0, 0, type, kDef, usage)}), D3D_OK) << int(usage);
    }
}

// Seed L1717: TESSFACTOR only FLOAT1 with index 0.
TEST(VertexDeclarationRulesTest, SeedL1717TessFactorIsFloat1Index0) {
    EXPECT_EQ(Check({kPos, E(0, 12, D3DDECLTYPE_FLOAT2, kDef, D3DDECLUSAGE_TESSFACTOR)}), D3DERR_INVALIDCALL);
    EXPECT_EQ(Check({kPos, E(0, 12, D3DDECLTYPE_FLOAT1, kDef, D3DDECLUSAGE_TESSFACTOR)}), D3D_OK);
    EXPECT_EQ(Check({kPos, E(0, 12, D3DDECLTYPE_FLOAT1, kDef, D3DDECLUSAGE_TESSFACTOR, 1)}), D3DERR_INVALIDCALL);
}

// Seed L1705: SAMPLE exactly with LOOKUP / LOOKUPPRESAMPLED.
TEST(VertexDeclarationRulesTest, SeedL1705SampleGoesWithLookupMethods) {
    EXPECT_EQ(Check({kPos, E(0, 12, D3DDECLTYPE_FLOAT2, kDef, D3DDECLUSAGE_SAMPLE)}, AllCaps()), D3DERR_INVALIDCALL);
    EXPECT_EQ(Check({kPos, E(0, 12, D3DDECLTYPE_FLOAT2, D3DDECLMETHOD_LOOKUP, D3DDECLUSAGE_TEXCOORD)}, AllCaps()),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(Check({kPos, E(0, 12, D3DDECLTYPE_FLOAT2, D3DDECLMETHOD_LOOKUP, D3DDECLUSAGE_SAMPLE)}, AllCaps()),
              D3D_OK);
    EXPECT_EQ(Check({kPos, E(0, 0, D3DDECLTYPE_UNUSED, D3DDECLMETHOD_LOOKUPPRESAMPLED, D3DDECLUSAGE_SAMPLE)},
                    AllCaps()),
              D3D_OK);
}

// Seed L1703-L1709: one lookup element, DEFAULT elsewhere, FLOAT2..4 types,
// the type of an element at the same place.
TEST(VertexDeclarationRulesTest, SeedL1703LookupRules) {
    const DeclarationCaps caps = AllCaps();
    const D3DVERTEXELEMENT9 lookup = E(0, 12, D3DDECLTYPE_FLOAT2, D3DDECLMETHOD_LOOKUP, D3DDECLUSAGE_SAMPLE, 0);
    EXPECT_EQ(Check({kPos, lookup, E(0, 20, D3DDECLTYPE_FLOAT2, D3DDECLMETHOD_LOOKUP, D3DDECLUSAGE_SAMPLE, 1)},
                    caps),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(Check({kPos, lookup, E(0, 0, D3DDECLTYPE_UNUSED, D3DDECLMETHOD_LOOKUPPRESAMPLED, D3DDECLUSAGE_SAMPLE, 1)},
                    caps),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(Check({kPos, lookup, E(0, 20, D3DDECLTYPE_FLOAT3, D3DDECLMETHOD_CROSSUV, D3DDECLUSAGE_NORMAL)}, caps),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(Check({kPos, E(0, 12, D3DDECLTYPE_FLOAT1, D3DDECLMETHOD_LOOKUP, D3DDECLUSAGE_SAMPLE)}, caps),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(Check({kPos, E(0, 12, D3DDECLTYPE_D3DCOLOR, D3DDECLMETHOD_LOOKUP, D3DDECLUSAGE_SAMPLE)}, caps),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(Check({kPos, E(0, 12, D3DDECLTYPE_FLOAT4, D3DDECLMETHOD_LOOKUP, D3DDECLUSAGE_SAMPLE)}, caps), D3D_OK);
    // Reading the texture coordinates' data: same type is fine, another not.
    const D3DVERTEXELEMENT9 tex = E(0, 12, D3DDECLTYPE_FLOAT2, kDef, D3DDECLUSAGE_TEXCOORD);
    EXPECT_EQ(Check({kPos, tex, lookup}, caps), D3D_OK);
    EXPECT_EQ(Check({kPos, tex, E(0, 12, D3DDECLTYPE_FLOAT3, D3DDECLMETHOD_LOOKUP, D3DDECLUSAGE_SAMPLE)}, caps),
              D3DERR_INVALIDCALL);
}

// Seed L1711-L1713: tangent methods' types; UV / LOOKUPPRESAMPLED are
// UNUSED at stream 0 offset 0.
TEST(VertexDeclarationRulesTest, SeedL1711PatchMethodTypes) {
    const DeclarationCaps caps = AllCaps();
    const BYTE tangentTypes[] = {D3DDECLTYPE_FLOAT3, D3DDECLTYPE_FLOAT4, D3DDECLTYPE_D3DCOLOR, D3DDECLTYPE_UBYTE4,
                                 D3DDECLTYPE_SHORT4};
    for (BYTE method : {BYTE(D3DDECLMETHOD_PARTIALU), BYTE(D3DDECLMETHOD_PARTIALV), BYTE(D3DDECLMETHOD_CROSSUV)}) {
        for (BYTE type = D3DDECLTYPE_FLOAT1; type <= D3DDECLTYPE_UNUSED; ++type) {
            bool allowed = false;
            for (BYTE t : tangentTypes) allowed = allowed || t == type;
            EXPECT_EQ(Check({kPos, E(0, 12, type, method, D3DDECLUSAGE_NORMAL)}, caps),
                      allowed ? D3D_OK : D3DERR_INVALIDCALL)
                << int(method) << " " << int(type);
        }
    }
    EXPECT_EQ(Check({kPos, E(0, 0, D3DDECLTYPE_UNUSED, D3DDECLMETHOD_UV, D3DDECLUSAGE_TEXCOORD)}, caps), D3D_OK);
    EXPECT_EQ(Check({kPos, E(0, 12, D3DDECLTYPE_FLOAT2, D3DDECLMETHOD_UV, D3DDECLUSAGE_TEXCOORD)}, caps),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(Check({kPos, E(0, 12, D3DDECLTYPE_UNUSED, D3DDECLMETHOD_UV, D3DDECLUSAGE_TEXCOORD)}, caps),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(Check({kPos, E(1, 0, D3DDECLTYPE_UNUSED, D3DDECLMETHOD_UV, D3DDECLUSAGE_TEXCOORD)}, caps),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(Check({kPos, E(0, 4, D3DDECLTYPE_UNUSED, D3DDECLMETHOD_LOOKUPPRESAMPLED, D3DDECLUSAGE_SAMPLE)}, caps),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(Check({kPos, E(0, 0, D3DDECLTYPE_FLOAT2, D3DDECLMETHOD_LOOKUPPRESAMPLED, D3DDECLUSAGE_SAMPLE)}, caps),
              D3DERR_INVALIDCALL);
}

// Seed L1721: methods need the caps; soft9 reports none, so the device
// rejects every non-DEFAULT method.
TEST(VertexDeclarationRulesTest, SeedL1721MethodsNeedTheirCaps) {
    const DeclarationCaps none;
    EXPECT_EQ(Check({kPos, E(0, 12, D3DDECLTYPE_FLOAT3, D3DDECLMETHOD_PARTIALU, D3DDECLUSAGE_NORMAL)}, none),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(Check({kPos, E(0, 12, D3DDECLTYPE_FLOAT3, D3DDECLMETHOD_CROSSUV, D3DDECLUSAGE_NORMAL)}, none),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(Check({kPos, E(0, 0, D3DDECLTYPE_UNUSED, D3DDECLMETHOD_UV, D3DDECLUSAGE_TEXCOORD)}, none),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(Check({kPos, E(0, 12, D3DDECLTYPE_FLOAT2, D3DDECLMETHOD_LOOKUP, D3DDECLUSAGE_SAMPLE)}, none),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(Check({kPos, E(0, 0, D3DDECLTYPE_UNUSED, D3DDECLMETHOD_LOOKUPPRESAMPLED, D3DDECLUSAGE_SAMPLE)}, none),
              D3DERR_INVALIDCALL);
    D3DCAPS9 caps{};
    caps.DevCaps = D3DDEVCAPS_RTPATCHES;
    caps.DevCaps2 = D3DDEVCAPS2_DMAPNPATCH | D3DDEVCAPS2_VERTEXELEMENTSCANSHARESTREAMOFFSET;
    const DeclarationCaps from = soft9::DeclarationCapsFrom(caps);
    EXPECT_TRUE(from.rtPatches);
    EXPECT_TRUE(from.displacementMaps);
    EXPECT_FALSE(from.presampledDisplacement);
    EXPECT_TRUE(from.sharedStreamOffsets);
}

// Seed L1639-L1651: declarations with (POSITIONT, 0).
TEST(VertexDeclarationRulesTest, SeedL1639PositionTRestrictions) {
    const D3DVERTEXELEMENT9 posT = E(0, 0, D3DDECLTYPE_FLOAT4, kDef, D3DDECLUSAGE_POSITIONT);
    EXPECT_EQ(Check({posT, E(1, 0, D3DDECLTYPE_D3DCOLOR, kDef, D3DDECLUSAGE_COLOR)}), D3DERR_INVALIDCALL);
    EXPECT_EQ(Check({E(0, 16, D3DDECLTYPE_FLOAT4, kDef, D3DDECLUSAGE_POSITIONT),
                     E(0, 0, D3DDECLTYPE_D3DCOLOR, kDef, D3DDECLUSAGE_COLOR)}),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(Check({posT, E(0, 18, D3DDECLTYPE_D3DCOLOR, kDef, D3DDECLUSAGE_COLOR)}), D3DERR_INVALIDCALL);
    EXPECT_EQ(Check({posT, E(0, 16, D3DDECLTYPE_D3DCOLOR, kDef, D3DDECLUSAGE_COLOR),
                     E(0, 20, D3DDECLTYPE_D3DCOLOR, kDef, D3DDECLUSAGE_COLOR)}),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(Check({posT, E(0, 16, D3DDECLTYPE_FLOAT3, kDef, D3DDECLUSAGE_POSITION)}), D3DERR_INVALIDCALL);
    EXPECT_EQ(Check({posT, E(0, 16, D3DDECLTYPE_D3DCOLOR, kDef, D3DDECLUSAGE_COLOR),
                     E(0, 20, D3DDECLTYPE_FLOAT2, kDef, D3DDECLUSAGE_TEXCOORD)}),
              D3D_OK);
    // Only DEFAULT, even with every cap.
    EXPECT_EQ(Check({posT, E(0, 16, D3DDECLTYPE_FLOAT3, D3DDECLMETHOD_CROSSUV, D3DDECLUSAGE_NORMAL)}, AllCaps()),
              D3DERR_INVALIDCALL);
    // Increasing offsets even with the shared-offset cap.
    EXPECT_EQ(Check({posT, E(0, 0, D3DDECLTYPE_D3DCOLOR, kDef, D3DDECLUSAGE_COLOR)}, AllCaps()), D3DERR_INVALIDCALL);
    // (POSITION, 1) is not (POSITION, 0).
    EXPECT_EQ(Check({posT, E(0, 16, D3DDECLTYPE_FLOAT3, kDef, D3DDECLUSAGE_POSITION, 1)}), D3D_OK);
    // soft9 follows the ps_3_0 driver profile: texture coordinates may skip.
    EXPECT_EQ(Check({posT, E(0, 16, D3DDECLTYPE_FLOAT2, kDef, D3DDECLUSAGE_TEXCOORD, 1)}), D3D_OK);
}

}  // namespace
