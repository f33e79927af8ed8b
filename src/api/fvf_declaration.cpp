#include "api/fvf_declaration.h"

namespace soft9 {
namespace {

// Appends one stream-0, DEFAULT-method element at the running offset.
class ElementList {
public:
    void Add(BYTE type, UINT size, BYTE usage, BYTE usageIndex = 0) {
        D3DVERTEXELEMENT9 element = {0, WORD(offset_), type, D3DDECLMETHOD_DEFAULT, usage, usageIndex};
        elements_.push_back(element);
        offset_ += size;
    }
    std::vector<D3DVERTEXELEMENT9> Finish() {
        const D3DVERTEXELEMENT9 end = D3DDECL_END();
        elements_.push_back(end);
        return std::move(elements_);
    }

private:
    std::vector<D3DVERTEXELEMENT9> elements_;
    UINT offset_ = 0;
};

// FLOAT1..FLOAT4 for 1..4 floats.
BYTE FloatType(UINT floats) { return BYTE(D3DDECLTYPE_FLOAT1 + (floats - 1)); }

void AddBlending(DWORD fvf, DWORD position, ElementList* list) {
    // XYZB1..XYZB5: 1..5 "betas" after the FLOAT3 position.
    const UINT betas = (position - D3DFVF_XYZB1) / 2 + 1;
    const DWORD lastBeta = fvf & (D3DFVF_LASTBETA_UBYTE4 | D3DFVF_LASTBETA_D3DCOLOR);
    if (betas == 5) {
        // Always four FLOAT4 weights; the fifth beta is the indices.
        list->Add(D3DDECLTYPE_FLOAT4, 16, D3DDECLUSAGE_BLENDWEIGHT);
        const BYTE indices = lastBeta == D3DFVF_LASTBETA_UBYTE4     ? BYTE(D3DDECLTYPE_UBYTE4)
                             : lastBeta == D3DFVF_LASTBETA_D3DCOLOR ? BYTE(D3DDECLTYPE_D3DCOLOR)
                                                                    : BYTE(D3DDECLTYPE_FLOAT1);
        list->Add(indices, 4, D3DDECLUSAGE_BLENDINDICES);
        return;
    }
    if (!lastBeta) {
        list->Add(FloatType(betas), 4 * betas, D3DDECLUSAGE_BLENDWEIGHT);
        return;
    }
    // The last beta becomes the indices; FLOAT(n-1) weights, none for n = 1.
    if (betas > 1) list->Add(FloatType(betas - 1), 4 * (betas - 1), D3DDECLUSAGE_BLENDWEIGHT);
    list->Add(lastBeta == D3DFVF_LASTBETA_UBYTE4 ? BYTE(D3DDECLTYPE_UBYTE4) : BYTE(D3DDECLTYPE_D3DCOLOR), 4,
              D3DDECLUSAGE_BLENDINDICES);
}

}  // namespace

std::vector<D3DVERTEXELEMENT9> FvfToDeclaration(DWORD fvf) {
    ElementList list;
    const DWORD position = fvf & D3DFVF_POSITION_MASK;
    if (position == D3DFVF_XYZRHW) {
        list.Add(D3DDECLTYPE_FLOAT4, 16, D3DDECLUSAGE_POSITIONT);
    } else if (position == D3DFVF_XYZW) {
        list.Add(D3DDECLTYPE_FLOAT4, 16, D3DDECLUSAGE_POSITION);
    } else if (position != 0) {
        list.Add(D3DDECLTYPE_FLOAT3, 12, D3DDECLUSAGE_POSITION);
        if (position != D3DFVF_XYZ) AddBlending(fvf, position, &list);
    }
    if (fvf & D3DFVF_NORMAL) list.Add(D3DDECLTYPE_FLOAT3, 12, D3DDECLUSAGE_NORMAL);
    if (fvf & D3DFVF_PSIZE) list.Add(D3DDECLTYPE_FLOAT1, 4, D3DDECLUSAGE_PSIZE);
    if (fvf & D3DFVF_DIFFUSE) list.Add(D3DDECLTYPE_D3DCOLOR, 4, D3DDECLUSAGE_COLOR, 0);
    if (fvf & D3DFVF_SPECULAR) list.Add(D3DDECLTYPE_D3DCOLOR, 4, D3DDECLUSAGE_COLOR, 1);
    const UINT sets = (fvf & D3DFVF_TEXCOUNT_MASK) >> D3DFVF_TEXCOUNT_SHIFT;
    for (UINT set = 0; set < sets && set < 8; ++set) {
        // D3DFVF_TEXTUREFORMAT1..4 are 3, 0, 1, 2 in the two bits of the set.
        static constexpr UINT kFloats[4] = {2, 3, 4, 1};
        const UINT floats = kFloats[(fvf >> (16 + 2 * set)) & 3];
        list.Add(FloatType(floats), 4 * floats, D3DDECLUSAGE_TEXCOORD, BYTE(set));
    }
    return list.Finish();
}

DWORD FvfForDeclaration(const D3DVERTEXELEMENT9* elements, UINT count) {
    if (count != 1) return 0;
    const D3DVERTEXELEMENT9& e = elements[0];
    if (e.Stream != 0 || e.Offset != 0 || e.Method != D3DDECLMETHOD_DEFAULT || e.UsageIndex != 0) return 0;
    if (e.Usage == D3DDECLUSAGE_POSITION && e.Type == D3DDECLTYPE_FLOAT3) return D3DFVF_XYZ;
    if (e.Usage == D3DDECLUSAGE_POSITIONT && e.Type == D3DDECLTYPE_FLOAT4) return D3DFVF_XYZRHW;
    return 0;
}

}  // namespace soft9
