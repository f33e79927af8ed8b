// The geometry back end: from processed vertices and assembled primitives
// to the screen-space primitives the rasterizer draws (spec partC: clip
// volume, viewport scaling, culling; design.md "primitive assembly,
// clipping, divide, viewport, culling").
//
// Order of work per primitive, as D3D9 defines it:
//   1. clip codes of each vertex against the view volume
//      -w <= x <= w, -w <= y <= w, 0 <= z <= w and the enabled user clip
//      planes (dot(plane, position) >= 0 is inside); trivially reject when
//      every vertex is outside one plane, keep when all are inside;
//   2. otherwise clip in homogeneous space (Sutherland-Hodgman), every
//      varying interpolated linearly; x and y are clipped only against the
//      guard band (the rasterizer scissors to the viewport per pixel),
//      z against 0 and w, and the user planes exactly;
//   3. divide by w, then the viewport: sx = X + (1 + x/w) * Width / 2,
//      sy = Y + (1 - y/w) * Height / 2, sz = MinZ + z/w * (MaxZ - MinZ),
//      rhw = 1/w;
//   4. triangles: cull by screen-space winding (D3DCULL_CW culls clockwise,
//      D3DCULL_CCW counterclockwise, seen with y down as on the screen);
//      a clipped polygon becomes a fan of triangles with the same winding.
// With clipping disabled (D3DRS_CLIPPING FALSE) steps 1-2 are skipped
// except that vertices with w <= 0 cannot be divided: primitives with such
// a vertex are dropped. Pre-transformed vertices (XYZRHW) skip 1-3: their
// position is already (sx, sy, sz, rhw).
#pragma once

#include "core/geometry/draw_buffer_allocator.h"
#include "core/geometry/primitive_assembly.h"
#include "core/geometry/processed_vertex.h"

#include <d3d9.h>

#include <cstdint>
#include <vector>

namespace soft9 {

// The most user clip planes the device offers (D3DCAPS9::MaxUserClipPlanes).
constexpr unsigned kUserClipPlanes = 6;

struct GeometrySettings {
    D3DVIEWPORT9 viewport{};
    DWORD cullMode = D3DCULL_CCW;     // D3DRS_CULLMODE
    bool clipping = true;             // D3DRS_CLIPPING
    uint32_t userClipPlaneMask = 0;   // D3DRS_CLIPPLANEENABLE bits 0..5
    Vec4 userClipPlanes[kUserClipPlanes]{};  // in clip space (already transformed)
    bool pretransformed = false;      // positions are screen (x, y, z, rhw)
    // Guard band in render-target pixels (D3DCAPS9::GuardBandLeft...):
    // x and y within it are left to the rasterizer's per-pixel scissor.
    float guardBandLeft = -8192.0f, guardBandTop = -8192.0f;
    float guardBandRight = 8192.0f, guardBandBottom = 8192.0f;
};

// D3DCS_* bits of a clip-space position: LEFT x < -w, RIGHT x > w, TOP
// y > w, BOTTOM y < -w, FRONT z < 0, BACK z > w, PLANE0..5 dot(plane,
// position) < 0 for each enabled plane. This is also what D3D9's clip
// status (SetClipStatus / GetClipStatus) accumulates.
DWORD ClipCodes(const Vec4& position, const GeometrySettings& settings);

struct ScreenVertex {
    float x, y, z, rhw;  // render-target pixels; z after MinZ/MaxZ; 1/w
    Vec4 varyings[kVaryingCount];
};

struct ScreenPrimitive {
    uint32_t vertex[3];  // indices into ScreenPrimitives::vertices
    uint32_t provoking;  // the vertex whose colors flat shading uses
};

struct ScreenPrimitives {
    PrimitiveClass primitiveClass = PrimitiveClass::kTriangle;
    std::vector<ScreenVertex> vertices;
    std::vector<ScreenPrimitive> primitives;  // in submission order
};

// What building screen primitives works out per processed vertex, once for
// all the triangles that share it: its clip codes and clip-plane bits, and
// its ScreenVertex in the current output. One cache serves every
// BuildScreenPrimitives call over the same processed vertices and settings
// (a draw built and drawn in parts); Reset it for other vertices.
struct ScreenVertexCache {
    static constexpr uint32_t kNone = UINT32_MAX;
    std::vector<DWORD, DrawBufferAllocator<DWORD>> clipCodes;       // per processed vertex, filled on first use
    std::vector<uint32_t, DrawBufferAllocator<uint32_t>> outside;   // its clip-plane bits (screen_primitives.cpp)
    std::vector<uint32_t> screenIndex;    // its vertex in the current output, or kNone
    std::vector<uint32_t> inOutput;       // the processed vertices whose screenIndex is set
    // PrepareScreenVertexCodesAndShared: per processed vertex its ScreenVertex, as
    // an unclipped triangle maps it, and whether it has one (a finite
    // position; w > 0 with clipping off); empty until prepared. Not zeroed
    // (DrawBufferAllocator): the workers that fill it touch its pages first.
    std::vector<ScreenVertex, DrawBufferAllocator<ScreenVertex>> shared;
    std::vector<uint8_t, DrawBufferAllocator<uint8_t>> sharedValid;
    void Reset() {
        clipCodes.clear();
        outside.clear();
        screenIndex.clear();
        inOutput.clear();
        shared.clear();
        sharedValid.clear();
    }
};

// BuildScreenTrianglePiece's vertex indices from this one on name the
// cache's shared screen vertices (index - kSharedScreenVertex is the
// processed vertex); those below it name the piece's own vertices.
constexpr uint32_t kSharedScreenVertex = 0x80000000u;

// Fills the cache's clipCodes and outside for the `vertexCount` processed
// vertices, unless they are there already (nothing for pre-transformed
// vertices or with clipping off). Every vertex is independent of the others,
// so a large draw's are spread over the worker threads.
void PrepareScreenVertexCodes(const ProcessedVertex* vertices, size_t vertexCount, const GeometrySettings& settings,
                              ScreenVertexCache* cache);

// PrepareScreenVertexCodes, and in the same pass over the vertices (each
// processed vertex read once) the cache's shared screen vertices for the
// `vertexCount` processed vertices, unless they are there already (none for
// more than kSharedScreenVertex of them). Pieces built afterwards
// (BuildScreenTrianglePiece) name the shared vertices instead of copying
// them, so each processed vertex is mapped to the screen once per draw. Not
// for primitives that go on to ApplyFillMode or a draw observer, which read
// ScreenPrimitives::vertices only.
void PrepareScreenVertexCodesAndShared(const ProcessedVertex* vertices, size_t vertexCount,
                                       const GeometrySettings& settings, ScreenVertexCache* cache);

// Runs steps 1-4 over `primitives`, whose vertex positions index `order`
// (order[position] is the index into `vertices` of that draw vertex; this
// is how indexed draws share processed vertices). Clears and fills `out`.
// Points are kept when their center is inside the volume (no guard band
// for points: D3D9 drops a point whose center is clipped). Lines are clipped
// like triangles and never culled. Triangles that need no clipping share
// the ScreenVertex of a processed vertex they have in common (it maps to
// the same screen position either way); clipped ones get vertices of their
// own. `vertexCount` is the number of processed vertices.
void BuildScreenPrimitives(const ProcessedVertex* vertices, size_t vertexCount, const uint32_t* order,
                           const AssembledPrimitive* primitives, size_t primitiveCount, PrimitiveClass primitiveClass,
                           const GeometrySettings& settings, ScreenPrimitives* out, ScreenVertexCache* cache);

// Triangles only, for building one draw's triangles in pieces on several
// threads at once: `codes` holds the clip codes of PrepareScreenVertexCodes
// and is only read (its screenIndex is not used). Unclipped triangles name
// the shared screen vertices when PrepareScreenVertexCodesAndShared made them
// (indices from kSharedScreenVertex on), and otherwise share screen
// vertices among the piece's triangles only. The piece's screen triangles
// are the ones BuildScreenPrimitives makes from the same primitives, in the
// same order, with the same vertex values.
// `vertexCount` is the number of processed vertices (every order entry is
// below it).
void BuildScreenTrianglePiece(const ProcessedVertex* vertices, size_t vertexCount, const uint32_t* order,
                              const AssembledPrimitive* primitives, size_t primitiveCount,
                              const GeometrySettings& settings, const ScreenVertexCache& codes, ScreenPrimitives* out);

// The same for a whole list, with a cache of its own.
void BuildScreenPrimitives(const ProcessedVertex* vertices, const uint32_t* order,
                           const std::vector<AssembledPrimitive>& primitives, PrimitiveClass primitiveClass,
                           const GeometrySettings& settings, ScreenPrimitives* out);

}  // namespace soft9
