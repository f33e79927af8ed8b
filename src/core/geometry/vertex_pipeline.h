// The vertex half of a draw: which vertices it reads (in sequence order,
// indexed or not), each distinct vertex fetched and processed once, and the
// clip status they give. Between input assembly (vertex_fetch.h) and
// primitive assembly / clipping (screen_primitives.h).
#pragma once

#include "core/geometry/draw_buffer_allocator.h"
#include "core/geometry/ff_vertex_program.h"
#include "core/geometry/primitive_assembly.h"
#include "core/geometry/processed_vertex.h"
#include "core/geometry/vertex_fetch.h"

#include <cstdint>
#include <vector>

namespace soft9 {

constexpr unsigned kVertexStreams = 16;

struct ShaderVertexSetup;  // shader_vertex_stage.h

// A bound stream with its instancing role (SetStreamSourceFreq).
struct VertexStreamInput {
    VertexStreamView view;
    bool instanceData = false;  // D3DSTREAMSOURCE_INSTANCEDATA: element index = instance / divider
    uint32_t divider = 1;
};

struct VertexSource {
    const InputLayout* layout = nullptr;
    VertexStreamInput streams[kVertexStreams];
    uint32_t instance = 0;  // the instance being drawn (0 without instancing)
    // The vertex shader, when one is set and the vertices are not
    // pre-transformed (partE L7718: XYZRHW vertices bypass it); `layout`
    // then fills its inputs (shader_vertex_stage.h) and FfVertexSetup is
    // not used.
    const ShaderVertexSetup* shader = nullptr;
};

struct DrawVertices {
    std::vector<ProcessedVertex, DrawBufferAllocator<ProcessedVertex>> processed;  // each distinct vertex once
    // Per processed vertex: every element it reads lies inside its stream.
    // A vertex that is not (an index past the buffer) was read as zeros and
    // takes no part in a primitive.
    std::vector<uint8_t> valid;
    std::vector<uint32_t, DrawBufferAllocator<uint32_t>> order;  // draw vertex i -> index into processed
};

// Removes the primitives that use a vertex DrawVertices marks invalid.
void DropPrimitivesWithInvalidVertices(const DrawVertices& vertices, std::vector<AssembledPrimitive>* primitives,
                                       unsigned cornersPerPrimitive);

// Processes the draw's vertices: sequence[i] is the vertex index of draw
// vertex i (BaseVertexIndex already added; a negative or too large index
// fetches nothing, so it reads (0, 0, 0, 0) inputs rather than memory
// outside a buffer). Vertices repeated by the index list are processed once.
void ProcessDrawVertices(const VertexSource& source, const FfVertexSetup& setup, const std::vector<int64_t>& sequence,
                         DrawVertices* out);

// ORs and ANDs the D3DCS_* codes of every valid processed vertex into
// *clipUnion and *clipIntersection (the clip status of D3DCLIPSTATUS9).
// `codes` holds them already when codeCount is one per processed vertex
// (PrepareScreenVertexCodes); otherwise they are worked out here.
struct GeometrySettings;
void AccumulateClipStatus(const DrawVertices& vertices, const GeometrySettings& settings, const DWORD* codes,
                          size_t codeCount, DWORD* clipUnion, DWORD* clipIntersection);

}  // namespace soft9
