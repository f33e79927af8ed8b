// Flexible vertex format (D3DFVF) codes: which are valid and how many bytes
// one vertex of a valid code takes. CreateVertexBuffer needs both; the draw
// code (issue 4) reuses them.
#pragma once

#include <d3d9.h>

namespace soft9 {

// A non-zero FVF code D3D9 can describe vertices with:
//  - D3DFVF_RESERVED0 (0x1) and the free bit of D3DFVF_RESERVED2 (0x2000)
//    are clear;
//  - the position field (D3DFVF_POSITION_MASK) is none, XYZ, XYZRHW,
//    XYZB1..XYZB5 or XYZW;
//  - "D3DFVF_XYZRHW ... cannot be used with ... D3DFVF_NORMAL" (D3DFVF);
//  - at most 8 texture coordinate sets (D3DFVF_TEX0..TEX8);
//  - the LASTBETA flags need blend weights (XYZB1..XYZB5), and only one.
// 0 is not an FVF code (it makes a non-FVF buffer) and answers false.
bool IsValidFvf(DWORD fvf);

// Bytes of one vertex of a valid FVF code: position (12, 16 for XYZRHW and
// XYZW, 12 + 4 per blend weight), normal 12, point size 4, diffuse 4,
// specular 4, and per texture set 1 to 4 floats (D3DFVF_TEXCOORDSIZEn).
UINT FvfVertexSize(DWORD fvf);

}  // namespace soft9
