// D3DDECLTYPE decoding as the D3D9 reference page defines each type
// (learn.microsoft.com, direct3d9/d3ddecltype; spec partA2 A2.27):
// missing components expand to 0, 0, 1; normalized signed types divide by
// 2^(n-1) - 1, unsigned ones by 2^n - 1.
#include "core/geometry/vertex_fetch.h"

#include "core/format/half_float.h"

#include <algorithm>
#include <cstring>

namespace soft9 {
namespace {

constexpr Vec4 kZero{0.0f, 0.0f, 0.0f, 0.0f};
constexpr Vec4 kDefault{0.0f, 0.0f, 0.0f, 1.0f};

// Little-endian loads from unaligned bytes (vertex elements need only be
// 4-byte aligned within a vertex, and the stream offset may be anything).
float LoadFloat(const uint8_t* bytes, unsigned index) {
    float value;
    std::memcpy(&value, bytes + index * sizeof value, sizeof value);
    return value;
}
uint16_t LoadU16(const uint8_t* bytes, unsigned index) {
    uint16_t value;
    std::memcpy(&value, bytes + index * sizeof value, sizeof value);
    return value;
}
int16_t LoadS16(const uint8_t* bytes, unsigned index) {
    int16_t value;
    std::memcpy(&value, bytes + index * sizeof value, sizeof value);
    return value;
}
uint32_t LoadU32(const uint8_t* bytes) {
    uint32_t value;
    std::memcpy(&value, bytes, sizeof value);
    return value;
}

// The reference gives value / 32767 (and / 511 for DEC3N) and is silent on
// the most negative code, which would land just below -1. Clamped to -1 as
// Direct3D's SNORM rule defines it (direct3d10 "Data Conversion Rules":
// the minimum and the second-minimum value both map to -1.0f), which is
// also what the D3D10-class hardware running D3D9 applications does.
float SignedNormalized(int value, float maxPositive) { return std::max(float(value) / maxPositive, -1.0f); }

// Bits [shift, shift + 10) of `packed` as a two's-complement 10-bit value.
int SignedTenBits(uint32_t packed, unsigned shift) {
    return int32_t((packed >> shift) << 22) >> 22;  // arithmetic shift (C++20)
}
unsigned UnsignedTenBits(uint32_t packed, unsigned shift) { return (packed >> shift) & 0x3ffu; }

}  // namespace

unsigned DeclTypeByteSize(BYTE type) {
    switch (type) {
    case D3DDECLTYPE_FLOAT1: return 4;
    case D3DDECLTYPE_FLOAT2: return 8;
    case D3DDECLTYPE_FLOAT3: return 12;
    case D3DDECLTYPE_FLOAT4: return 16;
    case D3DDECLTYPE_D3DCOLOR:
    case D3DDECLTYPE_UBYTE4:
    case D3DDECLTYPE_SHORT2:
    case D3DDECLTYPE_UBYTE4N:
    case D3DDECLTYPE_SHORT2N:
    case D3DDECLTYPE_USHORT2N:
    case D3DDECLTYPE_UDEC3:
    case D3DDECLTYPE_DEC3N:
    case D3DDECLTYPE_FLOAT16_2: return 4;
    case D3DDECLTYPE_SHORT4:
    case D3DDECLTYPE_SHORT4N:
    case D3DDECLTYPE_USHORT4N:
    case D3DDECLTYPE_FLOAT16_4: return 8;
    default: return 0;  // D3DDECLTYPE_UNUSED and values past it
    }
}

Vec4 DecodeDeclType(BYTE type, const uint8_t* bytes) {
    switch (type) {
    case D3DDECLTYPE_FLOAT1: return {LoadFloat(bytes, 0), 0.0f, 0.0f, 1.0f};
    case D3DDECLTYPE_FLOAT2: return {LoadFloat(bytes, 0), LoadFloat(bytes, 1), 0.0f, 1.0f};
    case D3DDECLTYPE_FLOAT3: return {LoadFloat(bytes, 0), LoadFloat(bytes, 1), LoadFloat(bytes, 2), 1.0f};
    case D3DDECLTYPE_FLOAT4:
        return {LoadFloat(bytes, 0), LoadFloat(bytes, 1), LoadFloat(bytes, 2), LoadFloat(bytes, 3)};
    case D3DDECLTYPE_D3DCOLOR:
        // A D3DCOLOR DWORD 0xAARRGGBB (bytes B, G, R, A in memory),
        // "expanded to RGBA order".
        return {bytes[2] / 255.0f, bytes[1] / 255.0f, bytes[0] / 255.0f, bytes[3] / 255.0f};
    case D3DDECLTYPE_UBYTE4: return {float(bytes[0]), float(bytes[1]), float(bytes[2]), float(bytes[3])};
    case D3DDECLTYPE_UBYTE4N: return {bytes[0] / 255.0f, bytes[1] / 255.0f, bytes[2] / 255.0f, bytes[3] / 255.0f};
    case D3DDECLTYPE_SHORT2: return {float(LoadS16(bytes, 0)), float(LoadS16(bytes, 1)), 0.0f, 1.0f};
    case D3DDECLTYPE_SHORT4:
        return {float(LoadS16(bytes, 0)), float(LoadS16(bytes, 1)), float(LoadS16(bytes, 2)),
                float(LoadS16(bytes, 3))};
    case D3DDECLTYPE_SHORT2N:
        return {SignedNormalized(LoadS16(bytes, 0), 32767.0f), SignedNormalized(LoadS16(bytes, 1), 32767.0f), 0.0f,
                1.0f};
    case D3DDECLTYPE_SHORT4N:
        return {SignedNormalized(LoadS16(bytes, 0), 32767.0f), SignedNormalized(LoadS16(bytes, 1), 32767.0f),
                SignedNormalized(LoadS16(bytes, 2), 32767.0f), SignedNormalized(LoadS16(bytes, 3), 32767.0f)};
    case D3DDECLTYPE_USHORT2N: return {LoadU16(bytes, 0) / 65535.0f, LoadU16(bytes, 1) / 65535.0f, 0.0f, 1.0f};
    case D3DDECLTYPE_USHORT4N:
        return {LoadU16(bytes, 0) / 65535.0f, LoadU16(bytes, 1) / 65535.0f, LoadU16(bytes, 2) / 65535.0f,
                LoadU16(bytes, 3) / 65535.0f};
    case D3DDECLTYPE_UDEC3: {
        // The reference names no bit order; x takes the low bits as in
        // every D3D 10:10:10:2 layout (D3DFMT_A2B10G10R10: R in bits 0-9).
        // The top two bits are not a component and are ignored.
        const uint32_t packed = LoadU32(bytes);
        return {float(UnsignedTenBits(packed, 0)), float(UnsignedTenBits(packed, 10)),
                float(UnsignedTenBits(packed, 20)), 1.0f};
    }
    case D3DDECLTYPE_DEC3N: {
        const uint32_t packed = LoadU32(bytes);
        return {SignedNormalized(SignedTenBits(packed, 0), 511.0f), SignedNormalized(SignedTenBits(packed, 10), 511.0f),
                SignedNormalized(SignedTenBits(packed, 20), 511.0f), 1.0f};
    }
    case D3DDECLTYPE_FLOAT16_2: return {HalfToFloat(LoadU16(bytes, 0)), HalfToFloat(LoadU16(bytes, 1)), 0.0f, 1.0f};
    case D3DDECLTYPE_FLOAT16_4:
        return {HalfToFloat(LoadU16(bytes, 0)), HalfToFloat(LoadU16(bytes, 1)), HalfToFloat(LoadU16(bytes, 2)),
                HalfToFloat(LoadU16(bytes, 3))};
    default: return kDefault;  // UNUSED (read no data: UV / LOOKUPPRESAMPLED) and unknown values
    }
}

bool FetchVertex(const InputLayout& layout, const VertexStreamView* streams, const uint32_t* streamElementIndex,
                 Vec4* slots) {
    bool whole = true;
    for (const InputElement& element : layout.elements) {
        const VertexStreamView& stream = streams[element.stream];
        if (element.type <= D3DDECLTYPE_FLOAT4) {
            // FLOAT1..4 (types 0..3, the usual positions, normals and
            // texture coordinates) here, without DecodeDeclType's calls
            // and switches: the same floats, missing components 0, 0, 1.
            static_assert(D3DDECLTYPE_FLOAT1 == 0 && D3DDECLTYPE_FLOAT4 == 3, "float types first");
            static_assert(sizeof(Vec4) == 4 * sizeof(float), "x, y, z, w packed");
            const unsigned count = element.type + 1u;
            const uint64_t begin =
                uint64_t(streamElementIndex[element.stream]) * uint64_t(stream.stride) + uint64_t(element.offset);
            const bool inside = stream.data != nullptr && begin + count * sizeof(float) <= uint64_t(stream.size);
            whole = whole && inside;
            Vec4& slot = slots[element.slot];
            slot = inside ? kDefault : kZero;
            if (inside) {
                // The components' bytes over the default's first ones (fixed
                // sizes: no loop per float).
                const uint8_t* bytes = stream.data + begin;
                switch (count) {
                case 1: std::memcpy(&slot, bytes, 4); break;
                case 2: std::memcpy(&slot, bytes, 8); break;
                case 3: std::memcpy(&slot, bytes, 12); break;
                default: std::memcpy(&slot, bytes, 16); break;
                }
            }
            continue;
        }
        const unsigned byteSize = DeclTypeByteSize(element.type);
        // 64-bit: a 32-bit index times a 32-bit stride plus offset and size
        // cannot wrap, so an index near 2^32 is seen to be out of range
        // instead of wrapping back into the buffer.
        const uint64_t begin =
            uint64_t(streamElementIndex[element.stream]) * uint64_t(stream.stride) + uint64_t(element.offset);
        const uint64_t end = begin + byteSize;
        const bool inside = stream.data != nullptr && end <= uint64_t(stream.size);
        whole = whole && inside;
        if (byteSize == 0) {
            slots[element.slot] = DecodeDeclType(element.type, nullptr);
            continue;
        }
        if (!inside) {
            slots[element.slot] = kZero;  // vertex_fetch.h: nothing read, (0, 0, 0, 0)
            continue;
        }
        slots[element.slot] = DecodeDeclType(element.type, stream.data + begin);
    }
    return whole;
}

}  // namespace soft9
