// Evaluation of the fixed-function texture stage cascade on one 2x2 quad,
// from the per-draw TextureStageSetup (texture_stage_setup.h).
//
// How the pixel pipeline calls it, per quad of a fixed-function draw:
//   1. Once per draw: setup = BuildTextureStageSetup(stage states,
//      D3DRS_TEXTUREFACTOR, mask of stages with a texture bound).
//   2. Interpolate diffuse (and specular when setup.readsSpecular or
//      SPECULARENABLE) into StageColors, saturated to 0..1.
//   3. For every stage s with bit s of setup.textureReadMask, in increasing
//      order: take the stage's texture coordinates (TEXCOORDINDEX etc.); if
//      setup.stages[s].perturbedByPreviousStage, first
//        PerturbBumpCoordinates(setup.stages[s - 1].bumpEnvironment,
//                               texel[s - 1], u, v)
//      then sample the texture into texel[s], then
//        ApplyBumpLuminance(setup.stages[s - 1].bumpEnvironment,
//                           texel[s - 1], texel[s]).
//   4. RunTextureStageCascade(setup, {diffuse, specular, texel}, color).
//   5. If D3DRS_SPECULARENABLE: AddSpecularColor(specular, color).
//   6. Fog, alpha test and the output merger take `color` from there.
#pragma once

#include "core/pixel/texture_ops.h"
#include "core/pixel/texture_stage_setup.h"

namespace soft9 {

struct TextureStageQuadInputs {
    const StageColors* diffuse = nullptr;   // D3DTA_DIFFUSE (0xFFFFFFFF when the vertex has none)
    const StageColors* specular = nullptr;  // D3DTA_SPECULAR; needed only when setup.readsSpecular
    // The sampled texel of stage s, needed where bit s of
    // setup.textureReadMask is set (null elsewhere is fine).
    const StageColors* texture[kTextureStageCount] = {};
};

// The cascade's output color (CURRENT after the last stage), before the
// specular add and fog.
void RunTextureStageCascade(const TextureStageSetup& setup, const TextureStageQuadInputs& inputs,
                            StageColors& color);

// The cascade resolved once for inputs that stay at the same addresses (a
// batch of quads): which buffer every stage reads and writes, and the
// sources of the SELECTARG and MODULATE shortcuts, so each quad runs the
// operations only. Run() gives RunTextureStageCascade's color (the same
// operations, so the same bits) and returns where it lies (the inputs or
// this object's buffers), valid until the next Run(). Holds pointers into
// itself: not copyable.
class PreparedTextureStageCascade {
public:
    PreparedTextureStageCascade(const TextureStageSetup& setup, const TextureStageQuadInputs& inputs);
    PreparedTextureStageCascade(const PreparedTextureStageCascade&) = delete;
    PreparedTextureStageCascade& operator=(const PreparedTextureStageCascade&) = delete;

    const StageColors& Run();

private:
    enum class Kind : uint8_t { Select, Modulate, General };
    // One operation of a stage (color: channels 0..2, alpha: channel 3).
    // Operation and Step have no member initializers on purpose: a cascade
    // is prepared per batch of quads, which is one quad for small
    // triangles, and zeroing all eight steps cost more than running the
    // cascade; the constructor value-initializes the steps it uses.
    struct Operation {
        Kind kind;
        const StageColors* x1;  // Select: the source; Modulate: Arg1
        const StageColors* x2;  // Modulate: Arg2
    };
    struct Step {
        unsigned stage;
        Operation color, alpha;
        bool dotProduct;  // DOTPRODUCT3: alpha takes the color result
        bool toTemp;      // RESULTARG TEMP: the result is copied into temp_
        StageColors* result;
        const StageColors* current;  // CURRENT when the stage runs
    };
    const TextureStageSetup& setup_;
    const TextureStageQuadInputs inputs_;
    StageColors results_[2];
    StageColors temp_;
    Step steps_[kTextureStageCount];
    unsigned stepCount_ = 0;
    const StageColors* output_ = nullptr;  // CURRENT after the last stage
};

// For a setup whose cascade is one plain selection (singleSelection): the
// colors its color operation (alpha false) or alpha operation (alpha true)
// selects, among `inputs` and the setup's constants. Their r, g, b
// (respectively a) saturated are the cascade's output, so a pipeline can
// resolve the two sources once per batch of quads whose inputs stay at the
// same addresses.
const StageColors* SelectedStageSource(const TextureStageSetup& setup, const TextureStageQuadInputs& inputs,
                                       bool alpha);

// D3DRS_SPECULARENABLE: color.rgb += specular.rgb, saturated; alpha stays.
void AddSpecularColor(const StageColors& specular, StageColors& color);

}  // namespace soft9
