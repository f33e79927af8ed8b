// LightVertex for four vertices at once, structure of arrays: each lane is
// one vertex and gets LightVertex's colors bit for bit. Every product, sum,
// square root and quotient is the scalar form's IEEE single-precision
// operation in its order (SSE2 lanes are exactly that), the skips
// (out of range, N.L <= 0) become per-lane selects, and the power stays
// std::pow per lane.
//
// For the common fixed-function draw only (CanLightFourVertices): directional
// and point lights, a normal in the declaration, and every material source
// resolving to the material (no vertex color reaches the equations). Other
// draws light vertex by vertex.
#pragma once

#include "core/geometry/ff_lighting.h"

namespace soft9 {

// Whether LightFourVertices handles a draw with this setup whose vertices
// have (or lack) a normal and the two vertex colors.
bool CanLightFourVertices(const LightingSetup& setup, bool hasNormal, bool hasDiffuse, bool hasSpecular);

// LightVertex(setup, inputs[i]) into out[i] for i = 0..3, for a setup that
// CanLightFourVertices accepted with the inputs' hasNormal, hasDiffuse and
// hasSpecular.
void LightFourVertices(const LightingSetup& setup, const LightingInput* inputs, LitColors* out);

}  // namespace soft9
