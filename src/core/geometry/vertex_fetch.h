// Input assembly: reading one vertex's declaration elements out of the
// bound vertex streams and converting each D3DDECLTYPE to a Vec4, exactly
// as D3D9 defines the types (spec partA2, D3DDECLTYPE; partE streams).
//
// Safety: an element whose bytes are not wholly inside its stream's
// readable range reads nothing and yields (0, 0, 0, 0); so an index or a
// BaseVertexIndex past the end of a buffer can never read outside it.
#pragma once

#include "core/geometry/vector_math.h"

#include <d3d9.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace soft9 {

// One bound stream as the draw sees it.
struct VertexStreamView {
    const uint8_t* data = nullptr;  // the buffer's bytes from the stream offset on
    size_t size = 0;                // bytes readable from data (0: nothing bound)
    uint32_t stride = 0;
};

// A declaration element resolved to the vertex stage's input slot.
struct InputElement {
    uint8_t stream = 0;
    uint16_t offset = 0;
    uint8_t type = D3DDECLTYPE_UNUSED;  // D3DDECLTYPE
    uint8_t slot = 0;                   // index into the Vec4 array FetchVertex fills
};

struct InputLayout {
    std::vector<InputElement> elements;
};

// Bytes one element of `type` occupies in its stream (spec partA2, the
// D3DDECLTYPE sizes): 0 for D3DDECLTYPE_UNUSED and unknown types. The API
// layer's DeclTypeSize (src/api/vertex_declaration_rules.h) gives the same
// numbers and could forward here.
unsigned DeclTypeByteSize(BYTE type);

// The Vec4 a declaration type reads from `bytes` (DeclTypeByteSize(type)
// bytes, little-endian; not read at all for a size of 0):
//   FLOAT1..4       (x, [y], [z], [w]) with missing components 0, 0, 1
//   D3DCOLOR        ARGB bytes as (R, G, B, A) / 255 (the swizzle D3D9 applies)
//   UBYTE4          (x, y, z, w) unnormalized
//   UBYTE4N         each byte / 255
//   SHORT2/4        signed, unnormalized; SHORT2 is (x, y, 0, 1)
//   SHORT2N/4N      each / 32767 (-32768 also gives -1)
//   USHORT2N/4N     each / 65535
//   UDEC3           10:10:10 unsigned, (x, y, z, 1); x in bits 0-9
//   DEC3N           10:10:10 signed / 511 (-512 also gives -1), (x, y, z, 1)
//   FLOAT16_2/4     half floats; FLOAT16_2 is (x, y, 0, 1)
//   UNUSED/unknown  (0, 0, 0, 1)
Vec4 DecodeDeclType(BYTE type, const uint8_t* bytes);

// Fills slots[e.slot] for every element of the layout from stream
// e.stream at element index streamElementIndex[e.stream] (a vertex index
// for ordinary streams, an instance number for instance-data streams):
// bytes at index * stride + e.offset. Slots no element names are left as
// the caller initialized them. `streams` and `streamElementIndex` hold an
// entry for every stream the layout names. An element of a type that reads
// no bytes (UNUSED) gets DecodeDeclType's (0, 0, 0, 1) and reads nothing.
// Returns whether every element lies inside its stream (an UNUSED one at
// its offset, with no bytes), i.e. whether the vertex was read whole.
bool FetchVertex(const InputLayout& layout, const VertexStreamView* streams, const uint32_t* streamElementIndex,
                 Vec4* slots);

}  // namespace soft9
