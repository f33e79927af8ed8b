// The fixed-function vertex stage ("T&L"): one routine that takes a
// vertex's fetched inputs (FfInputSlot) to a ProcessedVertex, in the order
// the seed's fixed-function pipeline gives (spec partE E2, partB1 B1.6):
//   blend/tween -> camera space -> lighting or vertex colors -> fog ->
//   texture coordinate generation and transforms -> point size ->
//   projection to clip space.
// Pre-transformed vertices (POSITIONT) skip everything but passing colors,
// coordinates and point size through.
//
// Everything that depends on state is decided once per draw in
// FfVertexSetup (BuildFfVertexSetup in the API layer fills it), so the
// per-vertex loop tests no render state of its own.
//
// design.md wants fixed function generated into the shader IR; the IR
// arrives with shaders (issue 6). Until then this is direct C++; vertex work
// is a small share of a frame next to pixels, and the stage boundary
// (ProcessedVertex) is what a generated program will produce too.
#pragma once

#include "core/geometry/ff_fog_and_point_size.h"
#include "core/geometry/ff_input_slot.h"
#include "core/geometry/ff_lighting.h"
#include "core/geometry/ff_texcoord.h"
#include "core/geometry/ff_vertex_blend.h"
#include "core/geometry/processed_vertex.h"

#include <cstdint>

namespace soft9 {

struct FfVertexSetup {
    bool pretransformed = false;  // the declaration has (POSITIONT, 0)
    uint32_t presentInputs = 0;   // bit n: FfInputSlot n comes from the declaration
    unsigned texCoordComponents[kMaxTextureCoordinateSets] = {};  // per set, 0 when absent

    VertexBlendSetup blend;
    D3DMATRIX projection{};
    bool normalizeNormals = false;  // D3DRS_NORMALIZENORMALS

    bool lighting = false;  // D3DRS_LIGHTING, and the declaration has no POSITIONT
    LightingSetup lightingSetup;

    VertexFogSetup fog;
    PointSizeSetup pointSize;
    // Texture stages whose coordinates the vertex stage writes (oT0..oT7):
    // the first stageCount; the others are left (0, 0, 0, 1).
    unsigned stageCount = kMaxTextureCoordinateSets;
    TexCoordStageSetup stages[kMaxTextureCoordinateSets];
    // Whether any stage generates from camera space (normal, position,
    // reflection, sphere map), which needs the normal even when unlit.
    bool needsCameraNormal = false;
};

// Runs the stage for one vertex. `inputs` holds kFfInputCount Vec4s,
// absent slots (0, 0, 0, 1).
void RunFfVertexProgram(const FfVertexSetup& setup, const Vec4* inputs, ProcessedVertex* out);

// RunFfVertexProgram for a vertex that is not pre-transformed, less the
// colors: everything of `out` but the diffuse and specular varyings, and in
// *lighting what LightVertex (or UnlitVertexColors) takes, for a caller that
// lights several vertices at once (ff_lighting_four.h).
void RunFfVertexProgramWithoutColors(const FfVertexSetup& setup, const Vec4* inputs, ProcessedVertex* out,
                                     LightingInput* lighting);

}  // namespace soft9
