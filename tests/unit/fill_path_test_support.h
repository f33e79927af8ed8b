// What the fused fill path tests (diffuse_fill_path_test,
// texture_fill_path_test, shader_fill_path_test) share: the render states
// of their draws and the fog states of their fog cases. Each test keeps its
// own list of cases.
#pragma once

#include "core/raster/pixel_fog.h"

#include <d3d9.h>

#include <vector>

namespace soft9 {
namespace fill_path_test {

// D3D9's render states with the depth test LESS (when on) and z writes,
// SRCALPHA / INVSRCALPHA ADD blending (when on), the stencil test off and
// every channel written; alphaOne adds the separate alpha blend ONE /
// INVSRCALPHA (Dear ImGui's state).
inline std::vector<DWORD> FillRenderStates(bool blend, bool depthTest, bool alphaOne = false) {
    std::vector<DWORD> rs(256, 0);
    rs[D3DRS_ZENABLE] = depthTest ? D3DZB_TRUE : D3DZB_FALSE;
    rs[D3DRS_ZFUNC] = D3DCMP_LESS;
    rs[D3DRS_ZWRITEENABLE] = TRUE;
    rs[D3DRS_ALPHAFUNC] = D3DCMP_ALWAYS;
    rs[D3DRS_ALPHABLENDENABLE] = blend ? TRUE : FALSE;
    rs[D3DRS_SRCBLEND] = D3DBLEND_SRCALPHA;
    rs[D3DRS_DESTBLEND] = D3DBLEND_INVSRCALPHA;
    rs[D3DRS_BLENDOP] = D3DBLENDOP_ADD;
    rs[D3DRS_BLENDFACTOR] = 0xFFFFFFFFu;
    rs[D3DRS_SEPARATEALPHABLENDENABLE] = alphaOne ? TRUE : FALSE;
    rs[D3DRS_SRCBLENDALPHA] = D3DBLEND_ONE;
    rs[D3DRS_DESTBLENDALPHA] = D3DBLEND_INVSRCALPHA;
    rs[D3DRS_BLENDOPALPHA] = D3DBLENDOP_ADD;
    for (D3DRENDERSTATETYPE s : {D3DRS_STENCILFUNC, D3DRS_CCW_STENCILFUNC}) rs[s] = D3DCMP_ALWAYS;
    rs[D3DRS_STENCILMASK] = rs[D3DRS_STENCILWRITEMASK] = 0xFFFFFFFFu;
    rs[D3DRS_COLORWRITEENABLE] = 0xF;
    return rs;
}

struct FogCase {
    const char* name;
    PixelFogState state;
    bool factorVarying;  // the draw interpolates the vertex fog factor
};

// Table fog (D3DRS_FOGTABLEMODE) from z, or from w with useW.
inline PixelFogState TableFog(DWORD mode, bool useW, float start, float end, float density) {
    PixelFogState state;
    state.fogEnable = true;
    state.tableMode = mode;
    state.useW = useW;
    state.start = start;
    state.end = end;
    state.density = density;
    state.color = 0x80FF8020u;
    return state;
}

// Vertex fog: the interpolated fog factor.
inline PixelFogState VertexFog() {
    PixelFogState state;
    state.fogEnable = true;
    state.vertexFog = true;
    state.color = 0x00406080u;
    return state;
}

}  // namespace fill_path_test
}  // namespace soft9
