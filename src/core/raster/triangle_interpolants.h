// The attributes of a triangle as plane equations over the screen, and
// their values at the four pixel centres of a quad (spec partA1 2.6, seed
// lines 250-259).
//
// - z (after the viewport's MinZ..MaxZ) and rhw = 1/w are linear in screen
//   space: that is how D3D9 interpolates depth.
// - Every varying is perspective-correct: v * q and q are linear in screen
//   space, with q = rhw scaled so the largest vertex q is 1 (the scale
//   cancels out and keeps tiny rhw values away from denormals); the value
//   at a pixel is (v * q) / q. When a vertex's rhw is not a positive finite
//   number (pre-transformed vertices can carry anything) q is 1 everywhere
//   and the varyings are linear in screen space. With equal rhw at the
//   three vertices (2D, pre-transformed quads) q is exactly 1, so the
//   result is the exact linear interpolation.
// - Flat shading (D3DSHADE_FLAT): the slots in InterpolantLayout's
//   flatVaryings take the provoking vertex's value over the whole triangle,
//   exactly; the others are still interpolated (seed line 257: the first
//   vertex's colour for the face, the fog factor interpolated; texture
//   coordinates are interpolated too, as D3D9 does).
//
// Planes are built from the snapped positions of triangle_setup, so the
// values belong to the same triangle the coverage does, and they are
// evaluated at the pixel centres, integer coordinates (seed line 184), for
// all four pixels of a quad, helper pixels included.
#pragma once

#include "core/geometry/processed_vertex.h"
#include "core/geometry/screen_primitives.h"
#include "core/raster/triangle_setup.h"

#include <cstdint>

namespace soft9 {

constexpr unsigned kVaryingComponentCount = kVaryingCount * 4;

// What one draw interpolates; decided once per draw.
struct InterpolantLayout {
    uint32_t activeVaryings = 0;  // bit s: varying slot s is read by the pixel stage
    uint32_t flatVaryings = 0;    // bit s: slot s is constant, the provoking vertex's value
};

// The slots D3DSHADE_FLAT keeps constant in the fixed-function pipeline:
// the diffuse and specular colours (alpha included). Fog and texture
// coordinates stay interpolated.
constexpr uint32_t kFlatShadedVaryings = (1u << kVaryingDiffuse) | (1u << kVaryingSpecular);

// value(x, y) = atOrigin + ddx * (x - originX) + ddy * (y - originY).
struct AttributePlane {
    float atOrigin, ddx, ddy;
};

struct TriangleInterpolants {
    int32_t originX, originY;  // an integer pixel near the first vertex
    AttributePlane z, rhw;
    AttributePlane weight;  // q, the perspective weight
    float minimumWeight;    // half the smallest vertex q: the floor of q at helper pixels
    // q is exactly 1 at every pixel (equal rhw at the three vertices, or
    // unusable rhw): the weight plane is {1, 0, 0}, so q = 1 + 0 * x + 0 * y
    // = 1 for any finite x, y, the clamp keeps it (minimumWeight = 0.5) and
    // (v * q) / q is v * 1 = v bit for bit. InterpolateQuad then skips the
    // division and the products.
    bool unitWeight;
    // Whether InterpolateQuad evaluates QuadInterpolants::rhw: only the
    // merger reads it (eye w for table fog from w and the w-buffer, see
    // MergerReadsEyeW); when false rhw is left unset.
    bool readsRhw = true;
    // Planes of v * q, one per interpolated component, and the constant
    // (flat) components; `...Component` names each one's slot * 4 + component.
    unsigned perspectiveCount = 0, constantCount = 0;
    AttributePlane perspective[kVaryingComponentCount];
    uint8_t perspectiveComponent[kVaryingComponentCount];
    float constant[kVaryingComponentCount];
    uint8_t constantComponent[kVaryingComponentCount];
};

// The attributes at the four pixels of a quad, structure of arrays: pixel i
// is (x + (i & 1), y + (i >> 1)). varying[slot * 4 + component][i]; only the
// rows of the layout's active slots are written.
struct QuadInterpolants {
    float z[4];
    float rhw[4];
    float varying[kVaryingComponentCount][4];
};

// Builds the planes of a triangle that SetupTriangleEdges accepted, from the
// same three vertices in the same order. `provoking` is the vertex whose
// values the flat slots take (ScreenPrimitive::provoking).
void SetupTriangleInterpolants(const TriangleEdges& edges, const ScreenVertex& v0, const ScreenVertex& v1,
                               const ScreenVertex& v2, const ScreenVertex& provoking, const InterpolantLayout& layout,
                               TriangleInterpolants* out);

// SetupTriangleInterpolants in two parts, for a renderer that sets up many
// triangles of one draw into the same TriangleInterpolants: the counts and
// component tables depend on the layout only (PrepareInterpolantTables, once
// per draw or tile), the planes and constants on the triangle
// (SetupTrianglePlanes, per triangle, into an `out` whose tables
// PrepareInterpolantTables set). Together they give what
// SetupTriangleInterpolants gives.
void PrepareInterpolantTables(const InterpolantLayout& layout, TriangleInterpolants* out);
void SetupTrianglePlanes(const TriangleEdges& edges, const ScreenVertex& v0, const ScreenVertex& v1,
                         const ScreenVertex& v2, const ScreenVertex& provoking, TriangleInterpolants* out);

// Whether SetupTrianglePlanes may take its AVX form (four planes per solve)
// where the CPU has AVX; on by default. Both forms give the same bits; this
// is for tests that compare them. Returns whether the AVX form is now used.
bool UseTrianglePlanesAvx(bool enable);

// The attributes at the pixel centres of the quad whose top-left pixel is
// (quadX, quadY).
void InterpolateQuad(const TriangleInterpolants& planes, int32_t quadX, int32_t quadY, QuadInterpolants* out);

// InterpolateQuad for `count` quads (top-left pixels quadX[q], quadY[q]),
// the same values, evaluated plane by plane over the batch.
void InterpolateQuads(const TriangleInterpolants& planes, const int32_t* quadX, const int32_t* quadY, unsigned count,
                      QuadInterpolants* out);

}  // namespace soft9
