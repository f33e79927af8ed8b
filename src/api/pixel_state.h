// Turning the device's state into the pixel pipeline's setup, once per
// draw (the pixel half of draw_state.h): render targets and depth buffer as
// memory views, the scissor/viewport clip rectangle, the texture stage
// cascade, each stage's texture and sampler, the output merger.
#pragma once

#include "api/base_texture.h"
#include "api/fixed_function_state.h"
#include "api/surface.h"
#include "api/texture_stage_state.h"
#include "core/render/pixel_pipeline.h"

#include <d3d9.h>

#include <memory>

namespace soft9 {

struct PixelStateView {
    const DWORD* renderStates;
    const TextureStageState& textureStages;
    const FixedFunctionState& fixedFunction;
    const D3DVIEWPORT9& viewport;
    const RECT& scissorRect;
    Surface* const* renderTargets;  // 4 slots, null when unbound
    Surface* depthStencil;          // null when none
    TextureBase* const* textures;   // every texture slot (TextureStageState::kSamplerSlots)
    const PALETTEENTRY* palette;    // the current palette (256 entries)
    // The pixel shader (null: the texture stages) and its constants.
    const ShaderProgram* pixelShader = nullptr;
    ShaderConstants pixelConstants;
};

// The sampling of texture slot `slot` (a sampler number's
// TextureStageState::SamplerSlot) as its sampler states set it up.
void BuildSlotSampling(const PixelStateView& state, unsigned slot, StageSampling* sampling);

// Whether `texture` may be sampled through the program's sampler `sampler`:
// a shader of version 2.0 or later declares each sampler's type (dcl_2d,
// dcl_cube, dcl_volume) and a texture of another type is read as if none
// were bound, (0, 0, 0, 1) (D3D9 leaves the mismatch undefined;
// docs/robustness.md, "Robust access"). ps_1_x declares no types: there
// the bound texture decides.
bool TextureFitsSampler(const ShaderInterface& program, unsigned sampler, const TextureBase& texture);

// The setup, or nullptr when nothing can be drawn (a render target format
// soft9 cannot write, an empty clip rectangle). The setup holds the texture
// views its samplers point into, so it is built in place and not copied:
// into *store, which is allocated on first use and reused by every later
// build. A new setup is about 100 KB to zero (24 StageSamplings), more than
// a small draw's pixels cost; a reused one is reset member by member, its
// StageSamplings only where the previous build wrote them, so it ends up
// equal to a fresh one built from the same state.
PixelPipelineSetup* BuildPixelPipelineSetup(const PixelStateView& state, std::shared_ptr<PixelPipelineSetup>* store);

}  // namespace soft9
