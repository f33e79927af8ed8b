// libFuzzer target: vertex declarations and draw parameters. The input
// builds a declaration (up to 8 elements of any stream, offset, type,
// method, usage and index), fills three small vertex buffers and a small
// index buffer with its bytes, binds them with random strides, offsets and
// instancing frequencies, and draws with random primitive types, counts,
// base vertices and index ranges, through DrawPrimitive,
// DrawIndexedPrimitive and the UP forms, with the fixed-function pipeline
// (lit or not, pre-transformed or not). A draw soft9 refuses is fine; any
// crash or out-of-bounds read is a finding.
#include "fuzz_device.h"

#include <vector>

namespace {

constexpr UINT kBufferBytes = 256;

struct Buffers {
    IDirect3DVertexBuffer9* vertices[3] = {};
    IDirect3DIndexBuffer9* indices16 = nullptr;
    IDirect3DIndexBuffer9* indices32 = nullptr;
    IDirect3DTexture9* texture = nullptr;
};

Buffers& SharedBuffers(IDirect3DDevice9* device) {
    static Buffers buffers = [device] {
        Buffers made;
        for (auto*& vb : made.vertices) {
            device->CreateVertexBuffer(kBufferBytes, D3DUSAGE_DYNAMIC, 0, D3DPOOL_DEFAULT, &vb, nullptr);
        }
        device->CreateIndexBuffer(kBufferBytes, D3DUSAGE_DYNAMIC, D3DFMT_INDEX16, D3DPOOL_DEFAULT, &made.indices16,
                                  nullptr);
        device->CreateIndexBuffer(kBufferBytes, D3DUSAGE_DYNAMIC, D3DFMT_INDEX32, D3DPOOL_DEFAULT, &made.indices32,
                                  nullptr);
        made.texture = fuzz::MakeCheckerTexture(device);
        return made;
    }();
    return buffers;
}

// Fills a buffer from the input (floats of moderate size mostly, so that
// geometry lands on screen sometimes; raw bytes otherwise).
template <class Buffer>
void Fill(Buffer* buffer, fuzz::InputReader& in) {
    if (!buffer) return;
    void* data = nullptr;
    if (FAILED(buffer->Lock(0, 0, &data, D3DLOCK_DISCARD))) return;
    auto* bytes = static_cast<uint8_t*>(data);
    const bool floats = in.Byte() & 1;
    for (UINT i = 0; i < kBufferBytes; i += 4) {
        uint32_t word = in.U32();
        if (floats) {
            const float value = float(int32_t(word) % 2048) / 64.0f;
            std::memcpy(&word, &value, 4);
        }
        std::memcpy(bytes + i, &word, 4);
    }
    buffer->Unlock();
}

// The vertices of a UP draw: `bytes` from the input, then zeros for the
// elements a declaration places past the stride (offsets up to 65535 plus
// the largest element, 16 bytes): D3D9 reads those as the application
// described them, so they must exist.
uint8_t* UpVertices(fuzz::InputReader& in, size_t bytes) {
    static std::vector<uint8_t> vertices(48 * 64 + 65536 + 16);
    std::fill(vertices.begin(), vertices.end(), 0);
    for (size_t i = 0; i < bytes; ++i) vertices[i] = in.Byte();
    return vertices.data();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    IDirect3DDevice9* device = fuzz::SharedDevice();
    if (!device) return 0;
    Buffers& buffers = SharedBuffers(device);
    fuzz::InputReader in(data, size);

    // The declaration: mostly plausible values, sometimes anything.
    std::vector<D3DVERTEXELEMENT9> elements;
    const unsigned count = in.Byte() % 9;
    for (unsigned i = 0; i < count; ++i) {
        D3DVERTEXELEMENT9 e;
        const uint8_t wild = in.Byte();
        e.Stream = (wild & 1) ? WORD(in.U16()) : WORD(in.Byte() % 3);
        e.Offset = (wild & 2) ? WORD(in.U16()) : WORD(in.Byte() % 64 * 4);
        e.Type = (wild & 4) ? BYTE(in.Byte()) : BYTE(in.Byte() % (D3DDECLTYPE_UNUSED + 1));
        e.Method = (wild & 8) ? BYTE(in.Byte()) : BYTE(in.Byte() % 7);
        e.Usage = (wild & 16) ? BYTE(in.Byte()) : BYTE(in.Byte() % 14);
        e.UsageIndex = (wild & 32) ? BYTE(in.Byte()) : BYTE(in.Byte() % 8);
        elements.push_back(e);
    }
    elements.push_back(D3DVERTEXELEMENT9(D3DDECL_END()));
    IDirect3DVertexDeclaration9* declaration = nullptr;
    device->CreateVertexDeclaration(elements.data(), &declaration);
    const DWORD fvf = in.U32();

    for (auto* vb : buffers.vertices) Fill(vb, in);
    Fill(buffers.indices16, in);
    Fill(buffers.indices32, in);

    // Streams: stride, offset and frequency (instancing) per stream.
    for (UINT stream = 0; stream < 3; ++stream) {
        const UINT stride = in.Byte() % 2 ? in.U32() % 512 : in.Byte() % 64;
        const UINT offset = in.Byte() % 2 ? in.U32() : in.Byte() % 32 * 4;
        device->SetStreamSource(stream, in.Byte() % 5 ? buffers.vertices[stream] : nullptr, offset, stride);
        // Any setting, but at most 15 instances: each instance is a whole
        // draw, so INDEXEDDATA with a count of millions is legal work that
        // takes minutes (the first 10-minute run timed out on 0x6a536f0a).
        const UINT frequency = in.Byte() % 4 ? 1 : in.U32();
        const bool indexed = (frequency & D3DSTREAMSOURCE_INDEXEDDATA) != 0;
        device->SetStreamSourceFreq(stream, indexed ? frequency & 0xC000000F : frequency);
    }
    device->SetIndices(in.Byte() & 1 ? buffers.indices32 : buffers.indices16);
    device->SetTexture(0, in.Byte() & 1 ? buffers.texture : nullptr);
    device->SetRenderState(D3DRS_LIGHTING, in.Byte() & 1);
    device->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    device->SetRenderState(D3DRS_FILLMODE, D3DFILL_POINT + in.Byte() % 3);
    device->SetRenderState(D3DRS_POINTSIZE, in.U32());
    if (in.Byte() & 1) {
        device->SetVertexDeclaration(declaration);
    } else {
        device->SetFVF(fvf);
    }

    if (SUCCEEDED(device->BeginScene())) {
        const unsigned draws = 1 + in.Byte() % 4;
        for (unsigned d = 0; d < draws && in.Remaining() > 0; ++d) {
            const D3DPRIMITIVETYPE type = D3DPRIMITIVETYPE(in.Byte() % 8);
            const UINT primitives = fuzz::CapAcceptedPrimitiveCount(in.Byte() % 2 ? in.U32() : in.Byte() % 40);
            switch (in.Byte() % 4) {
            case 0: device->DrawPrimitive(type, in.Byte() % 2 ? in.U32() : in.Byte(), primitives); break;
            case 1: {
                const INT baseVertex = in.Byte() % 2 ? INT(in.U32()) : INT(in.Byte() % 16) - 8;
                const UINT minIndex = in.Byte() % 2 ? in.U32() : in.Byte() % 16;
                const UINT vertices = in.Byte() % 2 ? in.U32() : in.Byte() % 64;
                const UINT start = in.Byte() % 2 ? in.U32() : in.Byte() % 64;
                device->DrawIndexedPrimitive(type, baseVertex, minIndex, vertices, start, primitives);
                break;
            }
            case 2: {
                // At most 48 vertices (16 primitives of any type) of the
                // stride, followed by the padding (UpVertices).
                const UINT stride = 4 + in.Byte() % 60;
                uint8_t* vertices = UpVertices(in, 48 * stride);
                device->DrawPrimitiveUP(type, primitives % 17, vertices, stride);
                break;
            }
            default: {
                uint16_t indices[48];
                for (uint16_t& index : indices) index = in.Byte() % 2 ? in.U16() : in.Byte() % 16;
                const UINT stride = 4 + in.Byte() % 60;
                uint8_t* vertices = UpVertices(in, 16 * stride);
                // NumVertices = 16, the vertices given; indices past them
                // are the application's error, which soft9 must survive
                // (the only bound it knows is NumVertices).
                device->DrawIndexedPrimitiveUP(type, 0, 16, primitives % 17, indices, D3DFMT_INDEX16, vertices,
                                               stride);
                break;
            }
            }
        }
        device->EndScene();
    }

    // Put the state back: the UP draws already unbound stream 0.
    for (UINT stream = 0; stream < 3; ++stream) {
        device->SetStreamSource(stream, nullptr, 0, 0);
        device->SetStreamSourceFreq(stream, 1);
    }
    device->SetIndices(nullptr);
    device->SetVertexDeclaration(nullptr);
    if (declaration) declaration->Release();
    return 0;
}
