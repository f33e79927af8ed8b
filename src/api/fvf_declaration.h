// The vertex declaration D3D9 builds for an FVF code (SetFVF), and the FVF
// GetFVF reports for a declaration the application set.
#pragma once

#include <d3d9.h>

#include <vector>

namespace soft9 {

// The elements of the declaration equivalent to a valid FVF code
// (IsValidFvf), D3DDECL_END() included, by the "FVF to Decl" table: all in
// stream 0 with D3DDECLMETHOD_DEFAULT, in the order position, blend weights,
// blend indices, normal, point size, diffuse, specular, texture sets 0..n-1,
// tightly packed (so the last offset plus its size is FvfVertexSize(fvf)).
//
// XYZB2|LASTBETA_D3DCOLOR follows the seed's table (FLOAT1 weight, D3DCOLOR
// indices), not the Windows quirk the spec notes (D3DCOLOR weight, UBYTE4
// indices); both are 20 bytes.
std::vector<D3DVERTEXELEMENT9> FvfToDeclaration(DWORD fvf);

// The FVF GetFVF answers after SetVertexDeclaration of an application
// declaration (`count` elements, end marker excluded). Windows answers 0 for
// most declarations; only a lone (POSITION,0) FLOAT3 (D3DFVF_XYZ) or a lone
// (POSITIONT,0) FLOAT4 (D3DFVF_XYZRHW) element at stream 0 offset 0 maps.
DWORD FvfForDeclaration(const D3DVERTEXELEMENT9* elements, UINT count);

}  // namespace soft9
