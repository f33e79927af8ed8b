// The pixel stage when a pixel shader is set (issue 6, point 4): up to 4
// quads at a time run through the shader (ShaderProgram's 16 lanes), its
// inputs taken from the interpolated varyings by semantic, its outputs
// (oC0-oC3, oDepth, texkill) handed to the output merger in place of the
// texture stage cascade's color. Texture stage COLOROP/ALPHAOP are not
// read; sampler states are (partE).
//
// Inputs by semantic: COLOR0/1 diffuse/specular, TEXCOORD0-7 the texture
// coordinates, FOG0 the fog factor, PSIZE0 the point size; other
// semantics read (0, 0, 0, 0) (no varying slot carries them yet).
#pragma once

#include "core/raster/output_merger.h"
#include "core/raster/triangle_interpolants.h"
#include "core/shader/shader_program.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace soft9 {

struct PixelShaderSetup {
    const ShaderProgram* program = nullptr;  // null: fixed function
    ShaderConstants constants;
    const SamplerSetup* samplers[16] = {};
    // D3DRS_CULLMODE: vFace is positive for the faces it keeps (clockwise
    // ones under CULL_NONE and CULL_CCW, counter-clockwise under CULL_CW).
    DWORD cullMode = D3DCULL_CCW;
    // Per program input: the VaryingSlot it reads, or -1 for none.
    std::vector<int8_t> inputVaryings;
    // ps_1_x writes r0 as the color, saturated to 0..1 as it leaves the
    // shader; later versions hand over what they write.
    bool saturateColor = false;
    // The varyings the shader reads (bit per VaryingSlot).
    uint32_t readVaryings = 0;
};

// The input routes and read mask for `program` (fills inputVaryings,
// readVaryings, saturateColor).
void LinkPixelShaderInputs(const ShaderProgram& program, PixelShaderSetup* setup);

// Runs the shader for quads[0..count) (count <= 4), filling fragments[q]'s
// colors (every one of targetCount targets: oC_t, or oC0 for t the shader
// does not write) and z where the shader writes oDepth, and clearing the
// coverage of killed pixels. counterClockwise is the primitive's winding
// (vFace with cullMode).
// The calling thread's shader batch and input registers (at least
// inputCount of them), kept between calls: the batch is a few KiB. What a
// previous call left in them is stale; the caller fills what the program
// reads (its inputs' declared components, vPos, vFace) before RunShader.
struct PixelShaderLanes {
    ShaderBatch* batch;
    LaneVec4* inputs;
};
PixelShaderLanes ThreadPixelShaderLanes(size_t inputCount);

void RunPixelShaderQuads(const PixelShaderSetup& setup, const QuadInterpolants* quads, const int32_t* quadX,
                         const int32_t* quadY, unsigned count, bool counterClockwise, unsigned targetCount,
                         QuadFragments* fragments);

}  // namespace soft9
