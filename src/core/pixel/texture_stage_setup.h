// The per-draw description of the fixed-function texture stage cascade
// ("texture blending", spec/partD D28-D39): built once per draw from the
// D3DTSS_* values of the 8 stages, D3DRS_TEXTUREFACTOR and which stages have
// a texture bound, so that evaluating a quad (texture_stage_cascade.h) makes
// no state lookups: every argument is resolved to where its value comes
// from, constants are pre-broadcast with their modifiers applied, and the
// stage count says where the cascade ends.
//
// The rules, as resolved here:
// - Stages run in increasing order; the first stage whose COLOROP is
//   D3DTOP_DISABLE ends the cascade, that stage included (spec/partD,
//   R-29.8a). COLOROP DISABLE on stage 0 turns texturing off: the output is
//   the diffuse color. A COLOROP value D3D9 does not define ends it too.
// - A stage with no texture bound whose COLORARG1 is D3DTA_TEXTURE ends the
//   cascade, that stage included (Microsoft's "Texture Blending" page and
//   spec/partD R-29.8c). soft9 exempts COLOROP SELECTARG2, which does not
//   read Arg1 (the PC behaviour other implementations observed, e.g.
//   Cxbx-Reloaded PR 2201). Wine 8 does not follow the Microsoft rule (a
//   probe showed it passing such a stage's color through and running the
//   later stages); the Microsoft text wins.
// - D3DTA_TEXTURE on a stage with no texture bound, anywhere the cascade still
//   reads it (COLORARG0/2, the ALPHAARGs, the texture alpha of
//   BLENDTEXTUREALPHA(PM)), reads as D3DTA_DIFFUSE: Microsoft's
//   D3DTSS_COLORARG1/ALPHAARG1 reference, "If no texture is set for this
//   stage, the default argument is D3DTA_DIFFUSE". (spec/partD D29
//   [INTERPRET] suggested (0,0,0,1); Wine passes the operation through
//   instead, and reads texture alpha 1 for BLENDTEXTUREALPHA; the Microsoft
//   text wins.)
// - D3DTA_CURRENT is the previous stage's result, the diffuse color at stage
//   0. A bump stage (BUMPENVMAP/LUMINANCE) writes no result, so after it
//   CURRENT is still the result of the stage before it (D3DTA reference).
// - ALPHAOP DISABLE while COLOROP is enabled is undefined in D3D9:
//   soft9 keeps the CURRENT alpha (spec/partD D30 [INTERPRET]); an ALPHAOP
//   value D3D9 does not define or a bump op as ALPHAOP does the same.
// - RESULTARG D3DTA_TEMP sends the stage's result to the temporary register
//   (initially 0,0,0,0, D3DTSS_COLORARG1 reference) and leaves CURRENT;
//   any other value writes CURRENT.
// - An argument selector D3D9 does not define (7..15) reads CURRENT.
#pragma once

#include "core/pixel/texture_ops.h"

#include <d3d9.h>

#include <array>
#include <cstdint>

namespace soft9 {

inline constexpr unsigned kTextureStageCount = 8;
// D3DTSS_CONSTANT (32) is the highest stage state: the layout of
// TextureStageState::stages (src/api/texture_stage_state.h).
inline constexpr unsigned kTextureStageStateCount = 33;
using TextureStageStateValues = std::array<std::array<DWORD, kTextureStageStateCount>, kTextureStageCount>;

// Where an argument's value comes from once the setup resolved it.
enum class StageArgumentSource : uint8_t {
    Diffuse,   // the interpolated diffuse color
    Current,   // the cascade's current color (diffuse at stage 0)
    Texture,   // this stage's sampled texel
    Specular,  // the interpolated specular color
    Temp,      // the temporary register
    Constant,  // TFACTOR or CONSTANT: `constant` holds it, modifiers applied
};

struct StageArgument {
    StageArgumentSource source = StageArgumentSource::Current;
    bool complement = false;      // D3DTA_COMPLEMENT: 1 - x, all four channels
    bool alphaReplicate = false;  // D3DTA_ALPHAREPLICATE: alpha into r, g, b (after complement)
    StageColors constant{};       // the value of a Constant argument
};

// The alpha that weights the BLEND*ALPHA / BLENDTEXTUREALPHAPM operations.
enum class BlendAlphaSource : uint8_t { None, Diffuse, Texture, TextureFactor, Current };

struct TextureStage {
    // A blend operation (IsBlendTextureOp) unless `bump` is set.
    D3DTEXTUREOP colorOp = D3DTOP_SELECTARG1;
    // Always a blend operation: the cases that keep the CURRENT alpha are
    // SELECTARG1 of a CURRENT argument.
    D3DTEXTUREOP alphaOp = D3DTOP_SELECTARG1;
    StageArgument colorArgument[3];  // COLORARG0, 1, 2 (only those colorOp reads are meaningful)
    StageArgument alphaArgument[3];  // ALPHAARG0, 1, 2
    BlendAlphaSource colorBlendAlpha = BlendAlphaSource::None;
    BlendAlphaSource alphaBlendAlpha = BlendAlphaSource::None;
    bool resultToTemp = false;  // RESULTARG == D3DTA_TEMP
    // BUMPENVMAP / BUMPENVMAPLUMINANCE: the stage blends nothing; its texel
    // perturbs the next stage's coordinates with bumpEnvironment.
    bool bump = false;
    BumpEnvironment bumpEnvironment;
    // The previous stage is a bump stage with a texture: the pipeline samples
    // this stage at coordinates perturbed by the previous stage's texel and
    // applies its luminance (see texture_stage_cascade.h).
    bool perturbedByPreviousStage = false;
    // PREMODULATE reads the next stage's texel (textureReadMask has it).
    bool readsNextTexture = false;
    // Bit a: colorOp / alphaOp reads Arg a (TextureOpReadsArgument), resolved
    // once per draw instead of per quad.
    uint8_t colorReads = 0, alphaReads = 0;
    // colorOp / alphaOp is SELECTARG1 or SELECTARG2 of an argument without
    // modifiers: the index of that argument (1 or 2), else -1. The cascade
    // then copies the saturated source channels, as ApplyTextureOp would.
    int8_t colorSelects = -1, alphaSelects = -1;
    // colorOp / alphaOp is MODULATE of Arg1 and Arg2 without modifiers: the
    // cascade multiplies the sources' channels directly.
    bool colorModulates = false, alphaModulates = false;
};

struct TextureStageSetup {
    // Stages the cascade runs: 0..stageCount-1. 0 means texturing is off and
    // the output is the diffuse color.
    unsigned stageCount = 0;
    std::array<TextureStage, kTextureStageCount> stages;
    // Bit s: the pipeline must sample stage s's texture before the cascade
    // (only stages with a texture bound; may include stage stageCount when
    // the last stage is PREMODULATE).
    unsigned textureReadMask = 0;
    bool readsSpecular = false;  // some argument reads D3DTA_SPECULAR
    bool usesTemp = false;       // some stage reads or writes D3DTA_TEMP
    StageColors textureFactor{};  // D3DRS_TEXTUREFACTOR in every pixel (BLENDFACTORALPHA's weight)
    // One stage whose color and alpha operations both select an unmodified
    // argument (colorSelects, alphaSelects) into CURRENT: the output is those
    // arguments' channels, saturated, which the cascade copies directly.
    bool singleSelection = false;
};

// stageStates: the device's D3DTSS_* values (TextureStageState::stages);
// textureFactor: D3DRS_TEXTUREFACTOR; boundTextureMask: bit s set when
// SetTexture(s) holds a texture.
TextureStageSetup BuildTextureStageSetup(const TextureStageStateValues& stageStates, D3DCOLOR textureFactor,
                                         unsigned boundTextureMask);

}  // namespace soft9
