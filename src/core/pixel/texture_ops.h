// The fixed-function texture blending operations (D3DTEXTUREOP) and the bump
// environment-map coordinate perturbation, evaluated on one 2x2 quad of
// pixels at a time in structure-of-arrays form (design.md: the pixel path
// runs on quads, state decisions are made once per batch, never per pixel).
//
// Every operation follows the D3DTEXTUREOP reference page (formulas below,
// per channel; Arg0/1/2 are COLORARG0/1/2 or ALPHAARG0/1/2 after their
// COMPLEMENT / ALPHAREPLICATE modifiers). Fixed function works in the 0..1
// range: every stage result is saturated to 0..1, so MODULATE2X/4X,
// ADD, ADDSIGNED(2X), SUBTRACT, ADDSMOOTH, MULTIPLYADD and the *_ADD* ops
// clamp (spec/partD D32 [TEST]: ADD saturates; D38: 255 + 255 stays 255).
// Intermediate values inside one operation are not clamped.
//
//   SELECTARG1           Arg1
//   SELECTARG2           Arg2
//   MODULATE / 2X / 4X   Arg1 * Arg2, times 1 / 2 / 4
//   ADD                  Arg1 + Arg2
//   ADDSIGNED / 2X       Arg1 + Arg2 - 0.5, times 1 / 2
//   SUBTRACT             Arg1 - Arg2
//   ADDSMOOTH            Arg1 + Arg2 - Arg1 * Arg2
//   BLEND*ALPHA          Arg1 * A + Arg2 * (1 - A), A = diffuse alpha
//                        (BLENDDIFFUSEALPHA), this stage's texture alpha
//                        (BLENDTEXTUREALPHA), TEXTUREFACTOR alpha
//                        (BLENDFACTORALPHA), the previous stage's alpha
//                        (BLENDCURRENTALPHA); A is the raw source alpha
//   BLENDTEXTUREALPHAPM  Arg1 + Arg2 * (1 - A), A = this stage's texture alpha
//   PREMODULATE          "modulate this texture stage with the next texture
//                        stage": the page gives no formula; soft9 computes
//                        Arg1 * (next stage's texture), and Arg1 where the
//                        next stage has no texture (documented choice)
//   MODULATEALPHA_ADDCOLOR     Arg1.rgb + Arg1.a * Arg2.rgb
//   MODULATECOLOR_ADDALPHA     Arg1.rgb * Arg2.rgb + Arg1.a
//   MODULATEINVALPHA_ADDCOLOR  (1 - Arg1.a) * Arg2.rgb + Arg1.rgb
//   MODULATEINVCOLOR_ADDALPHA  (1 - Arg1.rgb) * Arg2.rgb + Arg1.a
//                        (these four are color operations; used as an alpha
//                        operation, which D3D9 leaves undefined, the same
//                        formula runs on the alpha channel)
//   DOTPRODUCT3          sum over r, g, b of (2 Arg1 - 1) * (2 Arg2 - 1):
//                        the arguments are read as signed, (x - 0.5) * 2, the
//                        way D3D9 hardware and the reference rasterizer map
//                        0..1 texels to -1..1 normals; the saturated sum goes
//                        to every channel. As a color operation it also
//                        replaces the stage's alpha ("replicate the sum to all
//                        color channels, including alpha"); the cascade does
//                        that.
//   MULTIPLYADD          Arg0 + Arg1 * Arg2
//   LERP                 Arg0 * Arg1 + (1 - Arg0) * Arg2
//   BUMPENVMAP(LUMINANCE)  not a blend: the stage perturbs the next stage's
//                        texture coordinates (PerturbBumpCoordinates) and
//                        leaves CURRENT as it was (D3DTA reference: after a
//                        bump stage, CURRENT is the result of the stage
//                        before it). ApplyTextureOp does not handle it.
//   DISABLE              ends the cascade (the setup stops there).
#pragma once

#include <d3d9.h>

namespace soft9 {

// The pixels evaluated together: one 2x2 quad, pixel i at (x + (i & 1),
// y + (i >> 1)) of the quad's top-left pixel (the same order and layout as
// the output merger's quad colors).
inline constexpr unsigned kTextureStageLanes = 4;

// Colors of the quad's pixels, one array per channel, values 0..1.
struct StageColors {
    float r[kTextureStageLanes], g[kTextureStageLanes], b[kTextureStageLanes], a[kTextureStageLanes];

    float* Channel(unsigned c) { return c == 0 ? r : c == 1 ? g : c == 2 ? b : a; }
    const float* Channel(unsigned c) const { return c == 0 ? r : c == 1 ? g : c == 2 ? b : a; }
};

// The same color in every pixel.
StageColors BroadcastStageColor(float r, float g, float b, float a);
// A D3DCOLOR (A8R8G8B8) as 0..1 floats, in every pixel.
StageColors BroadcastStageColor(D3DCOLOR color);

// What one operation reads. Pointers the operation does not use may be null
// (TextureOpReadsArgument says which arguments it uses).
struct TextureOpInputs {
    const StageColors* argument[3] = {nullptr, nullptr, nullptr};  // Arg0, Arg1, Arg2
    // The weight A of the BLEND*ALPHA and BLENDTEXTUREALPHAPM operations.
    const float* blendAlpha = nullptr;
    // PREMODULATE: the next stage's texture color; null reads as white.
    const StageColors* nextTexture = nullptr;
};

// Whether op is one of the D3DTEXTUREOP blend operations ApplyTextureOp
// evaluates (everything from SELECTARG1 to LERP except the two bump ops).
inline bool IsBumpTextureOp(D3DTEXTUREOP op) {
    return op == D3DTOP_BUMPENVMAP || op == D3DTOP_BUMPENVMAPLUMINANCE;
}
inline bool IsBlendTextureOp(D3DTEXTUREOP op) {
    return op >= D3DTOP_SELECTARG1 && op <= D3DTOP_LERP && !IsBumpTextureOp(op);
}

// The arguments op reads, bit i for ARGi: SELECTARG1 and PREMODULATE Arg1,
// SELECTARG2 Arg2, MULTIPLYADD and LERP all three, every other blend Arg1
// and Arg2; no blend none. (Inline: the cascade asks per quad.)
inline unsigned TextureOpArgumentMask(D3DTEXTUREOP op) {
    if (!IsBlendTextureOp(op)) return 0;
    switch (op) {
    case D3DTOP_SELECTARG1:
    case D3DTOP_PREMODULATE: return 2u;
    case D3DTOP_SELECTARG2: return 4u;
    case D3DTOP_MULTIPLYADD:
    case D3DTOP_LERP: return 7u;
    default: return 6u;
    }
}

// Whether op reads argument index (0, 1 or 2: ARG0, ARG1, ARG2).
inline bool TextureOpReadsArgument(D3DTEXTUREOP op, unsigned index) {
    return index < 3 && ((TextureOpArgumentMask(op) >> index) & 1u) != 0;
}

// Evaluates a blend operation on channels [firstChannel, endChannel) (0..3 =
// r, g, b, a) and writes the saturated result to those channels of out; the
// other channels of out are untouched. out may not alias an input.
void ApplyTextureOp(D3DTEXTUREOP op, const TextureOpInputs& inputs, unsigned firstChannel, unsigned endChannel,
                    StageColors& out);

// The bump-map stage's parameters (its D3DTSS_BUMPENVMAT00..11,
// BUMPENVLSCALE and BUMPENVLOFFSET, as floats).
struct BumpEnvironment {
    float m00 = 0, m01 = 0, m10 = 0, m11 = 0;
    float luminanceScale = 0, luminanceOffset = 0;
    bool luminance = false;  // D3DTOP_BUMPENVMAPLUMINANCE
};

// Bump Mapping Formulas (Direct3D 9): the bump map texel gives du (r) and
// dv (g), signed; du' = du * M00 + dv * M10, dv' = du * M01 + dv * M11 are
// added to the next stage's texture coordinates u and v (in place).
void PerturbBumpCoordinates(const BumpEnvironment& bump, const StageColors& bumpTexel, float u[kTextureStageLanes],
                            float v[kTextureStageLanes]);
// With BUMPENVMAPLUMINANCE, L' = L * LSCALE + LOFFSET (L: the bump texel's
// luminance, which the texel codec puts in b) modulates the color (r, g, b)
// of the next stage's texture. L' is saturated to 0..1 like every fixed-
// function value. With BUMPENVMAP, L' = 1 and nothing changes.
void ApplyBumpLuminance(const BumpEnvironment& bump, const StageColors& bumpTexel, StageColors& environmentTexel);

}  // namespace soft9
