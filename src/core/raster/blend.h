// Frame-buffer alpha blending of a 2x2 quad (spec partB2 sections 12-13,
// partA2 A2.9):
//
//   color = (src.rgb * srcFactor.rgb) OP (dst.rgb * destFactor.rgb)
//   alpha = (src.a * srcFactorA) OPALPHA (dst.a * destFactorA)
//
// with the D3DBLEND factor table of partB2 section 12 (s = source, d =
// destination, k = D3DRS_BLENDFACTOR):
//   ZERO 0, ONE 1, SRCCOLOR s, INVSRCCOLOR 1-s, SRCALPHA As, INVSRCALPHA
//   1-As, DESTALPHA Ad, INVDESTALPHA 1-Ad, DESTCOLOR d, INVDESTCOLOR 1-d,
//   SRCALPHASAT (f, f, f, 1) with f = min(As, 1-Ad), BLENDFACTOR k,
//   INVBLENDFACTOR 1-k; the alpha channel of a "color" factor takes the
//   alpha component (SRCCOLOR for alpha is As).
//   BOTHSRCALPHA / BOTHINVSRCALPHA as the source factor set both factors
//   (source As and destination 1-As, or 1-As and As), whatever the
//   destination factor says; as a destination factor (D3D9 leaves it
//   undefined) soft9 reads them as SRCALPHA / INVSRCALPHA.
//   SRCCOLOR2 / INVSRCCOLOR2 (dual-source, D3D9Ex) are not supported; they
//   and any other undefined value read as ONE for a source and ZERO for a
//   destination factor (the defaults, so the pixel is written as is).
// and the D3DBLENDOP operations ADD s*fs + d*fd, SUBTRACT s*fs - d*fd,
// REVSUBTRACT d*fd - s*fs, MIN min(s, d), MAX max(s, d) (MIN and MAX ignore
// the factors, as D3D9 defines them); an undefined op reads as ADD.
//
// Without SEPARATEALPHABLENDENABLE the alpha channel uses SRCBLEND,
// DESTBLEND and BLENDOP; with it SRCBLENDALPHA, DESTBLENDALPHA and
// BLENDOPALPHA (the printed formula of the seed is wrong, partB2 section 13
// [INTERPRET]: the second term uses the destination alpha). Blending only
// happens with ALPHABLENDENABLE.
//
// UNORM targets clamp: the source color and the result are saturated to
// 0..1 (the destination is in range already). Float targets keep values
// outside 0..1 (clampToUnit false).
#pragma once

#include "core/raster/output_merger_quad.h"

#include <d3d9.h>

namespace soft9 {

struct BlendState {
    bool enable = false;                   // D3DRS_ALPHABLENDENABLE
    DWORD srcBlend = D3DBLEND_ONE;         // D3DRS_SRCBLEND
    DWORD destBlend = D3DBLEND_ZERO;       // D3DRS_DESTBLEND
    DWORD blendOp = D3DBLENDOP_ADD;        // D3DRS_BLENDOP
    bool separateAlpha = false;            // D3DRS_SEPARATEALPHABLENDENABLE
    DWORD srcBlendAlpha = D3DBLEND_ONE;    // D3DRS_SRCBLENDALPHA
    DWORD destBlendAlpha = D3DBLEND_ZERO;  // D3DRS_DESTBLENDALPHA
    DWORD blendOpAlpha = D3DBLENDOP_ADD;   // D3DRS_BLENDOPALPHA
    D3DCOLOR blendFactor = 0xFFFFFFFFu;    // D3DRS_BLENDFACTOR
};

// The inputs a factor reads.
struct BlendInputs {
    const QuadColor* src;
    const QuadColor* dst;
    float k[4];  // BLENDFACTOR r, g, b, a
};

// Writes the factor of the rgb channels (into out->r/g/b) or of alpha (into
// out, four values).
using BlendColorFactorFn = void (*)(const BlendInputs& in, QuadColor* out);
using BlendAlphaFactorFn = void (*)(const BlendInputs& in, float* out);
// out = s * fs OP d * fd for one channel of four pixels.
using BlendOpFn = void (*)(const float* s, const float* fs, const float* d, const float* fd, float* out);

// Built once per draw by MakeBlendSetup.
struct BlendSetup {
    bool enabled = false;  // false: the (clamped) source is written as is
    bool clampToUnit = true;
    float k[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    BlendColorFactorFn srcColor = nullptr, destColor = nullptr;
    BlendAlphaFactorFn srcAlpha = nullptr, destAlpha = nullptr;
    BlendOpFn colorOp = nullptr, alphaOp = nullptr;
    // The factors are SRCALPHA and INVSRCALPHA for color and alpha, the ops
    // ADD, the target UNORM: the common "source over" of 2D content, which
    // the output merger may run fused with the load and store
    // (BlendSourceAlphaOverQuad); the same formula, the same bits.
    bool sourceAlphaOver = false;
    // The same color blend with alpha blended ONE / INVSRCALPHA ADD
    // (SEPARATEALPHABLENDENABLE: a + d * (1 - a), the alpha of premultiplied
    // "over"; Dear ImGui's dx9 backend sets it), the target UNORM.
    bool sourceAlphaOverAlphaOne = false;
};

// clampToUnit: the target is UNORM (not a float format).
BlendSetup MakeBlendSetup(const BlendState& state, bool clampToUnit);

// Saturates the source for a UNORM target (also NaN -> 0); nothing for float
// targets. The output merger calls it whether or not blending is on.
void ClampSourceQuad(const BlendSetup& setup, QuadColor* color);

// out = blend(src, dst) for the four pixels; src already clamped by
// ClampSourceQuad. Only for setup.enabled; out must not be src or dst.
void BlendQuad(const BlendSetup& setup, const QuadColor& src, const QuadColor& dst, QuadColor* out);

}  // namespace soft9
