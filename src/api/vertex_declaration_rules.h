// The rules CreateVertexDeclaration checks (spec partA2 A2.27-A2.31).
#pragma once

#include <d3d9.h>

namespace soft9 {

// What the device reports that widens or narrows the rules.
struct DeclarationCaps {
    bool sharedStreamOffsets = false;    // D3DDEVCAPS2_VERTEXELEMENTSCANSHARESTREAMOFFSET
    bool rtPatches = false;              // D3DDEVCAPS_RTPATCHES: PARTIALU/PARTIALV/CROSSUV/UV
    bool displacementMaps = false;       // D3DDEVCAPS2_DMAPNPATCH: LOOKUP
    bool presampledDisplacement = false; // D3DDEVCAPS2_PRESAMPLEDDMAPNPATCH: LOOKUPPRESAMPLED
};

DeclarationCaps DeclarationCapsFrom(const D3DCAPS9& caps);

// D3D9's stream count limit; an element's Stream must be below it.
constexpr UINT kMaxVertexStreams = 16;

// Bytes of one element of `type` (0 for D3DDECLTYPE_UNUSED and unknown types).
UINT DeclTypeSize(BYTE type);

// Checks the declaration at `elements`, ended by an element with Stream
// 0xFF (either D3DDECL_END() or the seed's {0xFF,0,0,0,0,0}), and reads no
// element past the end marker or past MAXD3DDECLLENGTH + 1 elements. On
// success *count is the number of elements before the end marker.
// Returns D3DERR_INVALIDCALL when any rule is broken:
//  - the end marker within MAXD3DDECLLENGTH (64) elements;
//  - Stream < 16, Offset a multiple of 4;
//  - Type, Method, Usage known values, UsageIndex 0..15;
//  - each (Usage, UsageIndex) pair once;
//  - per stream, elements sorted by offset without overlap (any layout when
//    the shared-offset cap is set; UV, LOOKUP and LOOKUPPRESAMPLED elements
//    read no stream data and are left out);
//  - TESSFACTOR only FLOAT1 with index 0;
//  - SAMPLE exactly with LOOKUP/LOOKUPPRESAMPLED; at most one such element,
//    and then every other element DEFAULT; LOOKUP types FLOAT2..FLOAT4, and
//    the type of an element at the same stream and offset;
//  - PARTIALU/PARTIALV/CROSSUV types FLOAT3, FLOAT4, D3DCOLOR, UBYTE4,
//    SHORT4; UV and LOOKUPPRESAMPLED type UNUSED, stream 0, offset 0; UNUSED
//    with no other method;
//  - methods other than DEFAULT only when the caps report what they need;
//  - with (POSITIONT,0): stream 0 only, increasing offsets, DEFAULT only, no
//    (POSITION,0). soft9 applies the ps_3_0 driver profile of A2.30 (any
//    element types, texture coordinates may have gaps): the rasterizer reads
//    any layout, and the gap rule is a pre-ps_3_0 driver limit.
// An empty declaration (only the end marker) is accepted.
HRESULT ValidateDeclaration(const D3DVERTEXELEMENT9* elements, const DeclarationCaps& caps, UINT* count);

}  // namespace soft9
