#include "api/vertex_buffer_fvf.h"

namespace soft9 {
namespace {

constexpr DWORD kFreeReservedBit = 0x2000;  // D3DFVF_RESERVED2 less the bit XYZW uses

bool HasBlendWeights(DWORD position) { return position >= D3DFVF_XYZB1 && position <= D3DFVF_XYZB5; }

UINT TexCoordSetCount(DWORD fvf) { return (fvf & D3DFVF_TEXCOUNT_MASK) >> D3DFVF_TEXCOUNT_SHIFT; }

}  // namespace

bool IsValidFvf(DWORD fvf) {
    if (fvf == 0 || (fvf & (D3DFVF_RESERVED0 | kFreeReservedBit))) return false;
    const DWORD position = fvf & D3DFVF_POSITION_MASK;
    const bool knownPosition = position == 0 || position == D3DFVF_XYZ || position == D3DFVF_XYZRHW ||
                               position == D3DFVF_XYZW || HasBlendWeights(position);
    if (!knownPosition) return false;
    if (position == D3DFVF_XYZRHW && (fvf & D3DFVF_NORMAL)) return false;
    if (TexCoordSetCount(fvf) > 8) return false;
    const DWORD lastBeta = fvf & (D3DFVF_LASTBETA_UBYTE4 | D3DFVF_LASTBETA_D3DCOLOR);
    if (lastBeta && (!HasBlendWeights(position) || lastBeta == (D3DFVF_LASTBETA_UBYTE4 | D3DFVF_LASTBETA_D3DCOLOR)))
        return false;
    return true;
}

UINT FvfVertexSize(DWORD fvf) {
    UINT size = 0;
    const DWORD position = fvf & D3DFVF_POSITION_MASK;
    if (position == D3DFVF_XYZ) size += 12;
    if (position == D3DFVF_XYZRHW || position == D3DFVF_XYZW) size += 16;
    if (HasBlendWeights(position)) size += 12 + 4 * ((position - D3DFVF_XYZB1) / 2 + 1);
    if (fvf & D3DFVF_NORMAL) size += 12;
    if (fvf & D3DFVF_PSIZE) size += 4;
    if (fvf & D3DFVF_DIFFUSE) size += 4;
    if (fvf & D3DFVF_SPECULAR) size += 4;
    const UINT sets = TexCoordSetCount(fvf);
    for (UINT set = 0; set < sets && set < 8; ++set) {
        // D3DFVF_TEXTUREFORMAT1..4 are 3, 0, 1, 2 in the two bits of the set.
        static constexpr UINT kFloats[4] = {2, 3, 4, 1};
        size += 4 * kFloats[(fvf >> (16 + 2 * set)) & 3];
    }
    return size;
}

}  // namespace soft9
